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

# Every input the fuzzers ever found a problem with (regressions/), and the seeds (Testing/Data,
# the fixtures and make_seeds.py's descriptions, written here as scripts/fuzz.sh does), replayed:
# no crash, no sanitizer report, a clean error or a valid image.
set(confocal_fuzz_seeds "${CONFOCAL_TEST_TEMP_DIR}/fuzz-seeds")
add_test(NAME fuzz.seeds.write
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py"
    --fixtures "${CONFOCAL_FIXTURES_DIR}" --out "${confocal_fuzz_seeds}")
# (With ImageJ, after the palettes ImageJ saves into the fixtures' imagej/: seeds too.)
set(confocal_seed_fixtures tiff_fixtures)
if (CONFOCAL_XVFB_RUN AND CONFOCAL_JAVA AND CONFOCAL_IMAGEJ_JAR)
  set(confocal_seed_fixtures imagej_fixtures)
endif ()
set_tests_properties(fuzz.seeds.write PROPERTIES FIXTURES_SETUP fuzz_seeds
  FIXTURES_REQUIRED ${confocal_seed_fixtures} LABELS fuzz)
add_test(NAME fuzz.regressions.tiff
  COMMAND FuzzStackReaderReplay "${CMAKE_CURRENT_SOURCE_DIR}/regressions/tiff"
    "${confocal_fuzz_seeds}/tiff")
add_test(NAME fuzz.regressions.description
  COMMAND FuzzStackDescriptionReplay "${CMAKE_CURRENT_SOURCE_DIR}/regressions/description"
    "${confocal_fuzz_seeds}/description")
set_tests_properties(fuzz.regressions.tiff fuzz.regressions.description PROPERTIES
  FIXTURES_REQUIRED fuzz_seeds LABELS fuzz ENVIRONMENT "CONFOCAL_MEMORY_LIMIT=256M")
