# Tests: GoogleTest executables registered with CTest, one test file per class at least.
find_package(GTest 1.12 REQUIRED)
if (CONFOCAL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif ()
include(GoogleTest)

# Debian's python3 (with tifffile and numpy): the first python3 on PATH may be another one.
find_program(CONFOCAL_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(CONFOCAL_OIIOTOOL NAMES oiiotool REQUIRED)
find_program(CONFOCAL_XVFB_RUN NAMES xvfb-run)
find_program(CONFOCAL_JAVA NAMES java)
find_file(CONFOCAL_IMAGEJ_JAR NAMES ij.jar PATHS /usr/share/java NO_DEFAULT_PATH)

set(CONFOCAL_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(CONFOCAL_FIXTURES_DIR "${CMAKE_CURRENT_BINARY_DIR}/Fixtures")
set(CONFOCAL_TEST_TEMP_DIR "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${CONFOCAL_TEST_TEMP_DIR}")

# TIFF fixtures written at test time by third-party writers (tifffile, oiiotool).
add_test(NAME fixtures.write
  COMMAND "${CONFOCAL_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/Fixtures/write_fixtures.py"
    --out "${CONFOCAL_FIXTURES_DIR}" --oiiotool "${CONFOCAL_OIIOTOOL}")
set_tests_properties(fixtures.write PROPERTIES FIXTURES_SETUP tiff_fixtures)

# confocal_add_gtest(<name> SOURCES ... [LIBRARIES ...] [FIXTURES ...] [LABELS ...])
# Builds one GoogleTest executable and registers each of its tests with CTest.
function (confocal_add_gtest name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBRARIES;FIXTURES;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES} "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/Common/confocalTestMain.cxx")
  target_link_libraries(${name} PRIVATE GTest::gtest confocal_warnings ConfocalDVR::IO
    ${arg_LIBRARIES})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/Common")
  target_compile_definitions(${name} PRIVATE
    "CONFOCAL_TEST_DATA_DIR=\"${CONFOCAL_TEST_DATA_DIR}\""
    "CONFOCAL_FIXTURES_DIR=\"${CONFOCAL_FIXTURES_DIR}\""
    "CONFOCAL_TEST_TEMP_DIR=\"${CONFOCAL_TEST_TEMP_DIR}\""
    "CONFOCAL_PYTHON3=\"${CONFOCAL_PYTHON3}\""
    "CONFOCAL_OIIOTOOL=\"${CONFOCAL_OIIOTOOL}\"")
  # (An empty LABELS value would vanish from the list and shift the next property into it.)
  set(properties)
  if (arg_LABELS)
    list(APPEND properties LABELS "${arg_LABELS}")
  endif ()
  if (arg_FIXTURES)
    list(APPEND properties FIXTURES_REQUIRED "${arg_FIXTURES}")
  endif ()
  gtest_discover_tests(${name}
    TEST_PREFIX "${name}."
    DISCOVERY_TIMEOUT 60
    PROPERTIES ${properties})
endfunction ()

# confocal_skip_test(<name> <labels> <what it needs>): a test this build cannot run (a tool or
# a part of the build not found). CTest lists it as "Not Run (Disabled)" instead of leaving it
# out silently.
function (confocal_skip_test name labels needs)
  add_test(NAME ${name} COMMAND "${CMAKE_COMMAND}" -E echo "${name} needs ${needs}")
  set_tests_properties(${name} PROPERTIES DISABLED TRUE LABELS "${labels}")
endfunction ()

# confocal_skip_paraview_test(<name>): a pvbatch test in a build without the plugin.
function (confocal_skip_paraview_test name)
  confocal_skip_test(${name} paraview
    "the ParaView plugin (ParaView 5.11 SDK not found or CONFOCAL_WITH_PARAVIEW off)")
endfunction ()

add_subdirectory(IO)
add_subdirectory(Filters)
add_subdirectory(Rendering)
add_subdirectory(RenderingVolume)
add_subdirectory(Examples)
if (CONFOCAL_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
add_subdirectory(Fuzz)
add_subdirectory(Hardening)
add_subdirectory(Python)
add_subdirectory(Distributed)
if (ParaView_FOUND)
  add_subdirectory(ParaView)
else ()
  confocal_skip_paraview_test(paraview.plugin.pipeline)
  confocal_skip_paraview_test(paraview.plugin.rendering)
  confocal_skip_paraview_test(paraview.plugin.screenshot)
  confocal_skip_paraview_test(paraview.plugin.install)
  confocal_skip_paraview_test(paraview.representation)
  confocal_skip_paraview_test(paraview.gui)
  confocal_skip_paraview_test(paraview.compare.script)
  confocal_skip_paraview_test(paraview.python.embedded)
  confocal_skip_paraview_test(paraview.python.path)
endif ()
