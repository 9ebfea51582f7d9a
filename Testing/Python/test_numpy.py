"""A numpy round trip through vtkmodules.util.numpy_support: a two-channel uint16 stack made in
numpy (random, so that every axis and channel is told apart), projected along each axis and
compared with numpy's reductions, written as an ImageJ hyperstack that tifffile reads back in
ImageJ's order (slice, channel, row from the top, column), and read by the reader into the same
array and spacing (the writer stores no channel names).

Run by CTest as: python3 test_numpy.py TEMP_DIR (PYTHONPATH = the build's package directory)
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkImageData

import confocaldvr
from confocaldvr import (vtkConfocalPseudocolorFilter, vtkConfocalRayCastFilter,
                         vtkConfocalStackReader, vtkConfocalStackWriter, vtkHanningLineFilter,
                         vtkIntensityProjectionFilter)

TEMP = sys.argv[1]
os.makedirs(TEMP, exist_ok=True)
failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f": {detail}"))
    if not ok:
        failures.append(what)


def to_numpy(image):
    """The "Intensity" array of a vtkImageData as (z, y, x, channels)."""
    nx, ny, nz = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetArray("Intensity"))
    return values.reshape(nz, ny, nx, -1)


# A stack in the layout of vtkConfocalStackMetadata: "Intensity", one component per channel,
# named after its channel, spacing in micrometres ("SpacingUnit" um).
nz, ny, nx, channels = 5, 7, 9, 2
spacing = (0.25, 0.5, 2.0)
rng = np.random.default_rng(13)
voxels = rng.integers(0, 4096, size=(nz, ny, nx, channels), dtype=np.uint16)
image = vtkImageData()
image.SetDimensions(nx, ny, nz)
image.SetSpacing(*spacing)
scalars = numpy_to_vtk(voxels.reshape(-1, channels), deep=True)
scalars.SetName("Intensity")
names = ("nucleus", "membrane")
for index, name in enumerate(names):
    scalars.SetComponentName(index, name)
image.GetPointData().SetScalars(scalars)
channel_names = vtkStringArray()
channel_names.SetName("ChannelNames")
for name in names:
    channel_names.InsertNextValue(name)
unit = vtkStringArray()
unit.SetName("SpacingUnit")
unit.InsertNextValue("um")
image.GetFieldData().AddArray(channel_names)
image.GetFieldData().AddArray(unit)
check("numpy -> VTK -> numpy is the identity", np.array_equal(to_numpy(image), voxels))

# Projections along x, y, z against numpy (axis 0 of VTK is numpy's axis 2).
projection = vtkIntensityProjectionFilter()
projection.SetInputData(image)
for axis in range(3):
    projection.SetAxis(axis)
    for mode, reduce in (("Maximum", np.max), ("Sum", np.sum), ("Average", np.mean)):
        getattr(projection, f"SetModeTo{mode}")()
        got = to_numpy(confocaldvr.update(projection))
        expected = np.expand_dims(reduce(voxels.astype(np.float64), axis=2 - axis), 2 - axis)
        check(f"{mode} along axis {'xyz'[axis]} = numpy", got.shape == expected.shape and
              np.allclose(got, expected, rtol=1e-12, atol=0), f"shape {got.shape}")

# The hyperstack as tifffile sees it, and back through the reader.
path = os.path.join(TEMP, "numpy-stack.tif")
writer = vtkConfocalStackWriter()
writer.SetInputData(image)
writer.SetFileName(path)
check("writer: Write() succeeds", writer.Write() == 1, f"error code {writer.GetErrorCode()}")
try:
    import tifffile
    with tifffile.TiffFile(path) as tiff:
        pages = tiff.asarray()
        ij = tiff.imagej_metadata or {}
        x_resolution = tiff.pages[0].tags["XResolution"].value
    # ImageJ's order: slice, channel, row from the top, column.
    check("tifffile: ImageJ's ZCYX order, top row first",
          np.array_equal(pages, voxels.transpose(0, 3, 1, 2)[:, :, ::-1, :]), f"{pages.shape}")
    check("tifffile: ImageJ's spacing and channels", ij.get("spacing") == spacing[2] and
          ij.get("channels") == channels and x_resolution[0] / x_resolution[1] == 1 / spacing[0],
          f"{ij}, XResolution {x_resolution}")
except ImportError:
    print("note tifffile is not importable here; skipped that oracle")

reader = vtkConfocalStackReader()
reader.SetFileName(path)
stack = confocaldvr.update(reader)
check("reader: the same voxels", np.array_equal(to_numpy(stack), voxels))
check("reader: the same spacing", np.allclose(stack.GetSpacing(), spacing, rtol=1e-6),
      f"{stack.GetSpacing()}")

# One rule for the array every algorithm works on: the active point scalars by default,
# another point array with SetInputArrayToProcess. Oracle: the same algorithm on a copy of the
# image where that array is the active scalars.
other = numpy_to_vtk((4095 - voxels).reshape(-1, channels), deep=True)
other.SetName("Other")
image.GetPointData().AddArray(other)
swapped = vtkImageData()
swapped.DeepCopy(image)
swapped.GetPointData().SetActiveScalars("Other")


def outputs(make, configure, source):
    algorithm = make()
    configure(algorithm)
    algorithm.SetInputData(source)
    if isinstance(algorithm, vtkConfocalStackWriter):
        algorithm.SetFileName(os.path.join(TEMP, f"select-{id(source)}.tif"))
        algorithm.Write()
        # What was written, read back (not the bytes: each page carries the time of writing).
        back = vtkConfocalStackReader()
        back.SetFileName(algorithm.GetFileName())
        return [to_numpy(confocaldvr.update(back))]
    data = confocaldvr.update(algorithm).GetPointData()
    return [vtk_to_numpy(data.GetArray(i)).copy() for i in range(data.GetNumberOfArrays())]


def same(a, b):
    return len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b))


camera = lambda f: (f.AutomaticCameraOn(), f.SetOutputSize(16, 12))  # noqa: E731
for make, configure in ((vtkIntensityProjectionFilter, lambda f: f.SetModeToSum()),
                        (vtkConfocalPseudocolorFilter, lambda f: None),
                        (vtkConfocalStackWriter, lambda f: None),
                        (vtkConfocalRayCastFilter, camera),
                        (vtkHanningLineFilter, lambda f: None)):
    def choose(f, configure=configure):
        configure(f)
        f.SetInputArrayToProcess(0, 0, 0, 0, "Other")  # points, by name
    chosen = outputs(make, choose, image)
    active = outputs(make, configure, swapped)
    default = outputs(make, configure, image)
    check(f"{make.__name__}: SetInputArrayToProcess chooses the array, the active scalars by "
          "default", same(chosen, active) and not same(chosen, default))

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
