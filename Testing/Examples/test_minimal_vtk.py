"""The user guide's minimal VTK program (Examples/MinimalVTK), or its Python twin
(Examples/Python/confocal_render.py, a command of several words), does what the guide says: its
picture of the phantom equals confocal-render's for the same settings (BtF, threshold 0.15 =
38.25 of 255, t 0.85, I0 0.2, Phong headlight, view angle 15, elevation -30, dolly 1.8,
400 x 300, automatic pseudocolour window) to one level of 8 bits (the example truncates to
8 bits, confocal-render rounds); and it fails cleanly on a missing stack.

Run by CTest as: python3 test_minimal_vtk.py MINIMAL... CONFOCAL_RENDER TEMP_DIR
"""
import os
import subprocess
import sys

import numpy as np
from PIL import Image

*MINIMAL, RENDER, TEMP = sys.argv[1:]
os.makedirs(TEMP, exist_ok=True)
ours, theirs = os.path.join(TEMP, "minimal.png"), os.path.join(TEMP, "minimal-render.png")
subprocess.run([*MINIMAL, ours], check=True)
subprocess.run([RENDER, "--mode", "btf", "--threshold", "38.25", "--transparency", "0.85",
                "--ambient", "0.2", "--shade", "--view-angle", "15", "--elevation", "-30",
                "--zoom", "1.8", "--size", "400x300", "-o", theirs, "--no-progress"], check=True)
a = np.asarray(Image.open(ours).convert("RGB")).astype(int)
b = np.asarray(Image.open(theirs).convert("RGB")).astype(int)
failures = []
if a.shape != (300, 400, 3) or a.shape != b.shape:
    failures.append(f"sizes {a.shape} {b.shape}")
elif np.abs(a - b).max() > 1 or a.max() < 200:
    failures.append(f"max difference {np.abs(a - b).max()}, brightest {a.max()}")
missing = subprocess.run([*MINIMAL, os.path.join(TEMP, "m.png"), os.path.join(TEMP, "none.tif")],
                         capture_output=True, text=True)
if missing.returncode != 1:
    failures.append(f"missing stack: exit {missing.returncode}")
print("\n".join(failures) or f"{os.path.basename(MINIMAL[-1])} = confocal-render (at most 1 level)")
sys.exit(1 if failures else 0)
