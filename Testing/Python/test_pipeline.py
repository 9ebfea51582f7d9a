"""The Python package end to end: phantom -> axis projection -> ray caster -> pseudocolour ->
stack writer -> reader, each checked against an oracle that is not ConfocalDVR (numpy, the
sphere's closed form, tifffile). Runs under python3 and, in a ParaView build, pvpython.

Run by CTest as: python3 test_pipeline.py TEMP_DIR (PYTHONPATH = the build's package directory)
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from confocaldvr import (vtkConfocalPhantomSource, vtkConfocalPseudocolorFilter,
                         vtkConfocalRayCastFilter, vtkConfocalStackReader,
                         vtkConfocalStackWriter, vtkIntensityProjectionFilter)
import confocaldvr

TEMP = sys.argv[1]
os.makedirs(TEMP, exist_ok=True)
failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f": {detail}"))
    if not ok:
        failures.append(what)


def array(image, name):
    """The point array `name` of a vtkImageData as numpy (z, y, x[, components])."""
    nx, ny, nz = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetArray(name))
    shape = (nz, ny, nx) if values.ndim == 1 else (nz, ny, nx, values.shape[1])
    return values.reshape(shape)


# 1. The sphere phantom (docs/phantom.md): 200 inside (i-31.5)^2 + (j-31.5)^2 + (k-31.5)^2 <=
# 24^2, 0 outside, in a 64^3 uint8 volume.
phantom = vtkConfocalPhantomSource()
phantom.SetPreset("sphere")
volume = array(confocaldvr.update(phantom), "Intensity")
c = np.arange(64) - 31.5
ball = (c[:, None, None] ** 2 + c[None, :, None] ** 2 + c[None, None, :] ** 2) <= 24 ** 2
check("phantom: the sphere's closed form", volume.dtype == np.uint8 and
      np.array_equal(volume, np.where(ball, 200, 0).astype(np.uint8)),
      f"{volume.dtype}, {np.count_nonzero(volume)} voxels set")

# 2. Axis projections along z against numpy's reductions of the same voxels.
projection = vtkIntensityProjectionFilter()
projection.SetInputConnection(phantom.GetOutputPort())
projection.SetAxis(2)
for mode, reduce in (("Maximum", np.max), ("Sum", np.sum), ("Average", np.mean)):
    getattr(projection, f"SetModeTo{mode}")()
    got = array(confocaldvr.update(projection), "Intensity")[0]
    check(f"projection {mode} along z = numpy", np.allclose(got, reduce(volume, axis=0),
                                                            rtol=1e-12, atol=0),
          f"max difference {np.abs(got - reduce(volume, axis=0)).max()}")

# 3. The ray caster: parallel MIP from +z with a pixel per voxel column is the sphere's disc.
mip = vtkConfocalRayCastFilter()
mip.SetInputConnection(phantom.GetOutputPort())
mip.SetModeToMaximumIntensity()
mip.SetOutputSize(64, 64)
mip.SetParallelProjection(True)
mip.SetPosition(31.5, 31.5, 200.0)
mip.SetFocalPoint(31.5, 31.5, 31.5)
mip.SetParallelScale(32.0)
image = array(confocaldvr.update(mip), "Intensity")[0]
disc = (c[:, None] ** 2 + c[None, :] ** 2) <= 24 ** 2
check("ray caster: parallel MIP = the disc", np.array_equal(image, disc.astype(np.float32)),
      f"{np.count_nonzero(image != disc)} pixels differ")

# 4. Pseudocolour with a fixed window [0, 1]: one channel is grey, so RGB = (v, v, v).
colour = vtkConfocalPseudocolorFilter()
colour.SetInputConnection(mip.GetOutputPort())
colour.AutoWindowOff()
colour.SetChannelWindow(0, 0.0, 1.0)
rgb = array(confocaldvr.update(colour), "RGB")[0]
check("pseudocolour: the disc in grey", np.array_equal(rgb, np.repeat(image[..., None], 3, 2)),
      f"shape {rgb.shape}")

# 5. The stack as an ImageJ hyperstack, read by tifffile and by the reader.
path = os.path.join(TEMP, "sphere.tif")
writer = vtkConfocalStackWriter()
writer.SetInputConnection(phantom.GetOutputPort())
writer.SetFileName(path)
check("writer: Write() succeeds", writer.Write() == 1, f"error code {writer.GetErrorCode()}")
try:
    import tifffile
    pages = tifffile.imread(path)
    check("tifffile reads the 64 pages back", np.array_equal(pages, volume[:, ::-1, :]),
          f"shape {pages.shape}")
except ImportError:
    print("note tifffile is not importable here (pvpython); skipped that oracle")
reader = vtkConfocalStackReader()
reader.SetFileName(path)
stack = confocaldvr.update(reader)
check("reader: the same voxels and spacing", np.array_equal(array(stack, "Intensity"), volume)
      and stack.GetSpacing() == phantom.GetOutput().GetSpacing(), f"{stack.GetSpacing()}")

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
