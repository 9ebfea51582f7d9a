"""pvbatch: the package confocaldvr and the plugin side by side.

After LoadPlugin, `import confocaldvr` gives either the package embedded in the plugin (no
PYTHONPATH: ORIGIN "embedded"; it finds the wrapped modules beside the plugin) or the build's
package on PYTHONPATH (ORIGIN "path"; Python's path comes before ParaView's importer). Either
way the wrapped VTK classes and the plugin's proxies render the same sphere MIP (the disc of
radius 24 voxels, a closed form), the helpers answer under confocaldvr.paraview and under their
old names, and every ConfocalDVR library is mapped from one file only (the wrapped modules and
the plugin share them).

Run by CTest as: pvbatch TestPythonPackage.py PLUGIN ORIGIN PACKAGE_DIR
"""
import os
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403 (ParaView's scripting namespace)
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin, origin, package_dir = sys.argv[1], sys.argv[2], os.path.realpath(sys.argv[3])
LoadPlugin(plugin, remote=False, ns=globals())

import confocaldvr  # noqa: E402
import confocaldvr.paraview  # noqa: E402
from confocaldvr._wrapped import MODULES  # noqa: E402
from confocaldvr import vtkConfocalPhantomSource, vtkConfocalRayCastFilter  # noqa: E402

failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f": {detail}"))
    if not ok:
        failures.append(what)


where = getattr(confocaldvr, "__file__", None)
paths = [os.path.realpath(p) for p in confocaldvr.__path__]
if origin == "embedded":
    check("the package embedded in the plugin", where is None, f"__file__ {where}")
    check("... with the wrapped modules found beside the plugin", paths == [package_dir],
          f"__path__ {paths}")
else:
    check("the package on PYTHONPATH comes first", where is not None and
          os.path.realpath(where) == os.path.join(package_dir, "__init__.py"), f"{where}")

# The sphere, parallel MIP from +z, a pixel per voxel column: the disc (docs/phantom.md).
c = np.arange(64) - 31.5
disc = ((c[:, None] ** 2 + c[None, :] ** 2) <= 24 ** 2).astype(np.float32)
camera = dict(Position=[31.5, 31.5, 200.0], FocalPoint=[31.5, 31.5, 31.5], ParallelScale=32.0)

phantom = vtkConfocalPhantomSource()
phantom.SetPreset("sphere")
caster = vtkConfocalRayCastFilter()
caster.SetInputConnection(phantom.GetOutputPort())
caster.SetModeToMaximumIntensity()
caster.SetOutputSize(64, 64)
caster.SetParallelProjection(True)
caster.SetPosition(*camera["Position"])
caster.SetFocalPoint(*camera["FocalPoint"])
caster.SetParallelScale(camera["ParallelScale"])
wrapped = vtk_to_numpy(confocaldvr.update(caster).GetPointData().GetArray("Intensity"))
check("wrapped classes: the disc", np.array_equal(wrapped.reshape(64, 64), disc))

proxy = ConfocalVolumeRendering(Input=ConfocalPhantom(Preset="sphere"), Mode=1,
                                OutputSize=[64, 64], AutomaticCamera=0, ParallelProjection=1,
                                **camera)
fetched = confocaldvr.paraview.fetch_image(proxy)[..., 0]
check("plugin proxies through confocaldvr.paraview.fetch_image: the disc",
      np.array_equal(fetched, disc))
check("the helpers' old names still answer",
      all(getattr(confocaldvr, name) is getattr(confocaldvr.paraview, name)
          for name in confocaldvr.paraview.__all__))

# One file per ConfocalDVR library: the plugin's modules and the wrapped modules' are the same.
mapped = {}
for line in open("/proc/self/maps"):
    name = line.split()[-1]
    base = os.path.basename(name)
    if base.startswith("libConfocalDVR"):
        mapped.setdefault(base.split(".so")[0], set()).add(os.path.realpath(name))
check("each ConfocalDVR library mapped from one file",
      {"lib" + name for name in MODULES} <= set(mapped) and
      all(len(files) == 1 for files in mapped.values()), f"{mapped}")

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
