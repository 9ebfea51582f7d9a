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
add_test(NAME hardening.interrupt
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_interrupt.py"
    --render "$<TARGET_FILE:confocal-render>" --work "${CONFOCAL_TEST_TEMP_DIR}/interrupt")
set_tests_properties(hardening.interrupt PROPERTIES LABELS hardening)
