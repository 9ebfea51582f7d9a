# Pseudocolour and windowing.
confocal_add_gtest(TestConfocalPseudocolorFilter
  SOURCES   TestConfocalPseudocolorFilter.cxx
  LIBRARIES ConfocalDVR::Rendering ConfocalDVR::IO VTK::CommonCore VTK::CommonDataModel)
