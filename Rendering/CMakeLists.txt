# Pseudocolour and window/level: channels to an RGBA picture (Fig. 4 and 12 of the paper).
set(colour_classes
  vtkConfocalPseudocolorFilter)
set(colour_kernel_headers
  confocalPseudocolor.h)

vtk_module_add_module(ConfocalDVR::Rendering
  CLASSES        ${colour_classes}
  NOWRAP_HEADERS ${colour_kernel_headers})
vtk_module_compile_options(ConfocalDVR::Rendering PRIVATE ${CONFOCAL_WARNING_FLAGS})
