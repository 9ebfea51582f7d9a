# pvbatch tests of the ParaView plugin: the proxies run inside ParaView's server manager.
find_program(CONFOCAL_PVBATCH NAMES pvbatch REQUIRED)
add_test(NAME paraview.plugin.pipeline
  COMMAND "${CONFOCAL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginPipeline.py"
    "$<TARGET_FILE:ConfocalDVR>" "${CONFOCAL_TEST_TEMP_DIR}/paraview")
set_tests_properties(paraview.plugin.pipeline PROPERTIES LABELS paraview)
