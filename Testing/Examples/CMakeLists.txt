# End-to-end tests of the example programs.
add_test(NAME confocal-render.cli
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_confocal_render.py"
    "$<TARGET_FILE:confocal-render>" "${CONFOCAL_TEST_TEMP_DIR}/cli")
