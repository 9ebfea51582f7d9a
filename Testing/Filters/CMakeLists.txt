# The phantom source and its model.
confocal_add_gtest(TestConfocalPhantomSource
  SOURCES   TestConfocalPhantomSource.cxx
  LIBRARIES ConfocalDVR::Filters ConfocalDVR::IO VTK::CommonCore VTK::CommonDataModel)

# Axis projections (Fig. 6): brute force and ImageJ's Z Project.
confocal_add_gtest(TestIntensityProjectionFilter
  SOURCES   TestIntensityProjectionFilter.cxx
  LIBRARIES ConfocalDVR::Filters ConfocalDVR::IO VTK::CommonCore VTK::CommonDataModel)
confocal_add_gtest(TestIntensityProjectionImageJ
  SOURCES   TestIntensityProjectionImageJ.cxx
  LIBRARIES ConfocalDVR::Filters VTK::CommonCore VTK::CommonDataModel OpenImageIO::OpenImageIO
  LABELS    imagej)

# The Hanning line filter (eq. 14-16) and its kernel against brute force.
confocal_add_gtest(TestHanningLineFilter
  SOURCES   TestHanningLineFilter.cxx
  LIBRARIES ConfocalDVR::Filters ConfocalDVR::IO VTK::CommonCore VTK::CommonDataModel
            VTK::CommonExecutionModel)
