# Fuzz targets of vtkConfocalStackReader (docs/hardening.md):
# - FuzzStackReader: arbitrary bytes as a TIFF file;
# - FuzzStackDescription: the bytes as the ImageDescription (and IJMetadata) of a valid TIFF.
# Each is built twice: <target>Replay (any compiler, every build: a main() that runs the target
# on saved inputs, for the regression tests) and, with CONFOCAL_FUZZ on (clang, configured with
# CONFOCAL_SANITIZE=address,undefined,fuzzer-no-link as scripts/fuzz.sh does), the libFuzzer
# binary <target>.
option(CONFOCAL_FUZZ "Build the libFuzzer targets (clang with -fsanitize=fuzzer)" OFF)
if (CONFOCAL_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CONFOCAL_FUZZ needs clang (e.g. CMAKE_CXX_COMPILER=clang++-14), "
    "not ${CMAKE_CXX_COMPILER_ID}")
endif ()

add_library(confocal_fuzz_common STATIC FuzzReaderCommon.cxx)
target_link_libraries(confocal_fuzz_common
  PUBLIC  ConfocalDVR::IO
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
          OpenImageIO::OpenImageIO confocal_warnings)

foreach (target IN ITEMS FuzzStackReader FuzzStackDescription)
  add_executable(${target}Replay ${target}.cxx FuzzReplayMain.cxx)
  target_link_libraries(${target}Replay PRIVATE confocal_fuzz_common confocal_warnings)
  if (CONFOCAL_FUZZ)
    add_executable(${target} ${target}.cxx)
    target_link_libraries(${target} PRIVATE confocal_fuzz_common confocal_warnings)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endif ()
endforeach ()

# Every input the fuzzers ever found a problem with, replayed: no crash, no sanitizer report, a
# clean error or a valid image. The seeds (Testing/Data and the fixtures) too.
add_test(NAME fuzz.regressions.tiff
  COMMAND FuzzStackReaderReplay "${CMAKE_CURRENT_SOURCE_DIR}/regressions/tiff"
    "${CONFOCAL_TEST_DATA_DIR}" "${CONFOCAL_FIXTURES_DIR}")
set_tests_properties(fuzz.regressions.tiff PROPERTIES FIXTURES_REQUIRED tiff_fixtures
  LABELS fuzz)
add_test(NAME fuzz.regressions.description
  COMMAND FuzzStackDescriptionReplay "${CMAKE_CURRENT_SOURCE_DIR}/regressions/description")
set_tests_properties(fuzz.regressions.description PROPERTIES LABELS fuzz)
