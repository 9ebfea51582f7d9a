# Example programs. The command-line helpers they share live in Common/.
add_library(confocal_program_support STATIC
  Common/confocalCommandLine.cxx
  Common/confocalProgramSupport.cxx)
target_include_directories(confocal_program_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_link_libraries(confocal_program_support
  PUBLIC  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE OpenImageIO::OpenImageIO confocal_warnings)

# confocal-render: the command line users live in.
add_executable(confocal-render
  ConfocalRender/confocal-render.cxx
  ConfocalRender/confocalRenderOptions.cxx)
target_compile_definitions(confocal-render PRIVATE "CONFOCALDVR_VERSION=\"${PROJECT_VERSION}\"")
target_link_libraries(confocal-render PRIVATE
  confocal_program_support confocal_warnings
  ConfocalDVR::IO ConfocalDVR::Filters ConfocalDVR::Rendering)
install(TARGETS confocal-render RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# phong-spheres: the recursive Phong ray tracer of the paper's Fig. 5. Its VTK-free kernel is a
# library of its own (the test links it); eq. 1 comes from Rendering/confocalPhong.h and the
# camera from the Rendering module's confocalRayCamera.
add_library(confocal_phong_spheres STATIC
  PhongSpheres/confocalPhongScene.cxx
  PhongSpheres/confocalPhongTracer.cxx)
target_include_directories(confocal_phong_spheres PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/PhongSpheres")
target_link_libraries(confocal_phong_spheres
  PUBLIC  ConfocalDVR::Rendering Threads::Threads
  PRIVATE confocal_warnings)
add_executable(phong-spheres PhongSpheres/phong-spheres.cxx)
target_link_libraries(phong-spheres PRIVATE
  confocal_phong_spheres confocal_program_support OpenImageIO::OpenImageIO confocal_warnings)
install(TARGETS phong-spheres RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
