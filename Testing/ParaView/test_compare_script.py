"""The pvbatch version of confocal-compare (Examples/ConfocalCompare/confocal_compare.py) against
the C++ program on the sphere preset: the same iso-value (Otsu, checked against skimage), the
same surface (ParaView's Contour has Marching Cubes' vertices: as many points and triangles,
the same distances to the true sphere), a noise-free DVR, and a 2 x 2 picture of the panel size.

Run by CTest (under xvfb-run) as:
    python3 test_compare_script.py PVBATCH PLUGIN SCRIPT CONFOCAL_COMPARE TEMP_DIR
"""
import json
import os
import subprocess
import sys

import numpy as np
from PIL import Image
from skimage.filters import threshold_otsu

PVBATCH, PLUGIN, SCRIPT, COMPARE, TEMP = sys.argv[1:6]
os.makedirs(TEMP, exist_ok=True)
failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f" {detail}"))
    if not ok:
        failures.append(what)


size = ["--size", "128x96"]
script_json, program_json = os.path.join(TEMP, "script.json"), os.path.join(TEMP, "program.json")
picture = os.path.join(TEMP, "script.png")
run = subprocess.run([PVBATCH, SCRIPT, "--plugin", PLUGIN, "--phantom", "sphere", *size, "-o",
                      picture, "--json", script_json], capture_output=True, text=True,
                     timeout=300)
check("pvbatch confocal_compare.py exits 0", run.returncode == 0, run.stdout + run.stderr)
subprocess.run([COMPARE, "--phantom", "sphere", *size, "-o", os.path.join(TEMP, "program.png"),
                "--json", program_json, "--no-progress"], check=True)
with open(script_json, encoding="utf-8") as f:
    script = json.load(f)
with open(program_json, encoding="utf-8") as f:
    program = json.load(f)

i = np.arange(64) - 31.5
sphere = np.where(i[:, None, None] ** 2 + i[None, :, None] ** 2 + i[None, None, :] ** 2 <= 576,
                  200, 0).astype(np.uint8)
check("Otsu's threshold = skimage's", script["otsu"] == float(threshold_otsu(sphere)),
      script["otsu"])
check("iso-value = the C++ program's", script["iso"] == program["surface"]["iso"], script["iso"])
for key in ("points", "triangles"):
    check(f"surface {key} = the C++ program's (Marching Cubes)",
          script["surface"][key] == program["surface"][key],
          (script["surface"][key], program["surface"][key]))
ours = script["ground_truth"]["surface_distance_um"]
theirs = program["ground_truth"]["surface_distance_um"]
check("distance to the sphere = the C++ program's",
      abs(ours["mean"] - theirs["mean"]) < 1e-9 and abs(ours["max"] - theirs["max"]) < 1e-9,
      (ours, theirs))
check("no PSNR for a noise-free preset", script["ground_truth"]["dvr_psnr_db"] is None)
check("the camera = the C++ program's",
      np.allclose(script["camera"]["position"], program["camera"]["position"], atol=1e-9) and
      np.allclose(script["camera"]["view_up"], program["camera"]["view_up"], atol=1e-9),
      (script["camera"], program["camera"]))
shape = np.asarray(Image.open(picture)).shape
check("the picture is 2 x 2 panels", shape[:2] == (192, 256), shape)

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
