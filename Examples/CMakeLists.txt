# Example programs. The command-line helpers they share live in Common/.
# Installed programs find the installed ConfocalDVR libraries next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
add_library(confocal_program_support STATIC
  Common/confocalCommandLine.cxx
  Common/confocalProgramSupport.cxx)
target_include_directories(confocal_program_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Common")
target_link_libraries(confocal_program_support
  PUBLIC  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE OpenImageIO::OpenImageIO confocal_warnings)
# The options the programs share that make a pipeline: the stack (files or the phantom) and
# the camera.
add_library(confocal_program_scene STATIC
  Common/confocalCameraOptions.cxx
  Common/confocalStackInput.cxx)
target_link_libraries(confocal_program_scene
  PUBLIC  confocal_program_support ConfocalDVR::IO ConfocalDVR::Filters VTK::RenderingCore
  PRIVATE confocal_warnings)

# confocal-render: the command line users live in.
add_executable(confocal-render
  ConfocalRender/confocal-render.cxx
  ConfocalRender/confocalPictureAspect.cxx
  ConfocalRender/confocalRenderOptions.cxx)
target_compile_definitions(confocal-render PRIVATE "CONFOCALDVR_VERSION=\"${PROJECT_VERSION}\"")
target_link_libraries(confocal-render PRIVATE
  confocal_program_scene confocal_warnings
  ConfocalDVR::IO ConfocalDVR::Filters ConfocalDVR::Rendering)
install(TARGETS confocal-render RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# confocal-view: an interactive viewer (a VTK window, the trackball camera and our mapper).
add_executable(confocal-view ConfocalView/confocal-view.cxx)
target_link_libraries(confocal-view PRIVATE
  confocal_program_scene confocal_warnings
  ConfocalDVR::IO ConfocalDVR::Filters ConfocalDVR::RenderingVolume
  VTK::IOImage VTK::InteractionStyle VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingUI)
vtk_module_autoinit(TARGETS confocal-view
  MODULES VTK::InteractionStyle VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingUI)
install(TARGETS confocal-view RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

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

# confocal-compare: surface fitting (Marching Cubes, VTK's OpenGL) against our DVR, side by side
# (the paper's Fig. 9 vs Fig. 15). Its Otsu kernel is VTK-free (the test checks it).
add_executable(confocal-compare
  ConfocalCompare/confocal-compare.cxx
  ConfocalCompare/confocalCompareOptions.cxx
  ConfocalCompare/confocalComparePicture.cxx
  ConfocalCompare/confocalOtsu.cxx)
target_compile_definitions(confocal-compare PRIVATE "CONFOCALDVR_VERSION=\"${PROJECT_VERSION}\"")
target_link_libraries(confocal-compare PRIVATE
  confocal_program_scene confocal_warnings
  ConfocalDVR::IO ConfocalDVR::Filters ConfocalDVR::Rendering
  VTK::FiltersCore VTK::ImagingCore VTK::IOXML VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS confocal-compare
  MODULES VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
install(TARGETS confocal-compare RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# The same comparison as a pvbatch script (ParaView's pipeline and the plugin).
install(FILES ConfocalCompare/confocal_compare.py
  DESTINATION "${CMAKE_INSTALL_DATADIR}/ConfocalDVR/examples")

# The minimal VTK application of the user guide, built with the rest.
add_subdirectory(MinimalVTK)
