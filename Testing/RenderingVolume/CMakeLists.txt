# vtkConfocalVolumeMapper in real render windows: one GoogleTest executable run under Xvfb (one X
# server for all its tests).
add_executable(TestConfocalVolumeMapper TestConfocalVolumeMapper.cxx
  "${CMAKE_CURRENT_SOURCE_DIR}/../Common/confocalTestMain.cxx")
target_link_libraries(TestConfocalVolumeMapper PRIVATE GTest::gtest confocal_warnings
  ConfocalDVR::RenderingVolume ConfocalDVR::Rendering ConfocalDVR::Filters ConfocalDVR::IO
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingVolume)
target_include_directories(TestConfocalVolumeMapper PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Common")
vtk_module_autoinit(TARGETS TestConfocalVolumeMapper
  MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume)
if (CONFOCAL_XVFB_RUN)
  add_test(NAME rendering.volume-mapper
    COMMAND "${CONFOCAL_XVFB_RUN}" -a -s "-screen 0 1024x768x24 -noreset"
      $<TARGET_FILE:TestConfocalVolumeMapper>)
  set_tests_properties(rendering.volume-mapper PROPERTIES LABELS xvfb TIMEOUT 600)
  if (CONFOCAL_SANITIZE)
    # Mesa's llvmpipe leaves the two 56-byte blocks of the confocal-compare tests at exit once the
    # ray-cast image is drawn as a textured quad (not when the mapper draws nothing); LeakSanitizer
    # cannot name their allocator (JIT code, no frame pointers). Address and undefined-behaviour
    # checks stay on; the mapper's own allocations are checked by its tests without OpenGL.
    set_tests_properties(rendering.volume-mapper PROPERTIES
      ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif ()
endif ()
