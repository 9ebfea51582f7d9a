# The phantom source and its model.
confocal_add_gtest(TestConfocalPhantomSource
  SOURCES   TestConfocalPhantomSource.cxx
  LIBRARIES ConfocalDVR::Filters ConfocalDVR::IO VTK::CommonCore VTK::CommonDataModel)

# Axis projections (Fig. 6): brute force and ImageJ's Z Project.
confocal_add_gtest(TestIntensityProjectionFilter
  SOURCES   TestIntensityProjectionFilter.cxx
  LIBRARIES ConfocalDVR::Filters ConfocalDVR::IO VTK::CommonCore VTK::CommonDataModel)
# ImageJ 1.53t headless under Xvfb, as the IO tests: label "imagej", Not Run without the tools.
if (CONFOCAL_XVFB_RUN AND CONFOCAL_JAVA AND CONFOCAL_IMAGEJ_JAR)
  confocal_add_gtest(TestIntensityProjectionImageJ
    SOURCES   TestIntensityProjectionImageJ.cxx
    LIBRARIES ConfocalDVR::Filters VTK::CommonCore VTK::CommonDataModel OpenImageIO::OpenImageIO
    LABELS    imagej)
  target_compile_definitions(TestIntensityProjectionImageJ PRIVATE
    "CONFOCAL_XVFB_RUN=\"${CONFOCAL_XVFB_RUN}\""
    "CONFOCAL_JAVA=\"${CONFOCAL_JAVA}\""
    "CONFOCAL_IMAGEJ_JAR=\"${CONFOCAL_IMAGEJ_JAR}\"")
else ()
  confocal_skip_test(TestIntensityProjectionImageJ imagej "xvfb-run, java and ImageJ's ij.jar")
endif ()

# The Hanning line filter (eq. 14-16) and its kernel against brute force.
confocal_add_gtest(TestHanningLineFilter
  SOURCES   TestHanningLineFilter.cxx
  LIBRARIES ConfocalDVR::Filters ConfocalDVR::IO VTK::CommonCore VTK::CommonDataModel
            VTK::CommonExecutionModel)
