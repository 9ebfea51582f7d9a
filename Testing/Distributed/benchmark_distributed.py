"""Time and memory per rank of the ray-cast filter under `mpirun -np N pvbatch --symmetric`.

Each rank generates (vtkConfocalPhantomSource, a z slab with its ghost slices) or reads its
piece, renders its part of the picture and rank 0 composes it (vtkConfocalDistributedRendering).
Prints one JSON line per repetition with: ranks, preset, the slowest rank's seconds for the
update, each rank's voxels held and peak resident memory (MiB, getrusage). Compare runs of
different N made one after the other on the same machine (docs/distributed.md).
usage: mpirun -np N pvbatch --symmetric benchmark_distributed.py PRESET SIZE REPETITIONS"""
import json
import resource
import sys
import time

from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkParallelCore import vtkMultiProcessController

from confocaldvr import vtkConfocalPhantomSource, vtkConfocalRayCastFilter

preset, size, repetitions = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()

source = vtkConfocalPhantomSource()
source.SetPreset(preset)
for repetition in range(repetitions):
    f = vtkConfocalRayCastFilter()
    f.SetInputConnection(source.GetOutputPort())
    f.SetOutputSize(size, size)
    f.SetMode(f.BACK_TO_FRONT)
    f.SetTraversal(f.EXACT)
    f.SetShade(1)
    f.SetThreshold(0.1)
    f.SetTransparency(0.85)
    f.AutomaticCameraOn()
    source.Modified()  # generate again: the time includes the slab's voxels
    controller.Barrier()
    start = time.perf_counter()
    f.UpdatePiece(rank, ranks, 0)
    seconds = time.perf_counter() - start
    held = source.GetOutput().GetNumberOfPoints()
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    mine, every = vtkDoubleArray(), vtkDoubleArray()
    for value in (seconds, held, rss):
        mine.InsertNextValue(value)
    controller.Gather(mine, every, 0)
    if rank == 0:
        rows = [[every.GetValue(3 * r + k) for k in range(3)] for r in range(ranks)]
        print(json.dumps(dict(ranks=ranks, preset=preset, size=size, repetition=repetition,
                              seconds=max(r[0] for r in rows),
                              voxels_per_rank=[int(r[1]) for r in rows],
                              peak_rss_mib=[round(r[2]) for r in rows])), flush=True)
