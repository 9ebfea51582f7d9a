"""pvbatch test of the "Confocal Volume" representation and the "Confocal Picture" default of the
Confocal Volume Rendering filter's output.

A smooth two-channel cell written by tifffile is read by the plugin's reader and shown as
Confocal Volume in a render view. For two cameras (parallel and central) the screenshot must
equal, to 8 bits, the Confocal Volume Rendering filter's image for that camera and the same
settings (its RGBA times the exposure the representation was given: the two are the same core
under two adapters); the two screenshots must differ from each other (the representation
follows the view's camera). Every Confocal* property must reach the mapper (a change of each
changes the picture), ParaView's colour map must colour a one-channel stack, and the filter's
output must be shown as Confocal Picture: confocal-render's picture for the same camera.

Run by CTest as: pvbatch TestConfocalVolumeRepresentation.py PLUGIN CONFOCAL_RENDER TEMP_DIR
"""
import os
import re
import subprocess
import sys

import numpy as np
import tifffile
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (pvbatch's usual namespace)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

plugin, confocal_render, temp = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(temp, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())

failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f" {detail}"))
    if not ok:
        failures.append(what)


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)
    return pixels[..., :3].astype(np.int32)  # rows bottom-up, as VTK's


def compare(what, a, b, rms=1.0, largest=4):
    d = np.abs(a - b)
    r = float(np.sqrt(np.mean(d.astype(np.float64) ** 2)))
    check(f"{what}: RMS {r:.3f}/255, largest {int(d.max())}/255", r <= rms and d.max() <= largest)


# The stack: a nucleus and a shell in channel 0, two blobs in channel 1 (12-bit, 0.5 x 0.5 x 1 um).
NZ, NY, NX = 24, 48, 56
z, y, x = np.meshgrid(np.arange(NZ) * 1.0, np.arange(NY) * 0.5, np.arange(NX) * 0.5, indexing="ij")


def blob(cx, cy, cz, r):
    return np.exp(-((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) / r ** 2)


shell = np.exp(-(np.sqrt(((x - 14) / 11) ** 2 + ((y - 12) / 9) ** 2 + ((z - 12) / 9) ** 2) - 1) ** 2 / 0.01)
c0 = 3000 * blob(15, 11, 12, 4) + 1000 * shell
c1 = 2500 * (blob(9, 15, 15, 2.5) + blob(19, 8, 9, 2))
stack = np.stack([c0, c1], axis=1).astype(np.uint16)  # ZCYX
path = os.path.join(temp, "cell.tif")
tifffile.imwrite(path, stack, imagej=True, resolution=(2.0, 2.0),
                 metadata={"spacing": 1.0, "unit": "um", "axes": "ZCYX"})

SIZE = [240, 200]
reader = ConfocalStackReader(FileName=path)
view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
view.UseLight = 0  # no light kit: a headlight only (ours when none is on), as the filter's
view.EnableRenderOnInteraction = 0
display = Show(reader, view)
display.SetRepresentationType("Confocal Volume")
ColorBy(display, ("POINTS", "Intensity"))
display.ConfocalExposure = 0.4
display.ConfocalThreshold = 0.1
display.ConfocalTransparency = 0.9
display.Shade = 1
display.Ambient = 0.2
display.Diffuse = 0.7
display.Specular = 0.2
view.ResetCamera()

settings = dict(Mode=4, Threshold=0.1, Transparency=0.9, Shade=1, AmbientLightIntensity=1.0,
                Ambient=0.2, Diffuse=0.7, Specular=0.2, SpecularPower=display.SpecularPower)
cameras = {
    "parallel": dict(CameraPosition=[60, 40, 90], CameraFocalPoint=[14, 12, 12],
                     CameraViewUp=[0, 1, 0], CameraParallelProjection=1, CameraParallelScale=20),
    "central": dict(CameraPosition=[-30, 50, 70], CameraFocalPoint=[14, 12, 12],
                    CameraViewUp=[0, 1, 0], CameraParallelProjection=0, CameraViewAngle=30),
}
shots = {}
for name, camera in cameras.items():
    for key, value in camera.items():
        setattr(view, key, value)
    view.CenterOfRotation = camera["CameraFocalPoint"]
    Render(view)
    shot = os.path.join(temp, f"volume-{name}.png")
    SaveScreenshot(shot, view, ImageResolution=SIZE)
    shots[name] = read_png(shot)
    # The filter for the same camera and settings.
    cam = view.GetActiveCamera()
    dvr = ConfocalVolumeRendering(Input=reader, OutputSize=SIZE, AutomaticCamera=0,
                                  Position=list(cam.GetPosition()),
                                  FocalPoint=list(cam.GetFocalPoint()),
                                  ViewUp=list(cam.GetViewUp()), ViewAngle=cam.GetViewAngle(),
                                  ParallelScale=cam.GetParallelScale(),
                                  ParallelProjection=cam.GetParallelProjection(), **settings)
    image = servermanager.Fetch(dvr)
    rgba = vtk_to_numpy(image.GetPointData().GetArray("RGBA")).reshape(SIZE[1], SIZE[0], 4)
    expected = np.clip(rgba[..., :3] * 0.4, 0, 1) * 255.0
    expected = np.floor(expected + 0.5).astype(np.int32)
    compare(f"{name} camera: the representation's picture is the filter's", shots[name], expected)
    check(f"{name} camera: the picture is not empty", (expected > 20).sum() > 1000)
    Delete(dvr)
d = np.abs(shots["parallel"] - shots["central"])
check("two cameras give two different pictures", (d > 16).sum() > 500, f"{(d > 16).sum()} pixels")

# Every Confocal* property reaches the mapper: changing it changes the picture.
Render(view)
base = os.path.join(temp, "base.png")
SaveScreenshot(base, view, ImageResolution=SIZE)
reference = read_png(base)
changes = [("ConfocalMode", 1), ("ConfocalTraversal", 2), ("ConfocalOpacityModel", 1),
           ("ConfocalThreshold", 0.5), ("ConfocalTransparency", 0.6),
           ("ConfocalBackgroundIntensity", 0.5), ("ConfocalExposure", 0.8),
           ("ConfocalNeighbourhoodSize", 2), ("ConfocalShade", 0)]
for prop, value in changes:
    old = display.GetProperty(prop).GetData()  # (a value: getattr gives a live enumeration)
    setattr(display, prop, value)
    Render(view)
    shot = os.path.join(temp, f"changed-{prop}.png")
    SaveScreenshot(shot, view, ImageResolution=SIZE)
    changed = np.abs(read_png(shot) - reference).max()
    check(f"{prop} = {value} reaches the mapper", changed > 8, f"largest change {changed}")
    setattr(display, prop, old)

# The Hanning filter's units and where voxel samples read it (2:1 voxels: both matter; the
# Bresenham traversal, where the reading point matters). Each setting changes the picture in its
# own way, and going back gives the first picture again, bit for bit.
display.ConfocalTraversal = 0
display.ConfocalNeighbourhoodSize = 3


def screenshot(name):
    Render(view)
    shot = os.path.join(temp, name + ".png")
    SaveScreenshot(shot, view, ImageResolution=SIZE)
    return read_png(shot)


filtered = screenshot("hanning-base")
display.ConfocalFilterUnits = 1
voxel_units = screenshot("hanning-voxel-units")
display.ConfocalFilterUnits = 0
display.ConfocalFilterInterpolation = 0
at_centres = screenshot("hanning-at-voxel-centres")
display.ConfocalFilterInterpolation = 1
back = screenshot("hanning-back")
for name, picture in (("ConfocalFilterUnits = 1", voxel_units),
                      ("ConfocalFilterInterpolation = 0", at_centres)):
    d = np.abs(picture - filtered)
    check(f"{name} reaches the mapper", d.max() > 2 and (d > 0).sum() > 100,
          f"largest change {d.max()}, {(d > 0).sum()} values changed")
    print(f"note {name}: largest change {d.max()}/255, {(d > 0).sum()} values changed")
check("the two Hanning settings give two different pictures",
      np.abs(voxel_units - at_centres).max() > 2, "the same picture")
check("back to the defaults, the first picture again", np.abs(back - filtered).max() == 0,
      f"largest change {np.abs(back - filtered).max()}")
# A memory limit far below the filtered volume frees bricks and refilters them: same picture.
display.ConfocalFilteredVolumeMemoryLimit = 0.01
limited = screenshot("hanning-memory-limit")
# (the representation is not wrapped for Python: its PrintSelf prints the mapper's state)
printed = str(display.GetClientSideObject().GetActiveRepresentation())
freed = re.search(r"FreedFilteredBricks: (\d+)", printed)
check("the memory limit reaches the mapper",
      "FilteredVolumeMemoryLimit: 0.01 MiB" in printed and freed and int(freed.group(1)) > 0,
      "printed: " + " ".join(line.strip() for line in printed.splitlines() if "Filtered" in line))
check("a memory limit gives the same picture", np.abs(limited - filtered).max() == 0,
      f"largest change {np.abs(limited - filtered).max()}")
print(f"note memory limit 0.01 MiB: {freed.group(1) if freed else '?'} bricks freed")
display.ConfocalFilteredVolumeMemoryLimit = 256

# The filter's radius changes the picture; its method changes it by little (the central
# camera: fast within a small error of exact), the largest interactive sample distance not at
# all in a still frame: the mapper's printed state says they arrived.
display.ConfocalActivityRadius = 1
d = np.abs(screenshot("hanning-radius-1") - filtered)
check("ConfocalActivityRadius = 1 reaches the mapper", d.max() > 2 and (d > 0).sum() > 100,
      f"largest change {d.max()}, {(d > 0).sum()} values changed")
display.ConfocalActivityRadius = 3
display.ConfocalFilterMethod = 0
display.ConfocalMaximumImageSampleDistance = 3
exact = screenshot("hanning-exact")
printed = str(display.GetClientSideObject().GetActiveRepresentation())
check("ConfocalFilterMethod = 0 reaches the mapper", "FilterMethod: Exact" in printed,
      "printed: " + " ".join(line.strip() for line in printed.splitlines() if "Method" in line))
check("ConfocalMaximumImageSampleDistance = 3 reaches the mapper",
      "MaximumImageSampleDistance: 3" in printed,
      " ".join(line.strip() for line in printed.splitlines() if "ImageSampleDistance" in line))
d = np.abs(exact - filtered)
rms = float(np.sqrt(np.mean(d.astype(float) ** 2)))
check("the fast path is close to the exact one", rms <= 1.0, f"RMS {rms:.3f}/255")
print(f"note fast against exact (central camera): RMS {rms:.3f}/255, largest {d.max()}/255")
display.ConfocalFilterMethod = 1
display.ConfocalMaximumImageSampleDistance = 8
display.ConfocalNeighbourhoodSize = 0

# The trilinear traversal's step, and the specular power of ParaView's own property.
display.ConfocalTraversal = 2
trilinear = screenshot("trilinear")
display.ConfocalSampleDistance = 3
d = np.abs(screenshot("trilinear-step-3") - trilinear)
check("ConfocalSampleDistance = 3 reaches the mapper", d.max() > 8, f"largest change {d.max()}")
display.ConfocalSampleDistance = 1
display.ConfocalTraversal = 0
display.Specular = 0.8
glossy = screenshot("specular")
power = display.SpecularPower
display.SpecularPower = 4 if power > 20 else 80
d = np.abs(screenshot("specular-power") - glossy)
check(f"SpecularPower = {display.SpecularPower} reaches the mapper", d.max() > 8,
      f"largest change {d.max()}")
display.SpecularPower = power
display.Specular = 0.2

# One channel: ParaView's colour map colours it (a red-only map gives a red picture).
one = ExtractComponent(Input=reader, Component=0)
shown = Show(one, view)
Hide(reader, view)
shown.SetRepresentationType("Confocal Volume")
ColorBy(shown, ("POINTS", "Result"))
lut = GetColorTransferFunction("Result")
lut.RGBPoints = [0.0, 0.0, 0.0, 0.0, 3500.0, 1.0, 0.0, 0.0]
lut.ColorSpace = "RGB"
shown.ConfocalExposure = 2.0
Render(view)
red = os.path.join(temp, "red.png")
SaveScreenshot(red, view, ImageResolution=SIZE)
pixels = read_png(red)
check("one channel through the colour map: red, no green or blue",
      pixels[..., 0].max() > 100 and pixels[..., 1:].max() <= 1)
Hide(one, view)

# The stack's own colours: the same voxels saved by tifffile with ImageJ LUTs (magenta, cyan)
# are drawn in them, as the filter draws the plain stack with those colours set.
ramp = np.arange(256, dtype=np.uint8)
zero = np.zeros(256, dtype=np.uint8)
luts = [np.stack([ramp, zero, ramp]), np.stack([zero, ramp, ramp])]
coloured_path = os.path.join(temp, "cell-luts.tif")
tifffile.imwrite(coloured_path, stack, imagej=True, resolution=(2.0, 2.0),
                 metadata={"spacing": 1.0, "unit": "um", "axes": "ZCYX", "LUTs": luts})
coloured = ConfocalStackReader(FileName=coloured_path)
shown = Show(coloured, view)
shown.SetRepresentationType("Confocal Volume")
ColorBy(shown, ("POINTS", "Intensity"))
for key, value in dict(ConfocalExposure=0.4, ConfocalThreshold=0.1, ConfocalTransparency=0.9,
                       Shade=1, Ambient=0.2, Diffuse=0.7, Specular=0.2).items():
    setattr(shown, key, value)
luts_picture = screenshot("stack-colours")
Hide(coloured, view)
cam = view.GetActiveCamera()
dvr = ConfocalVolumeRendering(Input=reader, OutputSize=SIZE, AutomaticCamera=0,
                              Position=list(cam.GetPosition()),
                              FocalPoint=list(cam.GetFocalPoint()), ViewUp=list(cam.GetViewUp()),
                              ViewAngle=cam.GetViewAngle(), ParallelScale=cam.GetParallelScale(),
                              ParallelProjection=cam.GetParallelProjection(),
                              ChannelColors=[1, 0, 1, 0, 1, 1], **settings)
image = servermanager.Fetch(dvr)
rgba = vtk_to_numpy(image.GetPointData().GetArray("RGBA")).reshape(SIZE[1], SIZE[0], 4)
expected = np.floor(np.clip(rgba[..., :3] * 0.4, 0, 1) * 255.0 + 0.5).astype(np.int32)
compare("the stack's ImageJ LUTs colour its channels (the filter with magenta and cyan set)",
        luts_picture, expected)
check("magenta and cyan: blue where the channels are, no more red than blue",
      luts_picture[..., 2].max() > 100 and (luts_picture[..., 0] <= luts_picture[..., 2] + 1).all())
Delete(dvr)

# The filter's output is shown as the picture: Confocal Picture, confocal-render's picture.
dvr = ConfocalVolumeRendering(Input=reader, OutputSize=SIZE, AutomaticCamera=1, Mode=1)
picture_view = CreateView("RenderView")
picture_view.ViewSize = SIZE
picture_view.OrientationAxesVisibility = 0
shown = Show(dvr, picture_view)
check("the filter's output is shown as Confocal Picture",
      shown.Representation == "Confocal Picture", shown.Representation)
# Pixel for pixel: a parallel camera that fits the image.
picture_view.CameraParallelProjection = 1
picture_view.CameraFocalPoint = [(SIZE[0] - 1) / 2, (SIZE[1] - 1) / 2, 0]
picture_view.CameraPosition = [(SIZE[0] - 1) / 2, (SIZE[1] - 1) / 2, 100]
picture_view.CameraViewUp = [0, 1, 0]
picture_view.CameraParallelScale = SIZE[1] / 2
Render(picture_view)
shot = os.path.join(temp, "picture.png")
SaveScreenshot(shot, picture_view, ImageResolution=SIZE)
rendered = os.path.join(temp, "confocal-render-mip.png")
run = subprocess.run([confocal_render, path, "--mode", "mip", "--size", f"{SIZE[0]}x{SIZE[1]}",
                      "-o", rendered], capture_output=True, text=True)
check("confocal-render renders the same picture", run.returncode == 0, run.stderr)
if run.returncode == 0:
    # (The slice's quad ends on the centres of the outer rows and columns: the view's
    # background shows along two of its edges.)
    compare("Confocal Picture is confocal-render's picture", read_png(shot)[2:-2, 2:-2],
            read_png(rendered)[2:-2, 2:-2], rms=1.0, largest=32)

print(f"{len(failures)} failed")
# Views go first, the later one before the earlier (two render windows torn down at exit in
# another order make Mesa's GLX fail with GLXBadContext).
Delete(picture_view)
Delete(view)
sys.exit(1 if failures else 0)
