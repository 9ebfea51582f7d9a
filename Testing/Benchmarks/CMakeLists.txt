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
