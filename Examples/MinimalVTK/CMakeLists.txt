# minimal-confocal-dvr: ConfocalDVR in a VTK application. Built as part of ConfocalDVR (so that it
# cannot rot) or on its own against an installed ConfocalDVR, as an application would:
#   cmake -S Examples/MinimalVTK -B build-minimal -DCMAKE_PREFIX_PATH=<ConfocalDVR's prefix>
#   cmake --build build-minimal
cmake_minimum_required(VERSION 3.12)
if (NOT TARGET ConfocalDVR::Rendering)
  project(MinimalConfocalDVR LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  find_package(ConfocalDVR REQUIRED) # and the VTK it was built with
endif ()

add_executable(minimal-confocal-dvr minimal-confocal-dvr.cxx)
target_link_libraries(minimal-confocal-dvr PRIVATE
  ConfocalDVR::IO ConfocalDVR::Filters ConfocalDVR::Rendering VTK::ImagingCore VTK::IOImage)
if (TARGET confocal_warnings)
  target_link_libraries(minimal-confocal-dvr PRIVATE confocal_warnings)
endif ()
