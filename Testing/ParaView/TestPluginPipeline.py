"""pvbatch test of the ConfocalDVR plugin: the phantom source and the projection filter as
ParaView proxies, checked against closed forms, and the reader -> projection chain against numpy.

Run by CTest as: pvbatch TestPluginPipeline.py PLUGIN TEMP_DIR
"""
import os
import sys

import numpy as np
import tifffile
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin, temp = sys.argv[1], sys.argv[2]
os.makedirs(temp, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def fetch_array(proxy):
    """The point scalars of a proxy's output as (z, y, x, components), x fastest in VTK."""
    proxy.UpdatePipeline()
    data = servermanager.Fetch(proxy)
    dims = data.GetDimensions()
    scalars = data.GetPointData().GetScalars()
    values = vtk_to_numpy(scalars).reshape(dims[2], dims[1], dims[0], -1)
    return data, values


# The analytic sphere: 200 inside (i - 31.5)^2 + (j - 31.5)^2 + (k - 31.5)^2 <= 24^2.
i = np.arange(64) - 31.5
inside = (i[:, None, None] ** 2 + i[None, :, None] ** 2 + i[None, None, :] ** 2) <= 576  # (z, y, x)
sphere = ConfocalPhantom(Preset="sphere")
aip = ConfocalIntensityProjection(Input=sphere, Mode=3, Axis=2)
data, values = fetch_array(aip)
check(data.GetDimensions() == (64, 64, 1), f"AIP dimensions {data.GetDimensions()}")
check(abs(data.GetOrigin()[2] - 31.5) < 1e-12, f"AIP origin z {data.GetOrigin()[2]} (slab centre 31.5)")
expected = 200.0 * inside.sum(axis=0) / 64.0
check(np.allclose(values[0, :, :, 0], expected, rtol=0, atol=1e-12), "AIP of the sphere")

# MIP along x of the cube (16 <= i, j, k <= 47): 200 where 16 <= j, k <= 47.
cube = ConfocalPhantom(Preset="cube")
mip = ConfocalIntensityProjection(Input=cube, Mode=1, Axis=0)
data, values = fetch_array(mip)
check(data.GetDimensions() == (1, 64, 64), f"MIP-x dimensions {data.GetDimensions()}")
jk = np.arange(64)
band = (jk >= 16) & (jk <= 47)
check(np.array_equal(values[:, :, 0, 0], 200 * (band[:, None] & band[None, :])), "MIP-x of the cube")

# FIP with a slab and a threshold: the sphere's first voxel above 100 from slice 40 on.
fip = ConfocalIntensityProjection(Input=sphere, Mode=0, Axis=2, SlabRange=[40, 63], Threshold=100)
data, values = fetch_array(fip)
check(np.array_equal(values[0, :, :, 0], 200 * inside[40:].any(axis=0)), "FIP with slab")

# Reader -> projection: a tifffile ImageJ hyperstack with known spacing; SIP against numpy.
path = os.path.join(temp, "plugin_stack.tif")
rng = np.random.default_rng(7)
stack = rng.integers(0, 4096, size=(9, 2, 20, 30), dtype=np.uint16)  # Z, C, Y, X
tifffile.imwrite(path, stack, imagej=True, resolution=(1 / 0.2, 1 / 0.2),
                 metadata={"spacing": 1.25, "unit": "um", "axes": "ZCYX"})
reader = ConfocalStackReader(FileName=path)
sip = ConfocalIntensityProjection(Input=reader, Mode=2, Axis=2)
data, values = fetch_array(sip)
check(np.allclose(data.GetSpacing(), (0.2, 0.2, 1.25)), f"spacing {data.GetSpacing()}")
reference = stack.astype(np.float64).sum(axis=0)[:, ::-1, :]  # (C, Y flipped to VTK's y up, X)
check(np.array_equal(np.moveaxis(values[0], -1, 0), reference), "SIP of the read stack")

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all plugin pipeline checks passed")
