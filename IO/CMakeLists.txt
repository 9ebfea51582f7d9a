vtk_module_find_package(PACKAGE OpenImageIO)

# The confocal stack reader and writer (VTK adapters over OpenImageIO).
set(classes
  vtkConfocalStackReader
  vtkConfocalStackWriter)

# The VTK-free kernels the reader and writer use (namespace confocal::io): the TIFF directory
# walker, ImageJ, OME-XML and Zeiss LSM metadata, lookup-table colours, units, file series, page
# placement, memory checks before large allocations, UTF-8 (confocalUtf8.h). The stack layout
# they write is Common's vtkConfocalStackMetadata.
set(kernels
  confocalFileSeries
  confocalImageJ
  confocalLsm
  confocalMemory
  confocalOmeXml
  confocalPalette
  confocalStackLayout
  confocalTiffStructure
  confocalUnits)

set(kernel_headers
  confocalUtf8.h)

vtk_module_add_module(ConfocalDVR::IO
  CLASSES        ${classes}
  PRIVATE_CLASSES ${kernels}
  PRIVATE_HEADERS ${kernel_headers})
vtk_module_link(ConfocalDVR::IO PRIVATE OpenImageIO::OpenImageIO)
vtk_module_compile_options(ConfocalDVR::IO PRIVATE ${CONFOCAL_WARNING_FLAGS})
