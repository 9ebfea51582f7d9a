# Benchmarks (Google Benchmark). They print ratios against a baseline measured in the same
# process; they are not tests. A smoke run of each is registered with the label "benchmark".
set(CONFOCAL_BENCHMARK_TEMP_DIR "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${CONFOCAL_BENCHMARK_TEMP_DIR}")

add_executable(BenchmarkProjection BenchmarkProjection.cxx)
target_link_libraries(BenchmarkProjection PRIVATE benchmark::benchmark confocal_warnings
  ConfocalDVR::IO ConfocalDVR::Filters VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(BenchmarkProjection PRIVATE
  "CONFOCAL_BENCHMARK_TEMP_DIR=\"${CONFOCAL_BENCHMARK_TEMP_DIR}\"")
add_test(NAME benchmark.projection.smoke
  COMMAND BenchmarkProjection --presets=paramecium-18 --benchmark_min_time=0.01)
set_tests_properties(benchmark.projection.smoke PROPERTIES LABELS benchmark)

# Ray casting against VTK's volume mappers, speed against error (docs/benchmarks.md). VTK's
# OpenGL needs an X display: the smoke run goes through xvfb-run; without it the program finds
# no display and the test is skipped (exit code 77).
add_executable(BenchmarkRayCast BenchmarkRayCast.cxx BenchmarkRayCastScenes.cxx
  BenchmarkRayCastRenderers.cxx)
target_include_directories(BenchmarkRayCast PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Common")
target_link_libraries(BenchmarkRayCast PRIVATE benchmark::benchmark confocal_warnings
  ConfocalDVR::IO ConfocalDVR::Filters ConfocalDVR::Rendering VTK::CommonCore
  VTK::CommonDataModel VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::IOImage VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS BenchmarkRayCast
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
set(raycast_json "${CONFOCAL_BENCHMARK_TEMP_DIR}/raycast-smoke.json")
if (CONFOCAL_XVFB_RUN)
  add_test(NAME benchmark.raycast.smoke
    COMMAND "${CONFOCAL_XVFB_RUN}" -a -s "-screen 0 1024x768x24"
      "$<TARGET_FILE:BenchmarkRayCast>" --smoke --benchmark_min_time=0.01
      "--json=${raycast_json}")
else ()
  add_test(NAME benchmark.raycast.smoke COMMAND BenchmarkRayCast --smoke "--json=${raycast_json}")
endif ()
set_tests_properties(benchmark.raycast.smoke PROPERTIES LABELS benchmark SKIP_RETURN_CODE 77
  ENVIRONMENT LP_NUM_THREADS=2 FIXTURES_SETUP raycast_json)
# The speed-against-error plot of docs/benchmarks.md, drawn from the smoke run's JSON.
add_test(NAME benchmark.raycast.plot
  COMMAND "${CONFOCAL_PYTHON3}" "${PROJECT_SOURCE_DIR}/scripts/plot-speed-error.py"
    "${raycast_json}" "${CONFOCAL_BENCHMARK_TEMP_DIR}/raycast-smoke.png")
set_tests_properties(benchmark.raycast.plot PROPERTIES LABELS benchmark
  FIXTURES_REQUIRED raycast_json)

# The Hanning neighbourhood filter (eq. 14-16): exact and fast paths against the unfiltered
# rendering, and the fast path's error (docs/hanning.md).
add_executable(BenchmarkHanning BenchmarkHanning.cxx)
target_link_libraries(BenchmarkHanning PRIVATE benchmark::benchmark confocal_warnings
  ConfocalDVR::IO ConfocalDVR::Filters ConfocalDVR::Rendering VTK::CommonCore
  VTK::CommonDataModel VTK::RenderingCore)
add_test(NAME benchmark.hanning.smoke COMMAND BenchmarkHanning --smoke)
set_tests_properties(benchmark.hanning.smoke PROPERTIES LABELS benchmark)
# Not a test: the Hanning filter's quality study (scripts/hanning-quality-study.sh).
add_executable(HanningQualityStudy HanningQualityStudy.cxx StudyImages.cxx)
target_link_libraries(HanningQualityStudy PRIVATE confocal_warnings ConfocalDVR::IO
  ConfocalDVR::Filters ConfocalDVR::Rendering VTK::CommonCore VTK::CommonDataModel
  VTK::ImagingGeneral VTK::IOImage VTK::RenderingCore)
# Not a test: the Hanning filter's resolution study (scripts/hanning-resolution-study.sh).
add_executable(HanningResolutionStudy HanningResolutionStudy.cxx StudyImages.cxx)
target_link_libraries(HanningResolutionStudy PRIVATE confocal_warnings ConfocalDVR::Filters
  ConfocalDVR::Rendering VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::RenderingCore)

# Peak memory of confocal-render against the raw volume, per mode (docs/hardening.md, "Memory
# bounds"); the full run is `memory_peak.py --render confocal-render` (paramecium-56).
add_test(NAME benchmark.memory.smoke
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/memory_peak.py"
    --render "$<TARGET_FILE:confocal-render>" --smoke)
set_tests_properties(benchmark.memory.smoke PROPERTIES LABELS benchmark)

# The Hanning filter with the eye in and near the cell: fig18 and a path through the cell, fast
# against exact and unfiltered (docs/hanning.md, "The eye inside: measured"); the full run is
# `hanning_orbit.py --render confocal-render` (512 x 512, eleven cameras).
add_test(NAME benchmark.hanning-orbit.smoke
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/hanning_orbit.py"
    --render "$<TARGET_FILE:confocal-render>" --smoke)
set_tests_properties(benchmark.hanning-orbit.smoke PROPERTIES LABELS benchmark)

# vtkConfocalVolumeMapper in a render window: frames per second while turning, still frames
# against the filter (docs/benchmarks.md, "The volume mapper").
add_executable(BenchmarkVolumeMapper BenchmarkVolumeMapper.cxx)
target_link_libraries(BenchmarkVolumeMapper PRIVATE confocal_warnings ConfocalDVR::Filters
  ConfocalDVR::Rendering ConfocalDVR::RenderingVolume VTK::CommonCore VTK::CommonDataModel
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume)
vtk_module_autoinit(TARGETS BenchmarkVolumeMapper MODULES VTK::RenderingOpenGL2)
if (CONFOCAL_XVFB_RUN)
  add_test(NAME benchmark.volume-mapper.smoke
    COMMAND "${CONFOCAL_XVFB_RUN}" -a -s "-screen 0 1024x768x24 -noreset"
      "$<TARGET_FILE:BenchmarkVolumeMapper>" --smoke)
else ()
  add_test(NAME benchmark.volume-mapper.smoke COMMAND BenchmarkVolumeMapper --smoke)
endif ()
set_tests_properties(benchmark.volume-mapper.smoke PROPERTIES LABELS benchmark
  SKIP_RETURN_CODE 77)

# Not a test: one scene of BenchmarkRayCast rendered by our filter alone, without an X display
# (instruction counts under callgrind, quick timings while optimising).
add_executable(ProfileRayCast ProfileRayCast.cxx BenchmarkRayCastScenes.cxx
  BenchmarkRayCastRenderers.cxx)
target_include_directories(ProfileRayCast PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Common")
target_link_libraries(ProfileRayCast PRIVATE confocal_warnings ConfocalDVR::IO
  ConfocalDVR::Filters ConfocalDVR::Rendering VTK::CommonCore VTK::CommonDataModel
  VTK::ImagingCore VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume
  VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS ProfileRayCast
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
