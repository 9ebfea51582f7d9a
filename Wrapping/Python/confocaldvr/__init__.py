"""ConfocalDVR's VTK classes in Python.

The reader and writer of confocal stacks, the cell phantom, the axis projections, the Hanning
line filter, the ray caster and the pseudocolour filter, wrapped by VTK's Python wrapping (one
extension module per VTK module of ConfocalDVR, named after its library) for the VTK they were
built against: the ParaView SDK's (pvpython, pvbatch, or python3 with python3-paraview) or
Debian's VTK 9.1 (python3 with python3-vtk9). They work with ``vtkmodules`` like any VTK class::

    from vtkmodules.util.numpy_support import vtk_to_numpy
    from confocaldvr import vtkConfocalPhantomSource, vtkConfocalRayCastFilter

    phantom = vtkConfocalPhantomSource()
    phantom.SetPreset("sphere")
    mip = vtkConfocalRayCastFilter()
    mip.SetInputConnection(phantom.GetOutputPort())
    mip.SetModeToMaximumIntensity()
    mip.AutomaticCameraOn()  # from +z, the whole stack in view
    mip.SetOutputSize(64, 64)
    mip.Update()
    image = vtk_to_numpy(mip.GetOutput().GetPointData().GetArray("Intensity"))

VTK reports a failed step (a missing file, a corrupt TIFF, absurd parameters) as an error event
and an empty output: ``confocaldvr.update(algorithm)`` updates instead and raises
``confocaldvr.PipelineError`` with the messages of every algorithm of the pipeline that failed.

The build tree's package is ``<build>/lib/python3.11/site-packages/confocaldvr`` (put its
parent on PYTHONPATH); ``cmake --install`` puts it in the same place under the prefix. The
helpers for paraview.simple are in the submodule ``confocaldvr.paraview``.

The ConfocalDVR plugin embeds this file and ``paraview.py``: after ``LoadPlugin``, ``import
confocaldvr`` works in ParaView's Python shell and in pvbatch without PYTHONPATH, and then finds
the wrapped modules where the build or the install put them beside the plugin. When the
package is on PYTHONPATH, Python finds it first (ParaView's importer of embedded modules comes
last), and both are the same code.

Like ConfocalDVR's programs and plugin (vtkConfocalThreads), importing the package makes
vtkSMPTools parallel where VTK's build defaults to one thread (the ParaView SDK), unless the
VTK_SMP_BACKEND_IN_USE environment variable chose a backend.
"""

import importlib as _importlib
import os as _os
import re as _re
import sys as _sys

__all__ = ["PipelineError", "update"]

# The names of confocaldvr.paraview, reachable here as before they moved there.
_PARAVIEW_HELPERS = ("set_camera_from_view", "set_view_from_renderer", "show_image",
                     "fetch_image")


def _directory_beside_the_plugin():
    """The wrapped modules' directory for the package embedded in the loaded ConfocalDVR
    plugin, or None. The build and the install put the plugin in
    lib/paraview-5.11/plugins/ConfocalDVR/ and the package in lib/pythonX.Y/site-packages/
    (ParaView's and VTK's default layouts); Testing/Python checks both trees."""
    try:
        from paraview.modules.vtkRemotingServerManager import vtkSMProxyManager
    except ImportError:
        return None
    manager = vtkSMProxyManager.GetProxyManager()
    plugins = manager.GetPluginManager().GetLocalInformation() if manager else None
    for i in range(plugins.GetNumberOfPlugins() if plugins else 0):
        if plugins.GetPluginName(i) != "ConfocalDVR" or not plugins.GetPluginLoaded(i):
            continue
        plugin = _os.path.abspath(plugins.GetPluginFileName(i))
        lib = _os.path.join(_os.path.dirname(plugin), "..", "..", "..")
        candidate = _os.path.normpath(_os.path.join(
            lib, "python%d.%d" % _sys.version_info[:2], "site-packages", "confocaldvr"))
        if _os.path.isfile(_os.path.join(candidate, "_wrapped.py")):
            return candidate
    return None


def _use_parallel_backend():
    """vtkConfocalThreads::UseParallelBackend's rule (Common/vtkConfocalThreads.cxx)."""
    if "VTK_SMP_BACKEND_IN_USE" in _os.environ:
        return
    from vtkmodules.vtkCommonCore import vtkSMPTools
    if vtkSMPTools.GetBackend() == "Sequential":
        vtkSMPTools.SetBackend("STDThread")


class PipelineError(RuntimeError):
    """An algorithm of the pipeline reported an error (VTK's ErrorEvent) or failed."""


def update(algorithm, port=0):
    """Updates ``algorithm`` (any vtkAlgorithm) and returns its output data object on ``port``.

    Raises PipelineError if the algorithm or an algorithm upstream of it reported an error, or
    the update failed: its text is each algorithm's message (one line each, prefixed by the
    class), or the executives' if no algorithm said more. VTK alone would print them and leave
    an empty output; while update runs, they go to the exception instead.
    """
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkCommonCore import vtkCommand

    messages = {"algorithm": [], "executive": []}

    def on_error_of(kind):
        @calldata_type(VTK_STRING)
        def on_error(caller, event, text):
            # VTK's text: "ERROR: In FILE, line N\nCLASS (ADDRESS): MESSAGE\n..."
            found = _re.search(r"^\w+ \(0x[0-9a-fA-F]+\): (.*)$", str(text), _re.MULTILINE)
            line = found.group(1) if found else str(text).strip().splitlines()[0]
            messages[kind].append(f"{caller.GetClassName()}: {line}")
        return on_error

    observed, seen = [], set()

    def watch(source):
        if source is None or id(source) in seen:
            return
        seen.add(id(source))
        for emitter, kind in ((source, "algorithm"), (source.GetExecutive(), "executive")):
            observed.append((emitter, emitter.AddObserver(vtkCommand.ErrorEvent,
                                                          on_error_of(kind))))
        for input_port in range(source.GetNumberOfInputPorts()):
            for connection in range(source.GetNumberOfInputConnections(input_port)):
                watch(source.GetInputAlgorithm(input_port, connection))

    watch(algorithm)
    try:
        succeeded = algorithm.GetExecutive().Update(port)
    finally:
        for emitter, tag in observed:
            emitter.RemoveObserver(tag)
    reported = messages["algorithm"] or messages["executive"]
    if reported or not succeeded:
        raise PipelineError("\n".join(reported) or f"{algorithm.GetClassName()}: update failed")
    return algorithm.GetOutputDataObject(port)


# Embedded in the plugin, the package has no directory of its own.
if not __path__:
    _beside = _directory_beside_the_plugin()
    if _beside:
        __path__.append(_beside)

# _wrapped.py is written by the build (Wrapping/Python/CMakeLists.txt): the extension modules
# of that build, in dependency order.
try:
    from ._wrapped import MODULES as _MODULES, VERSION as __version__
except ModuleNotFoundError:
    _MODULES = ()

for _name in _MODULES:
    _module = _importlib.import_module("." + _name, __name__)
    for _key, _value in vars(_module).items():
        if _key.startswith("vtk"):
            globals()[_key] = _value
            __all__.append(_key)
if _MODULES:
    _use_parallel_backend()


def __getattr__(name):
    if name in _PARAVIEW_HELPERS:
        from . import paraview
        return getattr(paraview, name)
    if name.startswith("vtk") and not _MODULES:
        raise AttributeError(
            f"confocaldvr has no {name}: the wrapped modules were not found (this is the "
            "package embedded in the ConfocalDVR plugin, and no build or install of the "
            "package is beside the plugin); put <build>/lib/python3.11/site-packages on "
            "PYTHONPATH")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
