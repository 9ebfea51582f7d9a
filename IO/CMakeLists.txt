vtk_module_find_package(PACKAGE OpenImageIO)

# The confocal stack reader and writer; the VTK-free TIFF/ImageJ/OME metadata kernels they use.
set(classes
  vtkConfocalStackReader)
set(nowrap_classes
  vtkConfocalStackMetadata)

vtk_module_add_module(ConfocalDVR::IO
  CLASSES        ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
vtk_module_link(ConfocalDVR::IO PRIVATE OpenImageIO::OpenImageIO)
vtk_module_compile_options(ConfocalDVR::IO PRIVATE ${CONFOCAL_WARNING_FLAGS})
