"""Time and memory per rank of the ray-cast filter under `mpirun -np N pvbatch --symmetric`.

Each rank generates (vtkConfocalPhantomSource, a z slab with its ghost slices) or reads its
piece, renders its part of the picture and rank 0 composes it (vtkConfocalDistributedRendering).
Prints one JSON line per repetition with: ranks, preset, the slowest rank's seconds for the
update, each rank's voxels held, its resident memory before the first update (pvbatch, Python
and the plugin), the peak after it (MiB, getrusage) and the bytes of its volume and output.
THREADS (default 0: all cores) sets each rank's threads, so that 1 rank x 1 thread and N ranks
x 1 thread compare the distribution on one machine. WHAT (default "all") is what every
repetition times: "all" generates the slabs again and renders (a new stack or time point),
"render" generates them once before the first repetition and only renders again (a new
camera: the first repetition also builds the filter's caches of the data). Compare
runs of different N made one after the other on the same machine (docs/distributed.md).
usage: mpirun -np N pvbatch --symmetric benchmark_distributed.py PRESET SIZE REPETITIONS
  [THREADS] [all|render]"""
import json
import resource
import sys
import time

from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkParallelCore import vtkMultiProcessController

from vtkmodules.vtkCommonCore import vtkSMPTools

from confocaldvr import vtkConfocalPhantomSource, vtkConfocalRayCastFilter

preset, size, repetitions = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
threads = int(sys.argv[4]) if len(sys.argv) > 4 else 0
what = sys.argv[5] if len(sys.argv) > 5 else "all"
if what not in ("all", "render"):
    sys.exit(f"benchmark_distributed.py: WHAT is all or render, not {what!r}")
if threads > 0:
    vtkSMPTools.Initialize(threads)
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()

source = vtkConfocalPhantomSource()
source.SetPreset(preset)
# One filter, as in an application: its caches (block grid, value ranges, partial pictures)
# follow the data.
f = vtkConfocalRayCastFilter()
f.SetInputConnection(source.GetOutputPort())
f.SetOutputSize(size, size)
f.SetMode(f.BACK_TO_FRONT)
f.SetTraversal(f.EXACT)
f.SetShade(1)
f.SetThreshold(0.1)
f.SetTransparency(0.85)
f.AutomaticCameraOn()
for repetition in range(repetitions):
    if what == "all":
        source.Modified()  # generate again: the time includes the slab's voxels
    elif repetition == 0:
        # The slab once, with the ghost slices the filter asks for (BtF shaded: 1).
        source.UpdatePiece(rank, ranks, 1 if ranks > 1 else 0)
    f.Modified()  # render again (in "render", as after a change of camera)
    controller.Barrier()
    start = time.perf_counter()
    f.UpdatePiece(rank, ranks, 0)
    seconds = time.perf_counter() - start
    held = source.GetOutput().GetNumberOfPoints()
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    volume = source.GetOutput().GetActualMemorySize() / 1024.0
    output = f.GetOutput().GetActualMemorySize() / 1024.0
    mine, every = vtkDoubleArray(), vtkDoubleArray()
    for value in (seconds, held, rss, before, volume, output):
        mine.InsertNextValue(value)
    controller.Gather(mine, every, 0)
    if rank == 0:
        rows = [[every.GetValue(6 * r + k) for k in range(6)] for r in range(ranks)]
        print(json.dumps(dict(ranks=ranks, preset=preset, size=size, what=what,
                              repetition=repetition,
                              threads=vtkSMPTools.GetEstimatedNumberOfThreads(),
                              seconds=max(r[0] for r in rows),
                              voxels_per_rank=[int(r[1]) for r in rows],
                              peak_rss_mib=[round(r[2]) for r in rows],
                              start_rss_mib=[round(r[3]) for r in rows],
                              volume_mib=[round(r[4]) for r in rows],
                              output_mib=[round(r[5]) for r in rows])), flush=True)
