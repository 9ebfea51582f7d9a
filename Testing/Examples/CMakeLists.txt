# End-to-end tests of the example programs.
add_test(NAME confocal-render.cli
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_confocal_render.py"
    "$<TARGET_FILE:confocal-render>" "${CONFOCAL_TEST_TEMP_DIR}/cli")
# COST: the longest tests start first, so that two cores finish together (a clean build has no
# timings of an earlier run for CTest to go by).
set_tests_properties(confocal-render.cli PROPERTIES COST 120)
if (CONFOCAL_SANITIZE)
  # 60 runs of the program, 5 minutes under the sanitizers: its option parsing, errors and
  # writers are run there by hardening.bad-inputs, confocal-render.stacks and the IO tests.
  set_tests_properties(confocal-render.cli PROPERTIES DISABLED TRUE)
endif ()

# The Phong ray tracer of Fig. 5: its kernel against eq. 1 by hand, and the phong-spheres program.
confocal_add_gtest(TestPhongSpheres
  SOURCES   TestPhongSpheres.cxx
  LIBRARIES confocal_phong_spheres OpenImageIO::OpenImageIO)
target_compile_definitions(TestPhongSpheres PRIVATE
  "PHONG_SPHERES_EXECUTABLE=\"$<TARGET_FILE:phong-spheres>\"")
add_dependencies(TestPhongSpheres phong-spheres)

# confocal-compare (surface fitting vs DVR): VTK's OpenGL renders the surface, so an X display.
# Three tests of test_confocal_compare.py's classes, so that CTest runs them in parallel.
if (CONFOCAL_XVFB_RUN)
  foreach (part IN ITEMS "otsu:Otsu" "geometry:SphereClosedForm;SameCamera;Hanning"
                         "outputs:Outputs;ExitCodes")
    string(REPLACE ":" ";" part "${part}")
    list(POP_FRONT part name)
    add_test(NAME confocal-compare.${name}
      COMMAND "${CONFOCAL_XVFB_RUN}" -a -s "-screen 0 1280x1024x24 -noreset" "${CONFOCAL_PYTHON3}"
        "${CMAKE_CURRENT_SOURCE_DIR}/test_confocal_compare.py" "$<TARGET_FILE:confocal-compare>"
        "$<TARGET_FILE:confocal-render>" "${CONFOCAL_TEST_TEMP_DIR}/compare-${name}" ${part})
    set_tests_properties(confocal-compare.${name} PROPERTIES LABELS xvfb)
    if (CONFOCAL_SANITIZE)
      # Mesa's GLX/llvmpipe, loaded through dlopen, leaves two 56-byte blocks at exit that
      # LeakSanitizer attributes to whatever library now lies at their address; leaks of our
      # code are checked by every other test, which runs the same code without OpenGL.
      set_tests_properties(confocal-compare.${name} PROPERTIES
        ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
    endif ()
  endforeach ()
endif ()

# The user guide's minimal VTK application against confocal-render.
add_test(NAME minimal-confocal-dvr
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_minimal_vtk.py"
    "$<TARGET_FILE:minimal-confocal-dvr>" "$<TARGET_FILE:confocal-render>"
    "${CONFOCAL_TEST_TEMP_DIR}/minimal")

# confocal-view as its user runs it: a window on an Xvfb of its own, keys typed with xdotool.
find_program(CONFOCAL_XVFB NAMES Xvfb)
find_program(CONFOCAL_XDOTOOL NAMES xdotool)
if (CONFOCAL_XVFB AND CONFOCAL_XDOTOOL)
  add_test(NAME confocal-view.keys
    COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_confocal_view.py"
      "$<TARGET_FILE:confocal-view>" "${CONFOCAL_TEST_TEMP_DIR}/confocal-view")
  set_tests_properties(confocal-view.keys PROPERTIES LABELS xvfb)
  if (CONFOCAL_SANITIZE)
    set_tests_properties(confocal-view.keys PROPERTIES
      ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif ()
else ()
  add_test(NAME confocal-view.keys COMMAND "${CMAKE_COMMAND}" -E echo "needs Xvfb and xdotool")
  set_tests_properties(confocal-view.keys PROPERTIES DISABLED TRUE)
endif ()
