# Tests of IO: the VTK-free kernels, the stack reader against files written by tifffile,
# oiiotool and ImageJ (Testing/Data, and palette stacks ImageJ saves at test time), LSM files
# checked with tifffile, the writer against tifffile and ImageJ, the CLI on these formats, the
# ParaView proxy.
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

# Palette (LUT) stacks that ImageJ itself saves, written at test time by ImageJ 1.53t under Xvfb
# into the fixtures' imagej/ folder (after the other fixtures, which begin by clearing it).
if (CONFOCAL_XVFB_RUN AND CONFOCAL_JAVA AND CONFOCAL_IMAGEJ_JAR)
  add_test(NAME fixtures.imagej
    COMMAND "${CONFOCAL_PYTHON3}" "${PROJECT_SOURCE_DIR}/Testing/Fixtures/write_imagej_fixtures.py"
      --out "${CONFOCAL_FIXTURES_DIR}/imagej" --xvfb-run "${CONFOCAL_XVFB_RUN}"
      --java "${CONFOCAL_JAVA}" --ij-jar "${CONFOCAL_IMAGEJ_JAR}")
  set_tests_properties(fixtures.imagej PROPERTIES FIXTURES_SETUP imagej_fixtures
    FIXTURES_REQUIRED tiff_fixtures LABELS imagej)
  confocal_add_gtest(TestConfocalStackReaderImageJ
    SOURCES   TestConfocalStackReaderImageJ.cxx
    LIBRARIES ${io_libraries}
    FIXTURES  imagej_fixtures
    LABELS    imagej)
endif ()

# The formats through confocal-render: --info (time points, colours, null ranges), --colors auto,
# side projections with the physical aspect ratio; checked with tifffile, numpy and PIL.
add_test(NAME confocal-render.stacks
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_reader_cli.py"
    "$<TARGET_FILE:confocal-render>" "${CONFOCAL_FIXTURES_DIR}" "${CONFOCAL_TEST_TEMP_DIR}/stacks")
set_tests_properties(confocal-render.stacks PROPERTIES FIXTURES_REQUIRED tiff_fixtures COST 35)
# The palette stacks ImageJ saves (fixtures.imagej) through confocal-render.
if (CONFOCAL_XVFB_RUN AND CONFOCAL_JAVA AND CONFOCAL_IMAGEJ_JAR)
  add_test(NAME confocal-render.imagej-palettes
    COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_reader_cli.py"
      "$<TARGET_FILE:confocal-render>" "${CONFOCAL_FIXTURES_DIR}"
      "${CONFOCAL_TEST_TEMP_DIR}/stacks-imagej" imagej)
  set_tests_properties(confocal-render.imagej-palettes PROPERTIES
    FIXTURES_REQUIRED imagej_fixtures LABELS imagej)
else ()
  confocal_skip_test(confocal-render.imagej-palettes imagej "xvfb-run, java and ImageJ (ij.jar)")
endif ()

confocal_add_gtest(TestConfocalStackMetadata
  SOURCES   TestConfocalStackMetadata.cxx
  LIBRARIES ${io_libraries})

# Common's pieces of a distributed stack and channel ranges, as the reader, the phantom source
# and the renderers use them.
confocal_add_gtest(TestConfocalPieces
  SOURCES   TestConfocalPieces.cxx
  LIBRARIES ${io_libraries})
confocal_add_gtest(TestConfocalChannelRanges
  SOURCES   TestConfocalChannelRanges.cxx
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
