"""The fast Hanning path's FastAngularTolerance against its error, for a small stack seen from
nearby (central projection, every brick too close to the eye for 2^3 sub-bricks at 1 degree).

A 48 x 40 x 25 two-channel cell (0.5 x 0.5 x 1 um, 16-bit, noisy) is rendered by
vtkConfocalRayCastFilter (shaded BtF, n = 3, 300 x 240, the eye 84 um from the centre) with the
exact path, then with the fast path at each tolerance; the error is relative to the RMS (and the
largest value) of the exact image. A benchmark, not a test: the numbers go to docs/hanning.md.

Run:
  PYTHONPATH=build/release/lib/python3.11/site-packages python3 \\
    Testing/Benchmarks/hanning_tolerance_sweep.py [voxel|physical] [DEGREES,...]
"""
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingCore import vtkCamera

from confocaldvr import vtkConfocalRayCastFilter

units = sys.argv[1] if len(sys.argv) > 1 else "voxel"
tolerances = [float(v) for v in (sys.argv[2] if len(sys.argv) > 2 else "0.25,0.5,1,2").split(",")]

z, y, x = np.mgrid[0:25, 0:40, 0:48].astype(float)
X, Y, Z = (x - 24) * 0.5, (y - 20) * 0.5, (z - 12) * 1.0
rng = np.random.default_rng(1)
r = np.sqrt((X / 10) ** 2 + (Y / 8) ** 2 + (Z / 10) ** 2)
cell = np.clip(1.2 - r, 0, 1) * (r < 1) * 3000 + rng.normal(0, 200, r.shape)
nucleus = np.clip(1 - np.sqrt((X - 2) ** 2 + Y ** 2 + Z ** 2) / 4, 0, 1) * 4000 + \
    rng.normal(0, 200, r.shape)
voxels = np.stack([nucleus, cell], axis=-1).clip(0, 65535).astype(np.uint16)  # z, y, x, c
volume = vtkImageData()
volume.SetDimensions(48, 40, 25)
volume.SetSpacing(0.5, 0.5, 1.0)
scalars = numpy_to_vtk(voxels.reshape(-1, 2), deep=True)
scalars.SetName("Intensity")
volume.GetPointData().SetScalars(scalars)


def render(method, tolerance=1.0):
    f = vtkConfocalRayCastFilter()
    f.SetInputData(volume)
    camera = vtkCamera()
    camera.SetPosition(12, 40, 90)
    camera.SetFocalPoint(12, 10, 12)
    camera.SetViewUp(0, 1, 0)
    camera.SetViewAngle(30)
    f.SetCamera(camera)
    f.SetOutputSize(300, 240)
    f.SetModeToBackToFront()
    f.SetShade(1)
    f.SetNeighbourhoodSize(3)
    if units == "voxel":
        f.SetFilterUnitsToVoxel()
    f.SetFilterMethodToExact() if method == "exact" else f.SetFilterMethodToFast()
    f.SetFastAngularTolerance(tolerance)
    start = time.perf_counter()
    f.Update()
    seconds = time.perf_counter() - start
    return vtk_to_numpy(f.GetOutput().GetPointData().GetArray("Intensity")).astype(float), seconds


exact, seconds = render("exact")
print(f"{units} units; exact {seconds:.2f} s")
print("| tolerance | fast | RMS error | largest error |")
print("| --- | --- | --- | --- |")
for tolerance in tolerances:
    fast, seconds = render("fast", tolerance)
    d = fast - exact
    print(f"| {tolerance:g}° | {seconds:.2f} s | {np.sqrt(np.mean(d ** 2)) / np.sqrt(np.mean(exact ** 2)) * 100:.2f} % "
          f"| {np.abs(d).max() / np.abs(exact).max() * 100:.2f} % |")
