# Hardening tests (docs/hardening.md): the bad-input matrix of confocal-render, determinism and
# concurrency of the ray caster, abort latency, interruption of confocal-render.

# Every malformed or hostile input and absurd parameter of the table in docs/hardening.md, run
# through confocal-render: the documented exit status and message, no crash, hang, memory
# blow-up or output file; and the table in the docs is the one of the script.
add_test(NAME hardening.bad-inputs
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.py"
    --render "$<TARGET_FILE:confocal-render>" --work "${CONFOCAL_TEST_TEMP_DIR}/bad-inputs"
    --check-table "${PROJECT_SOURCE_DIR}/docs/hardening.md")
set_tests_properties(hardening.bad-inputs PROPERTIES LABELS hardening COST 75)

# Every mode, traversal and filter with 1, 2, 8 threads and repeated; two filters at once;
# AbortExecute from another thread.
confocal_add_gtest(TestRenderingDeterminism
  SOURCES   TestRenderingDeterminism.cxx
  LIBRARIES ConfocalDVR::Rendering ConfocalDVR::Filters VTK::CommonCore VTK::CommonDataModel
            VTK::CommonExecutionModel VTK::RenderingCore
  LABELS    hardening)
target_include_directories(TestRenderingDeterminism PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Rendering")

# SIGINT and SIGTERM stop confocal-render in each phase (phantom, ray casting, turntable, writing
# the GIF and the volume) with status 130 / 143, the message and no output or temporary file,
# within 2 s (the latencies are printed); a second SIGINT kills it at once.
# Under the sanitizers, not the two cases whose phase comes after a long run (50 turntable frames
# before the GIF is written: 90 s; the fast filter's set-up on tobacco-100: 24 s): the release
# build runs them, and the same abort paths are run by the other cases.
set(interrupt_cases)
if (CONFOCAL_SANITIZE)
  set(interrupt_cases --cases "phantom-sigint,phantom-sigterm,render-sigint,render-sigterm,\
turntable-sigint,write-volume-sigint,render-double-sigint")
endif ()
add_test(NAME hardening.interrupt
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_interrupt.py"
    --render "$<TARGET_FILE:confocal-render>" --work "${CONFOCAL_TEST_TEMP_DIR}/interrupt"
    ${interrupt_cases})
set_tests_properties(hardening.interrupt PROPERTIES LABELS hardening COST 60)
