"""Frame times of the Hanning filter in ParaView's render view, for a small stack in the view
ParaView gives it (Reset Camera: central projection, the eye about 4 bounding radii away).

A small two-channel cell (48 x 40 x 25 voxels of 0.5 x 0.5 x 1 um, written by tifffile) is shown
as "Confocal Volume" (shaded BtF, n = 3) at 900 x 700. Each setting is rendered three times:
after the change of setting (filtering included), again (the filtered volume cached) and after a
small camera move; the unfiltered representation, measured in the same process, is the
baseline. The fast path's screenshot is compared with the exact path's (8-bit RMS and largest
difference). A benchmark, not a test: the numbers go to docs/hanning.md.

Run (an X server is needed; pvbatch renders off screen into it):
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvbatch \\
    Testing/Benchmarks/paraview_hanning_frame.py \\
    build/release/lib/paraview-5.11/plugins/ConfocalDVR/ConfocalDVR.so /tmp/hanning-frame
"""
import os
import sys
import time

import numpy as np
import tifffile
from paraview.simple import *  # noqa: F401,F403 (pvbatch's usual namespace)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

plugin, temp = sys.argv[1], sys.argv[2]
os.makedirs(temp, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())

# The cell: a shell with a nucleus (channel 0), two blobs (channel 1), a little noise.
NZ, NY, NX = 25, 40, 48
z, y, x = np.meshgrid(np.arange(NZ) * 1.0, np.arange(NY) * 0.5, np.arange(NX) * 0.5, indexing="ij")
rng = np.random.default_rng(1)
r = np.sqrt(((x - 12) / 10) ** 2 + ((y - 10) / 8) ** 2 + ((z - 12) / 10) ** 2)
c0 = 3000 * np.exp(-(r - 1) ** 2 / 0.02) + 4000 * np.exp(-((x - 13) ** 2 + (y - 10) ** 2 + (z - 12) ** 2) / 9)
c1 = 2500 * (np.exp(-((x - 8) ** 2 + (y - 13) ** 2 + (z - 15) ** 2) / 6) +
             np.exp(-((x - 17) ** 2 + (y - 7) ** 2 + (z - 9) ** 2) / 4))
stack = np.stack([c0, c1], axis=1) + rng.normal(0, 100, (NZ, 2, NY, NX))
path = os.path.join(temp, "cell.tif")
tifffile.imwrite(path, stack.clip(0, 65535).astype(np.uint16), imagej=True, resolution=(2.0, 2.0),
                 metadata={"spacing": 1.0, "unit": "um", "axes": "ZCYX"})

SIZE = [900, 700]
view = CreateView("RenderView")
view.ViewSize = SIZE
view.EnableRenderOnInteraction = 0
display = Show(ConfocalStackReader(FileName=path), view)
display.SetRepresentationType("Confocal Volume")
ColorBy(display, ("POINTS", "Intensity"))
display.Shade = 1
display.ConfocalNeighbourhoodSize = 0
Render(view)
view.ResetCamera()  # (after a first render: the view then knows the representation's bounds)
camera = GetActiveCamera()
home = list(camera.GetPosition())


def read_png(png):
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    image = reader.GetOutput()
    return vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(np.float64)


def frames(name, **settings):
    camera.SetPosition(home)
    for key, value in settings.items():
        setattr(display, key, value)
    times = []
    for move in (0, 0, 1):
        if move:
            camera.SetPosition(home[0] + 2.0, home[1] + 1.0, home[2])
        start = time.perf_counter()
        Render(view)
        times.append(time.perf_counter() - start)
    camera.SetPosition(home)
    Render(view)
    png = os.path.join(temp, name + ".png")
    SaveScreenshot(png, view, ImageResolution=SIZE)
    return times, read_png(png)


print(f"{NX} x {NY} x {NZ} x 2 voxels, {SIZE[0]} x {SIZE[1]} pixels, eye at "
      f"{[round(v, 1) for v in home]} looking at {[round(v, 1) for v in camera.GetFocalPoint()]}")
rows = [("unfiltered", dict(ConfocalNeighbourhoodSize=0))]
for units, label in ((0, "physical"), (1, "voxel")):
    for method, how in ((1, "fast"), (0, "exact")):
        rows.append((f"n = 3, {label} units, {how}",
                     dict(ConfocalNeighbourhoodSize=3, ConfocalFilterUnits=units,
                          ConfocalFilterMethod=method)))
results = {}
print("| setting | first frame | again | camera moved | moved / unfiltered moved |")
print("| --- | --- | --- | --- | --- |")
for name, settings in rows:
    times, picture = frames(name.replace(" ", "").replace(",", "_").replace("=", ""), **settings)
    results[name] = (times, picture)
    base = results["unfiltered"][0][2]
    print(f"| {name} | {times[0]:.2f} s | {times[1]:.2f} s | {times[2]:.2f} s | "
          f"{times[2] / base:.1f} |", flush=True)
for label in ("physical", "voxel"):
    fast = results[f"n = 3, {label} units, fast"][1]
    exact = results[f"n = 3, {label} units, exact"][1]
    d = np.abs(fast - exact)
    print(f"{label} units: fast against exact RMS {np.sqrt(np.mean(d ** 2)):.3f}/255, "
          f"largest {int(d.max())}/255, {int((d.max(axis=1) > 0).sum())} pixels differ")
