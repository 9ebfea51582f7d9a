"""Run by every rank of `mpirun -np N pvbatch --symmetric mpi_representation.py PLUGIN OUT`: for
each case of OUT/views.json its stack shown as "Confocal Volume" in a render view (IceT
composites the ranks' images in the order of their bounds), the screenshot saved by rank 0 as
OUT/np<N>-<k>.png.
As a client of a pvserver: `pvpython mpi_representation.py PLUGIN OUT HOST:PORT` connects
first, loads the plugin on both sides and saves OUT/client-0.png for the second case."""
import json
import sys

from paraview.simple import *  # noqa: F401,F403 (pvbatch's usual namespace)
from vtkmodules.vtkParallelCore import vtkMultiProcessController

plugin, out = sys.argv[1], sys.argv[2]
with open(f"{out}/views.json") as f:
    views = json.load(f)
if len(sys.argv) > 3:
    host, port = sys.argv[3].rsplit(":", 1)
    Connect(host, int(port))
    LoadPlugin(plugin, remote=True, ns=globals())
    prefix, views = "client", views[1:2]  # (the first view that needs ghost voxels)
else:
    prefix = f"np{vtkMultiProcessController.GetGlobalController().GetNumberOfProcesses()}"
LoadPlugin(plugin, remote=False, ns=globals())

SIZE = [160, 128]
reader = ConfocalStackReader(FileName=views[0]["stack"])
view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
view.UseLight = 0
view.EnableRenderOnInteraction = 0
# FXAA (on in pvbatch's render views) smooths edges of the composited picture under MPI but not
# of the 1-rank one (up to 35/255 at the cell's silhouette): off, so that the pictures compare
# our renderer and IceT's compositing, not a screen-space filter.
view.UseFXAA = 0
display = Show(reader, view)
display.SetRepresentationType("Confocal Volume")
ColorBy(display, ("POINTS", "Intensity"))
# Under pvbatch --symmetric every rank runs this script, and ColorBy fits the colour map to the
# data the rank holds (its slab: 0..1736, 0..3084, 0..1753 on 3 ranks): one range for all.
GetColorTransferFunction("Intensity").RescaleTransferFunction(0.0, 4095.0)
GetOpacityTransferFunction("Intensity").RescaleTransferFunction(0.0, 4095.0)
display.ConfocalExposure = 0.5  # (the automatic exposure depends on the whole picture)
display.ConfocalThreshold = 0.1
display.ConfocalTransparency = 0.85
# The cameras Reset Camera chose for the views that ask for it, with their clipping ranges.
cameras = {}
for k, case in enumerate(views):
    reader.FileName = case["stack"]
    display.ConfocalMode = case["mode"]
    display.ConfocalTraversal = case["traversal"]
    display.ConfocalNeighbourhoodSize = case["hanning"]
    display.ConfocalFilterMethod = case["fast"]
    display.ConfocalBackgroundIntensity = case["background"]
    display.Shade = case["shade"]
    view.CameraPosition = case["eye"]
    view.CameraFocalPoint = case["focus"]
    view.CameraViewUp = case["up"]
    view.CameraParallelProjection = 1  # (the fast Hanning path is cheapest for parallel rays)
    view.CameraParallelScale = 16
    if case.get("reset"):
        view.CameraParallelProjection = 0
        reader.UpdatePipeline()
        view.ResetCamera()
    SaveScreenshot(f"{out}/{prefix}-{k}.png", view, ImageResolution=SIZE)
    if case.get("reset"):
        camera = view.GetActiveCamera()
        cameras[str(k)] = (list(camera.GetPosition()) + list(camera.GetFocalPoint()) +
                           list(camera.GetClippingRange()))
if prefix != "client":
    # A user's first steps in a new view: open a stack, show it, Reset Camera. The view's bounds
    # are then the representation's (under MPI its pieces' boxes) and must not depend on the
    # number of ranks.
    stack = ConfocalStackReader(FileName=views[-1]["stack"])
    fresh = CreateView("RenderView")
    fresh.ViewSize = SIZE
    fresh.UseFXAA = 0
    shown = Show(stack, fresh)
    shown.SetRepresentationType("Confocal Volume")
    shown.ConfocalExposure = 1.0
    shown.ConfocalMode = 1  # MIP
    fresh.ResetCamera()
    SaveScreenshot(f"{out}/{prefix}-fresh.png", fresh, ImageResolution=SIZE)
    cameras["fresh"] = list(fresh.CameraPosition) + list(fresh.CameraFocalPoint)
if vtkMultiProcessController.GetGlobalController().GetLocalProcessId() == 0:
    with open(f"{out}/{prefix}-cameras.json", "w") as f:
        json.dump(cameras, f)
