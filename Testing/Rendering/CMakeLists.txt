# Pseudocolour and windowing; the channel colours of the fixtures (tifffile's, and ImageJ's
# palettes when ImageJ writes them at test time: Testing/IO/CMakeLists.txt; imagej_fixtures
# requires tiff_fixtures).
set(pseudocolor_fixtures tiff_fixtures)
if (CONFOCAL_XVFB_RUN AND CONFOCAL_JAVA AND CONFOCAL_IMAGEJ_JAR)
  set(pseudocolor_fixtures imagej_fixtures)
endif ()
confocal_add_gtest(TestConfocalPseudocolorFilter
  SOURCES   TestConfocalPseudocolorFilter.cxx
  LIBRARIES ConfocalDVR::Rendering ConfocalDVR::IO VTK::CommonCore VTK::CommonDataModel
            VTK::CommonExecutionModel
  FIXTURES  ${pseudocolor_fixtures}
  LABELS    pseudocolor)
target_include_directories(TestConfocalPseudocolorFilter PRIVATE
  "${PROJECT_SOURCE_DIR}/Testing/IO")
if (CONFOCAL_XVFB_RUN AND CONFOCAL_JAVA AND CONFOCAL_IMAGEJ_JAR)
  target_compile_definitions(TestConfocalPseudocolorFilter PRIVATE CONFOCAL_IMAGEJ_FIXTURES)
endif ()

# The ray caster: VTK-free kernels tested directly, then vtkConfocalRayCastFilter.
foreach (kernel_test IN ITEMS Camera Traversal Compositing Phong BlockGrid)
  confocal_add_gtest(TestRayCast${kernel_test}
    SOURCES   TestRayCast${kernel_test}.cxx
    LIBRARIES ConfocalDVR::Rendering)
endforeach ()
confocal_add_gtest(TestConfocalRayCastFilter
  SOURCES   TestConfocalRayCastFilter.cxx
  LIBRARIES ConfocalDVR::Rendering VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
            VTK::RenderingCore)
confocal_add_gtest(TestConfocalRayCastFilterRobustness
  SOURCES   TestConfocalRayCastFilterRobustness.cxx
  LIBRARIES ConfocalDVR::Rendering VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
            VTK::RenderingCore)
confocal_add_gtest(TestConfocalRayCastHanning
  SOURCES   TestConfocalRayCastHanning.cxx
  LIBRARIES ConfocalDVR::Rendering ConfocalDVR::Filters VTK::CommonCore VTK::CommonDataModel
            VTK::CommonExecutionModel VTK::RenderingCore)

# A volume rendered in pieces (the MPI ranks') and composed, against the whole rendering.
confocal_add_gtest(TestRayCastPieces
  SOURCES   TestRayCastPieces.cxx
  LIBRARIES ConfocalDVR::Rendering VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore)

# Not a test: wall-clock timings of the ray caster (see docs/rendering.md).
add_executable(RayCastTiming RayCastTiming.cxx)
target_include_directories(RayCastTiming PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Common")
target_link_libraries(RayCastTiming PRIVATE confocal_warnings ConfocalDVR::Rendering ConfocalDVR::IO VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel)
