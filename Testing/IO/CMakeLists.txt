# Tests of IO: the VTK-free kernels, the stack reader against files written by tifffile,
# oiiotool and ImageJ (Testing/Data), the writer against tifffile and ImageJ, the ParaView proxy.
set(io_libraries ConfocalDVR::IO VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::CommonMisc)

confocal_add_gtest(TestConfocalStackReader
  SOURCES   TestConfocalStackReader.cxx
  LIBRARIES ${io_libraries}
  FIXTURES  tiff_fixtures)
