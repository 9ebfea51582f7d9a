vtk_module_find_package(PACKAGE OpenImageIO)

# The confocal stack reader and writer (VTK adapters over OpenImageIO).
set(classes
  vtkConfocalStackReader
  vtkConfocalStackWriter)

# The stack layout every producer writes, and the VTK-free kernels the reader and writer use:
# the TIFF directory walker, ImageJ and OME-XML metadata, units, file series, page placement,
# memory checks before large allocations.
set(nowrap_classes
  vtkConfocalStackMetadata
  vtkConfocalThreads
  confocalFileSeries
  confocalImageJ
  confocalMemory
  confocalOmeXml
  confocalStackLayout
  confocalTiffStructure
  confocalUnits)

vtk_module_add_module(ConfocalDVR::IO
  CLASSES        ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
vtk_module_link(ConfocalDVR::IO PRIVATE OpenImageIO::OpenImageIO)
vtk_module_compile_options(ConfocalDVR::IO PRIVATE ${CONFOCAL_WARNING_FLAGS})
