"""Frame times of the "Confocal Volume" representation under `mpirun -np N pvbatch --symmetric`.

The phantom PRESET (each rank generates its z slab) shown in a SIZE x SIZE render view, central
projection, for each mode: BtF shaded and MIP. A first frame fills the caches; then FRAMES frames
each turn the camera by 1 degree, and the median wall time of a frame (cast, compositing,
drawing; the ranks render together) is printed, one JSON line per mode. With one channel, BtF's
pictures are composed by IceT's ordered "over"; MIP, and every mode of a stack of several
channels, by the mapper on rank 0 from the ranks' float pictures (docs/distributed.md), so the
rows compare the two compositings. THREADS (default 0: all cores) sets each rank's threads, so
that 1 rank x 1 thread and N ranks x 1 thread compare the distribution on one machine.
usage: mpirun -np N pvbatch --symmetric benchmark_representation.py PLUGIN PRESET SIZE FRAMES
[THREADS]"""
import json
import statistics
import sys
import time

from paraview.simple import *  # noqa: F401,F403 (pvbatch's usual namespace)
from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.vtkParallelCore import vtkMultiProcessController

plugin, preset, size, frames = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
threads = int(sys.argv[5]) if len(sys.argv) > 5 else 0
if threads > 0:
    vtkSMPTools.Initialize(threads)
controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
LoadPlugin(plugin, remote=False, ns=globals())

source = ConfocalPhantom(Preset=preset)
view = CreateView("RenderView")
view.ViewSize = [size, size]
view.OrientationAxesVisibility = 0
view.UseFXAA = 0
display = Show(source, view)
display.SetRepresentationType("Confocal Volume")
display.ConfocalExposure = 1.0  # (the automatic exposure would differ with the rank count)
display.ConfocalThreshold = 0.1
display.ConfocalTransparency = 0.85
view.ResetCamera()
channels = source.GetDataInformation().GetPointDataInformation().GetArrayInformation(
    0).GetNumberOfComponents()
for name, mode, shade in (("BtF shaded", 4, 1), ("MIP", 1, 0)):
    display.ConfocalMode = mode
    display.Shade = shade
    Render(view)  # caches, ghost voxels
    times = []
    camera = GetActiveCamera()
    for _ in range(frames):
        camera.Azimuth(1.0)
        controller.Barrier()
        start = time.perf_counter()
        Render(view)
        times.append(time.perf_counter() - start)
    if rank == 0:
        composed = ("none" if ranks == 1 else
                    "IceT over" if mode in (4, 5) and channels == 1 else "rank 0")
        print(json.dumps(dict(ranks=ranks, threads=vtkSMPTools.GetEstimatedNumberOfThreads(),
                              preset=preset, channels=channels, size=size, mode=name,
                              composed=composed, frames=frames,
                              median_s=round(statistics.median(times), 4),
                              best_s=round(min(times), 4))), flush=True)
