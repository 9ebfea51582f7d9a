# The Python package confocaldvr (Wrapping/Python) from Debian's python3, with the build's
# package directory on PYTHONPATH; the pipeline again in pvpython when ParaView is found.
# Without the package (CONFOCAL_WRAP_PYTHON off, e.g. the sanitizer build, or a VTK without
# Python) CTest lists the tests as Not Run.
set(confocal_python_tests
  pipeline
  numpy
  errors)
foreach (name IN LISTS confocal_python_tests)
  set(test "python.${name}")
  if (CONFOCAL_PYTHON_PACKAGE_DIR)
    add_test(NAME ${test}
      COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py"
        "${CONFOCAL_TEST_TEMP_DIR}/python-${name}")
    set_tests_properties(${test} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CONFOCAL_PYTHON_PACKAGE_DIR}")
  else ()
    confocal_skip_test(${test} python
      "the Python package (CONFOCAL_WRAP_PYTHON off, or VTK without Python)")
  endif ()
endforeach ()

if (CONFOCAL_PYTHON_PACKAGE_DIR AND ParaView_FOUND)
  find_program(CONFOCAL_PVPYTHON NAMES pvpython REQUIRED)
  add_test(NAME python.pipeline.pvpython
    COMMAND "${CONFOCAL_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/test_pipeline.py"
      "${CONFOCAL_TEST_TEMP_DIR}/python-pipeline-pvpython")
  set_tests_properties(python.pipeline.pvpython PROPERTIES LABELS "python;paraview"
    ENVIRONMENT "PYTHONPATH=${CONFOCAL_PYTHON_PACKAGE_DIR}")
else ()
  confocal_skip_test(python.pipeline.pvpython "python;paraview" "the Python package and ParaView")
endif ()

# The user guide's Python example (Examples/Python) against confocal-render, as the C++ one.
if (CONFOCAL_PYTHON_PACKAGE_DIR)
  add_test(NAME python.example
    COMMAND "${CONFOCAL_PYTHON3}" "${PROJECT_SOURCE_DIR}/Testing/Examples/test_minimal_vtk.py"
      "${CONFOCAL_PYTHON3}" "${PROJECT_SOURCE_DIR}/Examples/Python/confocal_render.py"
      "$<TARGET_FILE:confocal-render>" "${CONFOCAL_TEST_TEMP_DIR}/python-example")
  set_tests_properties(python.example PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${CONFOCAL_PYTHON_PACKAGE_DIR}")
else ()
  confocal_skip_test(python.example python "the Python package")
endif ()
