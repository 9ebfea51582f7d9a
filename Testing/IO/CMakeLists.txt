# Tests of IO: the VTK-free kernels, the stack reader against files written by tifffile,
# oiiotool and ImageJ (Testing/Data), the writer against tifffile and ImageJ, the ParaView proxy.
set(io_libraries ConfocalDVR::IO VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::CommonMisc)

confocal_add_gtest(TestConfocalStackReader
  SOURCES   TestConfocalStackReader.cxx
  LIBRARIES ${io_libraries}
  FIXTURES  tiff_fixtures)

confocal_add_gtest(TestConfocalStackWriter
  SOURCES   TestConfocalStackWriter.cxx
  LIBRARIES ${io_libraries})

# ImageJ 1.53t reads what the writer wrote (headless under Xvfb): label "imagej".
if (CONFOCAL_XVFB_RUN AND CONFOCAL_JAVA AND CONFOCAL_IMAGEJ_JAR)
  confocal_add_gtest(TestConfocalStackWriterImageJ
    SOURCES   TestConfocalStackWriterImageJ.cxx
    LIBRARIES ${io_libraries}
    LABELS    imagej)
  target_compile_definitions(TestConfocalStackWriterImageJ PRIVATE
    "CONFOCAL_XVFB_RUN=\"${CONFOCAL_XVFB_RUN}\""
    "CONFOCAL_JAVA=\"${CONFOCAL_JAVA}\""
    "CONFOCAL_IMAGEJ_JAR=\"${CONFOCAL_IMAGEJ_JAR}\"")
endif ()

confocal_add_gtest(TestConfocalStackMetadata
  SOURCES   TestConfocalStackMetadata.cxx
  LIBRARIES ${io_libraries})

confocal_add_gtest(TestConfocalIOKernels
  SOURCES   TestConfocalIOKernels.cxx
  LIBRARIES ${io_libraries}
  FIXTURES  tiff_fixtures)

# The ParaView proxy (paraview-plugin/xml/ConfocalReaders.xml) through pvbatch: needs the
# ConfocalDVR plugin built in this build tree.
if (ParaView_FOUND)
  find_program(CONFOCAL_PVBATCH NAMES pvbatch)
  if (CONFOCAL_PVBATCH)
    add_test(NAME TestConfocalStackReader.ParaViewProxy
      COMMAND "${CONFOCAL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestConfocalReaderParaView.py"
        "$<TARGET_FILE:ConfocalDVR>" "${CONFOCAL_FIXTURES_DIR}")
    set_tests_properties(TestConfocalStackReader.ParaViewProxy PROPERTIES
      FIXTURES_REQUIRED tiff_fixtures LABELS paraview)
  endif ()
else ()
  confocal_skip_paraview_test(TestConfocalStackReader.ParaViewProxy)
endif ()
