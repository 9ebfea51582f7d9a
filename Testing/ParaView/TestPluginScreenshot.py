"""pvbatch test (under xvfb-run) of the rendered image in ParaView's own render views.

1. The renderer's output, windowed by the pseudocolour filter and shown with
   confocaldvr.paraview.show_image, saved with SaveScreenshot, equals the PNG that confocal-render writes
   for the same phantom, camera and parameters. This compares pixels on the screen, not arrays:
   it checks the display path a ParaView user sees (Slice representation, no colour mapping, no
   anti-aliasing, one screen pixel per image pixel) as well as the renderer's properties.
2. confocaldvr.paraview.set_camera_from_view: a render view's camera, moved as a user would, is copied to
   the renderer; a single bright voxel then lands in the image where VTK's own renderer projects
   it (vtkRenderer.WorldToDisplay of the view), and the image equals confocal-render's for the
   same camera.

Run by CTest as: xvfb-run -a pvbatch TestPluginScreenshot.py PLUGIN CONFOCAL_RENDER TEMP_DIR
"""
import os
import subprocess
import sys

import numpy as np
import tifffile
from paraview.simple import *  # noqa: F401,F403 (pvbatch's usual namespace)
from PIL import Image

plugin, confocal_render, temp = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(temp, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
import confocaldvr.paraview  # noqa: E402 (embedded in the plugin)

failures = []
passed = 0


def check(what, ok, detail=""):
    global passed
    if ok:
        passed += 1
        print(f"ok   {what}")
    else:
        failures.append(what)
        print(f"FAIL {what} {detail}")


def png(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(np.int32)


# 1. Screenshot of the windowed render = confocal-render's picture.
args = ["--phantom", "euplotes-2x27", "--mode", "btf", "--size", "150x110",
        "--camera-position", "-40,-160,140", "--focal-point", "90,92,20", "--view-up", "0,0,1",
        "--view-angle", "30", "--range", "0,4095", "--threshold", "600", "--transparency",
        "0.85", "--ambient", "0.2", "--shade", "--light", "-1,-2,3,1"]
reference = os.path.join(temp, "screenshot_reference.png")
subprocess.run([confocal_render, *args, "-o", reference], check=True)
stack = ConfocalPhantom(Preset="euplotes-2x27")
dvr = ConfocalVolumeRendering(
    Input=stack, OutputSize=[150, 110], Mode=4, AutomaticCamera=0, Position=[-40, -160, 140],
    FocalPoint=[90, 92, 20], ViewUp=[0, 0, 1], ViewAngle=30, ValueRange=[0, 4095],
    Threshold=600 / 4095, Transparency=0.85, BackgroundIntensity=0.2, Shade=1,
    Lights=[-1, -2, 3, 1, 0])
picture = ConfocalPseudocolor(Input=dvr)
view = confocaldvr.paraview.show_image(picture)
screenshot = os.path.join(temp, "screenshot_paraview.png")
SaveScreenshot(screenshot, view)
ours, theirs = png(screenshot), png(reference)
check("screenshot size = OutputSize", ours.shape == (110, 150, 3), ours.shape)
if ours.shape == theirs.shape:
    # ParaView draws image data out to its outermost points, not half a pixel beyond: the top
    # row and the right column of pixels (centres on the far edges) show the background.
    difference = np.abs(ours - theirs)[1:, :-1]
    check("ParaView screenshot = confocal-render PNG (at most 1 level, 99.9% exact)",
          difference.max() <= 1 and (difference == 0).mean() >= 0.999,
          f"max {difference.max()}, exact {(difference == 0).mean():.4f}")
check("the picture shows both channels", ours[..., 0].max() > 200 and ours[..., 1].max() > 200,
      ours.reshape(-1, 3).max(axis=0))

# 2. The camera of a render view, moved as a user would, copied to the renderer.
N, BRIGHT = (24, 20, 10), (5, 13, 7)  # volume (x, y, z) and the bright voxel's index
SPACING = (0.5, 0.5, 2.0)
volume = np.zeros((N[2], N[1], N[0]), dtype=np.uint8)
# The reader flips rows: file row ny - 1 - j is VTK's row j.
volume[BRIGHT[2], N[1] - 1 - BRIGHT[1], BRIGHT[0]] = 255
volume_path = os.path.join(temp, "one_voxel.tif")
tifffile.imwrite(volume_path, volume, imagej=True, resolution=(2.0, 2.0),
                 metadata={"spacing": 2.0, "unit": "um", "axes": "ZYX"})
reader = ConfocalStackReader(FileName=volume_path)
view3d = CreateView("RenderView")
view3d.ViewSize = [96, 80]
outline = Show(reader, view3d)
outline.SetRepresentationType("Outline")
view3d.ResetCamera()
Render(view3d)
camera = view3d.GetActiveCamera()
camera.Azimuth(35)
camera.Elevation(25)
camera.OrthogonalizeViewUp()
camera.Dolly(1.3)
camera.SetViewAngle(25)
Render(view3d)
mip = ConfocalVolumeRendering(Input=reader, Mode=1)
confocaldvr.paraview.set_camera_from_view(mip, view3d)
check("set_camera_from_view: AutomaticCamera off, OutputSize = view size",
      mip.AutomaticCamera == 0 and list(mip.OutputSize) == [96, 80], list(mip.OutputSize))
image = confocaldvr.paraview.fetch_image(mip)[..., 0]
# The voxel's footprint (the pixels whose rays visit it: value 1), row 0 at the bottom.
rows, columns = np.nonzero(image > 0.5)
check("the bright voxel is in the image", rows.size > 0, image.max())
row, column = (rows.mean(), columns.mean()) if rows.size else (-9, -9)
renderer = view3d.GetRenderer()
world = [BRIGHT[a] * SPACING[a] for a in range(3)]
renderer.SetWorldPoint(*world, 1.0)
renderer.WorldToDisplay()
display = renderer.GetDisplayPoint()  # pixel centres at integer + 0.5, from the bottom left
check("the voxel's footprint is centred where VTK's renderer projects it (within 1 pixel)",
      abs(column + 0.5 - display[0]) <= 1.0 and abs(row + 0.5 - display[1]) <= 1.0,
      f"image ({column:.2f}, {row:.2f}), VTK {display[:2]}")
position, focal, up = camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp()
listed = lambda values: ",".join(repr(float(x)) for x in values)  # noqa: E731
reference = os.path.join(temp, "one_voxel_reference.tif")
subprocess.run([confocal_render, volume_path, "--mode", "mip", "--size", "96x80",
                "--camera-position", listed(position), "--focal-point", listed(focal),
                "--view-up", listed(up), "--view-angle", repr(camera.GetViewAngle()),
                "--float", "-o", reference], check=True)
theirs = tifffile.imread(reference)
check("the copied camera gives confocal-render's image for the same camera",
      np.abs(image[::-1] - theirs).max() <= 1e-6, np.abs(image[::-1] - theirs).max())

# The macro shipped with the plugin does the same for the selected renderer and active view.
macro = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "paraview-plugin",
                     "macros", "ConfocalCameraFromView.py")
selected = ConfocalVolumeRendering(Input=reader, Mode=1)
SetActiveSource(selected)
SetActiveView(view3d)
with open(macro, encoding="utf-8") as f:
    exec(compile(f.read(), macro, "exec"), {})
check("the ConfocalCameraFromView macro", selected.AutomaticCamera == 0 and
      np.allclose(selected.Position, position) and np.allclose(selected.ViewUp, up) and
      list(selected.OutputSize) == [96, 80], list(selected.Position))

# The reverse: the view follows the renderer (AutomaticCamera off).
view3d.CameraPosition = [0, 0, 100]
view3d.CameraViewAngle = 30
confocaldvr.paraview.set_view_from_renderer(view3d, mip)
check("set_view_from_renderer", np.allclose(view3d.CameraPosition, position) and
      np.allclose(view3d.CameraFocalPoint, focal) and abs(view3d.CameraViewAngle - 25) < 1e-12)

# pvbatch 5.11 under Xvfb aborts at exit (GLXBadContext) when several render views are left.
for v in GetViews():
    Delete(v)
print(f"{passed} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
