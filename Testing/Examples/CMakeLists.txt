# End-to-end tests of the example programs.
add_test(NAME confocal-render.cli
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_confocal_render.py"
    "$<TARGET_FILE:confocal-render>" "${CONFOCAL_TEST_TEMP_DIR}/cli")

# The Phong ray tracer of Fig. 5: its kernel against eq. 1 by hand, and the phong-spheres program.
confocal_add_gtest(TestPhongSpheres
  SOURCES   TestPhongSpheres.cxx
  LIBRARIES confocal_phong_spheres OpenImageIO::OpenImageIO)
target_compile_definitions(TestPhongSpheres PRIVATE
  "PHONG_SPHERES_EXECUTABLE=\"$<TARGET_FILE:phong-spheres>\"")
add_dependencies(TestPhongSpheres phong-spheres)
