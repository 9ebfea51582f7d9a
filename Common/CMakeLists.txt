# What the other modules share and none of them owns: the stack layout every producer writes
# into a vtkImageData (vtkConfocalStackMetadata), the choice of a parallel vtkSMPTools backend
# (vtkConfocalThreads), the z slabs of a distributed stack (vtkConfocalPieces), the channels'
# value ranges (vtkConfocalChannelRanges; its kernel confocalChannelRanges.h) and the geometric
# vector of the kernels (confocalVec3.h, namespace confocal). None of it is a VTK algorithm, so
# nothing is wrapped for ParaView.
set(nowrap_classes
  vtkConfocalChannelRanges
  vtkConfocalPieces
  vtkConfocalStackMetadata
  vtkConfocalThreads)
set(kernel_headers
  confocalChannelRanges.h
  confocalVec3.h)

vtk_module_add_module(ConfocalDVR::Common
  NOWRAP_CLASSES ${nowrap_classes}
  PRIVATE_HEADERS ${kernel_headers})
vtk_module_compile_options(ConfocalDVR::Common PRIVATE ${CONFOCAL_WARNING_FLAGS})
