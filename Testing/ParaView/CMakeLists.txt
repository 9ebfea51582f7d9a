# pvbatch tests of the ParaView plugin: the proxies run inside ParaView's server manager.
find_program(CONFOCAL_PVBATCH NAMES pvbatch REQUIRED)
add_test(NAME paraview.plugin.pipeline
  COMMAND "${CONFOCAL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginPipeline.py"
    "$<TARGET_FILE:ConfocalDVR>" "${CONFOCAL_TEST_TEMP_DIR}/paraview")
set_tests_properties(paraview.plugin.pipeline PROPERTIES LABELS paraview)

# The renderer, pseudocolour and writer proxies against closed forms and confocal-render.
add_test(NAME paraview.plugin.rendering
  COMMAND "${CONFOCAL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginRendering.py"
    "$<TARGET_FILE:ConfocalDVR>" "$<TARGET_FILE:confocal-render>"
    "${CONFOCAL_TEST_TEMP_DIR}/paraview-rendering")
set_tests_properties(paraview.plugin.rendering PROPERTIES LABELS paraview)

# Screenshots of ParaView's render views need an X display.
if (CONFOCAL_XVFB_RUN)
  add_test(NAME paraview.plugin.screenshot
    COMMAND "${CONFOCAL_XVFB_RUN}" -a -s "-screen 0 1280x1024x24 -noreset"
      "${CONFOCAL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginScreenshot.py"
      "$<TARGET_FILE:ConfocalDVR>" "$<TARGET_FILE:confocal-render>"
      "${CONFOCAL_TEST_TEMP_DIR}/paraview-screenshot")
  set_tests_properties(paraview.plugin.screenshot PROPERTIES LABELS "paraview;xvfb")
else ()
  confocal_skip_paraview_test(paraview.plugin.screenshot)
endif ()

# The "Confocal Volume" representation against the filter for two cameras, its properties, the
# colour map; the filter's output shown as "Confocal Picture" against confocal-render.
if (CONFOCAL_XVFB_RUN)
  add_test(NAME paraview.representation
    COMMAND "${CONFOCAL_XVFB_RUN}" -a -s "-screen 0 1280x1024x24 -noreset"
      "${CONFOCAL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestConfocalVolumeRepresentation.py"
      "$<TARGET_FILE:ConfocalDVR>" "$<TARGET_FILE:confocal-render>"
      "${CONFOCAL_TEST_TEMP_DIR}/paraview-representation")
  set_tests_properties(paraview.representation PROPERTIES LABELS "paraview;xvfb" COST 50)
else ()
  confocal_skip_paraview_test(paraview.representation)
endif ()

# The real ParaView GUI (its own Xvfb, Qt events replayed): Sources > Confocal Phantom, Apply,
# "Confocal Volume" in the toolbar; the frame against the filter's picture.
find_program(CONFOCAL_PARAVIEW NAMES paraview)
find_program(CONFOCAL_XVFB NAMES Xvfb)
find_program(CONFOCAL_IMPORT NAMES import PATHS /usr/bin NO_DEFAULT_PATH)
if (CONFOCAL_PARAVIEW AND CONFOCAL_XVFB AND CONFOCAL_IMPORT)
  add_test(NAME paraview.gui
    COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_gui.py" "${CONFOCAL_PARAVIEW}"
      "$<TARGET_FILE:ConfocalDVR>" "${CONFOCAL_TEST_TEMP_DIR}/paraview-gui")
  set_tests_properties(paraview.gui PROPERTIES LABELS "paraview;xvfb" TIMEOUT 400)
else ()
  confocal_skip_paraview_test(paraview.gui)
endif ()

# cmake --install into a temporary prefix, then load the plugin from there (PV_PLUGIN_PATH,
# path, PV_PLUGIN_CONFIG_FILE).
add_test(NAME paraview.plugin.install
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin_install.py"
    "${CMAKE_COMMAND}" "${CONFOCAL_PVBATCH}" "${CMAKE_BINARY_DIR}"
    "${CONFOCAL_TEST_TEMP_DIR}/paraview-install")
set_tests_properties(paraview.plugin.install PROPERTIES LABELS paraview COST 33)

# The pvbatch version of confocal-compare against the C++ program.
if (CONFOCAL_XVFB_RUN)
  add_test(NAME paraview.compare.script
    COMMAND "${CONFOCAL_XVFB_RUN}" -a -s "-screen 0 1280x1024x24 -noreset" "${CONFOCAL_PYTHON3}"
      "${CMAKE_CURRENT_SOURCE_DIR}/test_compare_script.py" "${CONFOCAL_PVBATCH}"
      "$<TARGET_FILE:ConfocalDVR>" "${PROJECT_SOURCE_DIR}/Examples/ConfocalCompare/confocal_compare.py"
      "$<TARGET_FILE:confocal-compare>" "${CONFOCAL_TEST_TEMP_DIR}/paraview-compare")
  set_tests_properties(paraview.compare.script PROPERTIES LABELS "paraview;xvfb")
else ()
  confocal_skip_paraview_test(paraview.compare.script)
endif ()

# The package confocaldvr beside the plugin: embedded in the plugin (no PYTHONPATH; it finds the
# wrapped modules beside the plugin) and from PYTHONPATH (the build's package comes first).
foreach (origin IN ITEMS embedded path)
  set(test paraview.python.${origin})
  if (CONFOCAL_PYTHON_PACKAGE_DIR)
    add_test(NAME ${test}
      COMMAND "${CONFOCAL_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPythonPackage.py"
        "$<TARGET_FILE:ConfocalDVR>" ${origin} "${CONFOCAL_PYTHON_PACKAGE_DIR}/confocaldvr")
    if (origin STREQUAL "path")
      set(pythonpath "${CONFOCAL_PYTHON_PACKAGE_DIR}")
    else ()
      set(pythonpath "")
    endif ()
    set_tests_properties(${test} PROPERTIES LABELS "paraview;python"
      ENVIRONMENT "PYTHONPATH=${pythonpath}")
  else ()
    confocal_skip_test(${test} "paraview;python" "the Python package (CONFOCAL_WRAP_PYTHON off)")
  endif ()
endforeach ()
