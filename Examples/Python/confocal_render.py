"""Renders a confocal stack (or the built-in phantom) to a PNG with the Python package
confocaldvr: the user guide's example (docs/user-guide.md, "From Python"), the same picture as
Examples/MinimalVTK's C++ program (Testing/Examples/test_minimal_vtk.py checks both against
confocal-render).

    PYTHONPATH=build/release/lib/python3.11/site-packages \
        python3 Examples/Python/confocal_render.py out.png [cells.tif]
"""
import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkImagingCore import vtkImageShiftScale
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkCamera

import confocaldvr
from confocaldvr import (vtkConfocalPhantomSource, vtkConfocalPseudocolorFilter,
                         vtkConfocalRayCastFilter, vtkConfocalStackReader)

output = sys.argv[1]
if len(sys.argv) > 2:
    stack = vtkConfocalStackReader()
    stack.SetFileName(sys.argv[2])
else:
    stack = vtkConfocalPhantomSource()
    stack.SetPreset("paramecium-18")

dvr = vtkConfocalRayCastFilter()            # volume in, image out
dvr.SetInputConnection(stack.GetOutputPort())
dvr.SetModeToBackToFront()
dvr.SetThreshold(0.15)                       # normalised: each channel's range maps to [0, 1]
dvr.SetTransparency(0.85)
dvr.SetBackgroundIntensity(0.2)
dvr.ShadeOn()                                # Phong, one headlight
dvr.SetOutputSize(400, 300)
colour = vtkConfocalPseudocolorFilter()      # channels windowed and coloured: "RGB", float
colour.SetInputConnection(dvr.GetOutputPort())
try:
    volume = confocaldvr.update(stack)       # raises PipelineError naming what failed
except confocaldvr.PipelineError as error:
    sys.exit(f"confocal_render.py: {error}")

camera = vtkCamera()                         # e.g. your renderer's GetActiveCamera()
camera.SetViewAngle(15.0)
dvr.SetCamera(camera)
dvr.ResetCamera(volume)                      # frame the stack from +z
camera.Elevation(-30.0)
camera.OrthogonalizeViewUp()
camera.Dolly(1.8)
image = confocaldvr.update(colour)

rgb = vtk_to_numpy(image.GetPointData().GetArray("RGB")).reshape(300, 400, 3)  # row 0 at the bottom
print(f"{sys.argv[0]}: mean RGB {rgb.mean(axis=(0, 1)).round(3)}")
to_bytes = vtkImageShiftScale()              # [0, 1] -> 0..255
to_bytes.SetInputConnection(colour.GetOutputPort())
to_bytes.SetScale(255.0)
to_bytes.SetOutputScalarTypeToUnsignedChar()
to_bytes.ClampOverflowOn()
png = vtkPNGWriter()
png.SetInputConnection(to_bytes.GetOutputPort())
png.SetFileName(output)
png.Write()
