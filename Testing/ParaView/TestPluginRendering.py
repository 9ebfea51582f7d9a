"""pvbatch test of the ConfocalDVR plugin's renderer, pseudocolour filter and writer proxies.

Every property is set through the server manager (non-default values) and the outputs are
checked against closed forms computed with numpy on a stack written by tifffile: rays along -z
in parallel projection through the voxel centres visit exactly one column, so MIP, AIP, FIP,
back-to-front and front-to-back compositing (eq. 5-6, transparency and transfer-function models),
depth, trilinear sampling and channel colours all have column formulas. Shading, lights and the
central camera, which have none, are compared with confocal-render --float for the same
parameters (the property plumbing: the same numbers must reach the same C++ class).

Run by CTest as: pvbatch TestPluginRendering.py PLUGIN CONFOCAL_RENDER TEMP_DIR
"""
import os
import subprocess
import sys

import numpy as np
import tifffile
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (pvbatch's usual namespace)
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin, confocal_render, temp = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(temp, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
import confocaldvr.paraview  # noqa: E402 (embedded in the plugin: importable once it is loaded)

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


def close(what, actual, expected, atol):
    actual, expected = np.asarray(actual, dtype=np.float64), np.asarray(expected, np.float64)
    if actual.shape != expected.shape:
        check(what, False, f"shape {actual.shape} != {expected.shape}")
        return
    error = float(np.max(np.abs(actual - expected))) if actual.size else 0.0
    check(what, error <= atol, f"max |error| {error:.3g} > {atol:.3g}")


# The stack: 2 channels of 12-bit values, 7 slices of 20 x 30, voxel 0.2 x 0.2 x 1.25 um.
NZ, NC, NY, NX = 7, 2, 20, 30
DX, DZ = 0.2, 1.25
rng = np.random.default_rng(11)
stack = rng.integers(0, 4096, size=(NZ, NC, NY, NX), dtype=np.uint16)
stack[:, :, 3:6, 4:9] = 0  # a few empty columns
path = os.path.join(temp, "render_stack.tif")
tifffile.imwrite(path, stack, imagej=True, resolution=(1 / DX, 1 / DX),
                 metadata={"spacing": DZ, "unit": "um", "axes": "ZCYX"})

reader = ConfocalStackReader(FileName=path)
reader.UpdatePipeline()
image = servermanager.Fetch(reader)
check("reader spacing from the tifffile ImageJ metadata",
      np.allclose(image.GetSpacing(), (DX, DX, DZ), rtol=1e-12), image.GetSpacing())
reader.UpdatePropertyInformation()
kind, where = reader.GetProperty("StackKind")[0], reader.GetProperty("SpacingSource")[0]
check("reader StackKind and SpacingSource", kind == "ImageJ hyperstack" and where == "ImageJ",
      (kind, where))

# Normalised columns as (z, y, x, channel), y as VTK's (the reader flips rows), z from the back
# (k = 0) to the front (the eye is on the +z side).
v = np.moveaxis(stack[:, :, ::-1, :].astype(np.float64) / 4095.0, 1, -1)
centre = [(NX - 1) * DX / 2, (NY - 1) * DX / 2, (NZ - 1) * DZ / 2]
EYE_Z = 100.0
dvr = ConfocalVolumeRendering(
    Input=reader, OutputSize=[NX, NY], AutomaticCamera=0, ParallelProjection=1,
    Position=[centre[0], centre[1], EYE_Z], FocalPoint=centre, ViewUp=[0, 1, 0],
    ParallelScale=NY * DX / 2, ValueRange=[0, 4095])


def render(array="Intensity", **properties):
    for name, value in properties.items():
        setattr(dvr, name, value)
    return confocaldvr.paraview.fetch_image(dvr, array)


close("MIP = column maximum", render(Mode=1), v.max(axis=0), 1e-6)
close("AIP = column mean", render(Mode=3), v.mean(axis=0), 2e-6)
close("SIP = column sum x dz", render(Mode=2), v.sum(axis=0) * DZ, 1e-5)
close("Exact traversal MIP = column maximum", render(Mode=1, Traversal=1), v.max(axis=0), 1e-6)

# FIP with a threshold: the first value above it seen from the eye, i.e. from the top slice.
T = 0.6
above = v[::-1] > T
first = np.where(above.any(axis=0), np.take_along_axis(
    v[::-1], above.argmax(axis=0)[None], axis=0)[0], 0.0)
close("FIP above Threshold, from the eye", render(Mode=0, Traversal=0, Threshold=T), first, 1e-6)

# Depth of MIP: from the camera plane to the centre plane of the maximum nearest the eye, the
# nearer of the two channels' (-1 where no channel has a value above 0).
nearest_max = NZ - 1 - np.argmax(v[::-1] == v.max(axis=0)[None], axis=0)
depth = np.where(v.max(axis=0) > 0, EYE_Z - nearest_max * DZ, np.inf).min(axis=-1)
depth = np.where(np.isfinite(depth), depth, -1.0)[..., None]
check("a few columns are empty (Depth -1 there)", (depth == -1).sum() == 15, (depth == -1).sum())
close("Depth of MIP", render("Depth", Mode=1, ComputeDepth=1), depth, 1e-4)
dvr.ComputeDepth = 0


# Compositing, eq. 5's convention: I <- e_k + t_k I from the back (k = 0), starting at I0.
def composite(transparency, emission, i0):
    total = np.full(v.shape[1:], i0)
    for k in range(NZ):
        total = emission[k] + transparency[k] * total
    return total


t, i0 = 0.7, 0.25
counted = v > 0.3
btf = composite(np.where(counted, t, 1.0), np.where(counted, v, 0.0), i0)
close("BtF, transparency model (Threshold, Transparency, BackgroundIntensity)",
      render(Mode=4, Threshold=0.3, Transparency=t, BackgroundIntensity=i0), btf, 2e-6)
close("FtB = BtF with TerminationTolerance 0",
      render(Mode=5, TerminationTolerance=0.0), btf, 2e-6)

# The transfer-function model: opacity per micrometre a(v) = 0.8 v, a sample of length dz.
alpha = 1.0 - (1.0 - 0.8 * v) ** DZ
dvr.OpacityModel = 1
dvr.OpacityTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 0.8, 0.5, 0.0]
close("FtB, opacity transfer function, value emission",
      render(Mode=5), composite(1.0 - alpha, v * alpha, i0), 1e-4)
close("BtF, opacity transfer function, unit emission",
      render(Mode=4, EmissionModel=1), composite(1.0 - alpha, alpha, i0), 1e-4)
dvr.OpacityModel = 0
dvr.EmissionModel = 0

# Trilinear samples every 0.625 um (SampleDistance 3.125 voxels of 0.2 um): the steps end on the
# slices, where the interpolant has its kinks, so the midpoint rule is exact: AIP = column mean.
close("Trilinear AIP (Traversal, SampleDistance)",
      render(Mode=3, Traversal=2, SampleDistance=0.625 / DX), v.mean(axis=0), 2e-6)
dvr.Traversal = 0

# Channel colours: RGBA = sum_c colour_c * Intensity_c; alpha 1 for the projections.
dvr.ChannelColors = [0.0, 0.0, 1.0, 1.0, 0.5, 0.0]
mip = render(Mode=1)
rgba = render("RGBA")
colours = np.array([[0.0, 0.0, 1.0], [1.0, 0.5, 0.0]])
close("ChannelColors in RGBA", rgba[..., :3], mip @ colours, 1e-6)
close("RGBA alpha of a projection", rgba[..., 3], np.ones(mip.shape[:2]), 0)
dvr.ChannelColors = []
close("default colours (red, green) after clearing ChannelColors", render("RGBA")[..., :3],
      mip @ np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]), 1e-6)

# Lights: a repeatable property of (x, y, z, intensity, positional) tuples.
dvr.Lights = [1, 0, 0, 0.5, 0, 0, 0, 100, 2, 1]
state = str(dvr.GetClientSideObject())
check("Lights reach the filter", "Lights: 2" in state and "positional (0, 0, 100)" in state
      and "intensity 2" in state, state[state.find("Lights:"):][:200])
dvr.Lights = []
check("Lights cleared", "Lights: 0 (headlight)" in str(dvr.GetClientSideObject()))

# Shading, lights and a central camera from an oblique eye, against confocal-render.
phantom_args = ["--phantom", "paramecium-18"]
render_args = ["--mode", "btf", "--size", "120x90", "--camera-position", "150,-60,120",
               "--focal-point", "98,98,22", "--view-up", "0,0,1", "--view-angle", "35",
               "--range", "0,255", "--threshold", "51", "--transparency", "0.8",
               "--ambient", "0.1", "--shade", "--light", "1,1,2,0.8", "--light", "-1,0,1,0.4",
               "--phong", "0.3,0.25,0.5,0.3,8", "--traversal", "exact"]
reference = os.path.join(temp, "render_shaded.tif")
subprocess.run([confocal_render, *phantom_args, *render_args, "--float", "-o", reference],
               check=True)
phantom = ConfocalPhantom(Preset="paramecium-18")
shaded = ConfocalVolumeRendering(
    Input=phantom, OutputSize=[120, 90], Mode=4, AutomaticCamera=0, Position=[150, -60, 120],
    FocalPoint=[98, 98, 22], ViewUp=[0, 0, 1], ViewAngle=35, ValueRange=[0, 255],
    Threshold=51 / 255, Transparency=0.8, BackgroundIntensity=0.1, Shade=1,
    Lights=[1, 1, 2, 0.8, 0, -1, 0, 1, 0.4, 0], AmbientLightIntensity=0.3, Ambient=0.25,
    Diffuse=0.5, Specular=0.3, SpecularPower=8, Traversal=1)
ours = confocaldvr.paraview.fetch_image(shaded)[::-1, :, 0]  # top row first, as in the file
theirs = tifffile.imread(reference)
close("shaded central-projection BtF = confocal-render --float", ours, theirs, 1e-6)
check("the shaded image is not empty", float(theirs.max()) > 0.1, theirs.max())
shaded.TwoSidedLighting = 0
check("TwoSidedLighting changes the shaded image",
      np.abs(confocaldvr.paraview.fetch_image(shaded)[::-1, :, 0] - theirs).max() > 1e-3)

# The Hanning filter (eq. 14-16) by brute force: every voxel the weighted mean of the
# (2n+1)^3 voxels around it, weight 1/2 (1 + cos(pi d / r)) of the distance d from the line
# through it along p (r in units of the smallest spacing), neighbours outside left out.
def hanning(volume, spacing, direction, n, radius):
    p = np.asarray(direction, dtype=np.float64) / np.linalg.norm(direction)
    r = radius * min(spacing)
    nz, ny, nx = volume.shape[:3]
    padded = np.pad(volume, [(n, n), (n, n), (n, n)] + [(0, 0)] * (volume.ndim - 3),
                    constant_values=np.nan)
    total = np.zeros(volume.shape)
    weights = np.zeros(volume.shape)
    for dz in range(-n, n + 1):
        for dy in range(-n, n + 1):
            for dx in range(-n, n + 1):
                offset = np.array([dx * spacing[0], dy * spacing[1], dz * spacing[2]])
                d = np.linalg.norm(np.cross(p, offset))
                if d >= r:
                    continue
                c = 0.5 * (1 + np.cos(np.pi * d / r))
                shifted = padded[n + dz:n + dz + nz, n + dy:n + dy + ny, n + dx:n + dx + nx]
                inside = ~np.isnan(shifted)
                total += np.where(inside, c * np.nan_to_num(shifted), 0.0)
                weights += np.where(inside, c, 0.0)
    return total / weights


line = ConfocalHanningLineFilter(Input=reader, Direction=[1, 2, -3], NeighbourhoodSize=2,
                                 ActivityRadius=2.6, ValueRange=[0, 4095])
line.UpdatePipeline()
filtered = vtk_to_numpy(servermanager.Fetch(line).GetPointData().GetScalars())
close("Hanning line filter (Direction, NeighbourhoodSize, ActivityRadius, ValueRange)",
      filtered.reshape(NZ, NY, NX, NC), hanning(v, (DX, DX, DZ), [1, 2, -3], 2, 2.6), 2e-6)
# The renderer's filter along its rays (here -z, parallel): the column means of the volume
# filtered along z, for the exact and the fast method.
along_z = hanning(v, (DX, DX, DZ), [0, 0, 1], 2, 6.5)
for method, name in ((0, "exact"), (1, "fast")):
    close(f"renderer's Hanning filter ({name}): AIP of the filtered volume",
          render(Mode=3, NeighbourhoodSize=2, ActivityRadius=6.5, FilterMethod=method),
          along_z.mean(axis=0), 2e-6)
dvr.NeighbourhoodSize = 0

# The pseudocolour filter on the volume: fixed windows, colours, a hidden channel.
colour = ConfocalPseudocolor(Input=reader, AutoWindow=0, ChannelWindows=[100, 3000, 500, 4000],
                             ChannelColors=[1.0, 0.0, 1.0, 0.0, 1.0, 0.5])
colour.UpdatePipeline()
rgb = servermanager.Fetch(colour)
values = vtk_to_numpy(rgb.GetPointData().GetArray("RGB")).reshape(NZ, NY, NX, 3)
raw = np.moveaxis(stack[:, :, ::-1, :].astype(np.float64), 1, -1)
w0 = np.clip((raw[..., 0] - 100) / 2900, 0, 1)
w1 = np.clip((raw[..., 1] - 500) / 3500, 0, 1)
expected = np.clip(w0[..., None] * [1, 0, 1] + w1[..., None] * [0, 1, 0.5], 0, 1)
close("pseudocolour with ChannelWindows and ChannelColors", values, expected, 1e-6)
colour.ChannelVisibility = [1, 0]
colour.UpdatePipeline()
values = vtk_to_numpy(servermanager.Fetch(colour).GetPointData().GetArray("RGB"))
close("pseudocolour with channel 1 hidden", values.reshape(NZ, NY, NX, 3),
      w0[..., None] * [1, 0, 1], 1e-6)
# Automatic windows: nearest-rank percentiles (positions chosen away from halves).
auto = ConfocalPseudocolor(Input=reader, LowPercentile=7, HighPercentile=91)
auto.UpdatePipeline()
values = vtk_to_numpy(servermanager.Fetch(auto).GetPointData().GetArray("RGB"))
windows = [np.percentile(raw[..., c], [7, 91], method="nearest") for c in range(NC)]
wins = [np.clip((raw[..., c] - lo) / (hi - lo), 0, 1) for c, (lo, hi) in enumerate(windows)]
close("pseudocolour with automatic percentile windows", values.reshape(NZ, NY, NX, 3),
      np.clip(wins[0][..., None] * [1, 0, 0] + wins[1][..., None] * [0, 1, 0], 0, 1), 1e-6)

# The writer proxy: an ImageJ hyperstack that tifffile reads back with the same voxels.
out = os.path.join(temp, "written_by_paraview.tif")
if os.path.exists(out):
    os.remove(out)
writer = servermanager.writers.ConfocalStackWriter(Input=reader, FileName=out)
writer.UpdatePipeline()
with tifffile.TiffFile(out) as tif:
    written = tif.asarray()
    ij = tif.imagej_metadata or {}
    xres = tif.pages[0].tags["XResolution"].value
check("writer: voxels", written.shape == stack.shape and np.array_equal(written, stack),
      written.shape)
check("writer: z spacing", abs(float(ij.get("spacing", 0)) - DZ) < 1e-9, ij)
check("writer: x resolution", abs(xres[0] / xres[1] - 1 / DX) < 1e-6, xres)

print(f"{passed} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
