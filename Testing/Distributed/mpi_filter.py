"""Run by every rank of `mpirun -np N pvbatch --symmetric mpi_filter.py STACK OUT`: the stack reader and
vtkConfocalRayCastFilter asked for piece `rank` of N (as ParaView's views ask), for each case
of CASES. Rank 0 saves the composed pictures (float Intensity and RGBA) and every rank's count
of pages read into OUT/np<N>.npz, for test_distributed.py to compare with the 1-rank run."""
import json
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkParallelCore import vtkMultiProcessController

from confocaldvr import vtkConfocalRayCastFilter, vtkConfocalStackReader

stack, out = sys.argv[1], sys.argv[2]
controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
with open(f"{out}/cases.json") as f:
    cases = json.load(f)

reader = vtkConfocalStackReader()
reader.SetFileName(stack)
results, pages = {}, []
for case in cases:
    f = vtkConfocalRayCastFilter()
    f.SetInputConnection(reader.GetOutputPort())
    f.SetOutputSize(*case["size"])
    f.SetMode(case["mode"])
    f.SetTraversal(case["traversal"])
    f.SetShade(case["shade"])
    f.SetNeighbourhoodSize(case["hanning"])
    f.SetFilterMethod(case["fast"])
    f.SetThreshold(0.1)
    f.SetTransparency(0.85)
    f.SetBackgroundIntensity(case["background"])
    f.SetSampleDistance(0.5)
    f.SetParallelProjection(case["parallel"])
    f.SetViewAngle(30.0)
    f.SetPosition(*case["eye"])
    f.SetFocalPoint(*case["focus"])
    f.SetViewUp(*case["up"])
    f.UpdatePiece(rank, ranks, 0)
    if rank == 0:
        image = f.GetOutput().GetPointData()
        results[case["name"] + ".intensity"] = vtk_to_numpy(image.GetArray("Intensity")).copy()
        results[case["name"] + ".rgba"] = vtk_to_numpy(image.GetArray("RGBA")).copy()
    else:
        assert f.GetOutput().GetNumberOfPoints() == 0, "only rank 0 holds the picture"
    mine, every = vtkIntArray(), vtkIntArray()
    mine.InsertNextValue(reader.GetPagesRead())
    controller.Gather(mine, every, 0)
    pages.append([every.GetValue(r) for r in range(every.GetNumberOfTuples())] if rank == 0 else [])
if rank == 0:
    np.savez(f"{out}/np{ranks}.npz", pages=np.array(pages), **results)
