cmake_minimum_required(VERSION 3.25)

# C as well as CXX: ParaView's FindHDF5 runs a C try_compile.
project(ConfocalDVR
  VERSION 0.1.0
  DESCRIPTION "Direct volume rendering of confocal-microscope stacks"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(CONFOCAL_BUILD_TESTING "Build the tests and benchmarks" ON)
option(CONFOCAL_BUILD_BENCHMARKS
  "With the tests, build the benchmarks and studies of Testing/Benchmarks" ON)
option(CONFOCAL_WITH_PARAVIEW "Build the ParaView plugin when the ParaView SDK is found" ON)
set(CONFOCAL_SANITIZE "" CACHE STRING "Sanitizers for our code, e.g. address,undefined")
# Not with sanitizers: python3 cannot load an ASan-instrumented extension module.
if (CONFOCAL_SANITIZE)
  set(confocal_python_default OFF)
else ()
  set(confocal_python_default ON)
endif ()
option(CONFOCAL_WRAP_PYTHON "Build the Python package confocaldvr when VTK is wrapped for Python"
  ${confocal_python_default})

# VTK comes either with the ParaView SDK (VTK 9.2) or on its own (Debian's VTK 9.1).
# Only VTK API of 9.1 is used, so both work; the plugin needs ParaView.
set(confocal_vtk_components
  CommonColor CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  CommonTransforms FiltersCore FiltersGeneral FiltersGeometry FiltersSources ImagingCore
  ImagingGeneral
  IOImage IOLegacy IOXML RenderingCore RenderingOpenGL2 RenderingUI RenderingVolume
  RenderingVolumeOpenGL2 RenderingFreeType InteractionStyle)
if (CONFOCAL_WITH_PARAVIEW)
  find_package(ParaView 5.11 QUIET)
endif ()
if (ParaView_FOUND)
  message(STATUS "ConfocalDVR: ParaView ${ParaView_VERSION} found; the plugin will be built")
else ()
  message(STATUS "ConfocalDVR: ParaView not found; building without the plugin")
endif ()
# Without the plugin (CONFOCAL_WITH_PARAVIEW off) the ParaView SDK's VTK still serves, if it is
# the VTK installed: its CMake package lives under ParaView's.
find_package(VTK 9.1 REQUIRED COMPONENTS ${confocal_vtk_components}
  OPTIONAL_COMPONENTS Python WrappingPythonCore
  HINTS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/vtk")
message(STATUS "ConfocalDVR: VTK ${VTK_VERSION}")
find_package(OpenImageIO REQUIRED)
find_package(Threads REQUIRED)

# Warnings for our code only (VTK's headers come in as system includes). Each module adds them
# with vtk_module_compile_options, executables and tests through confocal_warnings.
set(CONFOCAL_WARNING_FLAGS -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough)
add_library(confocal_warnings INTERFACE)
target_compile_options(confocal_warnings INTERFACE ${CONFOCAL_WARNING_FLAGS})
if (CONFOCAL_SANITIZE)
  add_compile_options(-fsanitize=${CONFOCAL_SANITIZE} -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${CONFOCAL_SANITIZE})
endif ()

# The VTK modules, a folder each with its vtk.module (module ConfocalDVR::<folder>): Common
# (shared by the others), IO, Filters, Rendering (the CPU ray caster, no OpenGL) and
# RenderingVolume (the ray caster as a volume mapper in render windows). A new module is one
# more name here; the Python package wraps each of them (Wrapping/Python). With ParaView, also
# the plugin's representation module (ParaView's RemotingViews, not wrapped for Python), built
# here since a plugin cannot build modules into a package that already has some.
set(confocal_module_folders
  Common
  IO
  Filters
  Rendering
  RenderingVolume)
list(TRANSFORM confocal_module_folders PREPEND "ConfocalDVR::"
  OUTPUT_VARIABLE confocal_library_modules)
set(confocal_module_dirs ${confocal_module_folders})
set(confocal_requested_modules ${confocal_library_modules})
if (ParaView_FOUND)
  list(APPEND confocal_module_dirs paraview-plugin/Representation)
  list(APPEND confocal_requested_modules ConfocalDVR::ParaViewRepresentation)
endif ()
list(TRANSFORM confocal_module_dirs PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
vtk_module_find_modules(confocal_module_files ${confocal_module_dirs})
vtk_module_scan(
  MODULE_FILES     ${confocal_module_files}
  REQUEST_MODULES  ${confocal_requested_modules}
  PROVIDES_MODULES confocal_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES             ${confocal_modules}
  INSTALL_EXPORT      ConfocalDVR
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/ConfocalDVR"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/ConfocalDVR"
  VERSION             "${PROJECT_VERSION}"
  TEST_DIRECTORY_NAME NONE)

# The CMake package of the modules, for applications (find_package(ConfocalDVR)).
include(CMakePackageConfigHelpers)
set(confocal_package_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/ConfocalDVR")
configure_file(cmake/ConfocalDVRConfig.cmake.in "${confocal_package_dir}/ConfocalDVRConfig.cmake"
  @ONLY)
write_basic_package_version_file("${confocal_package_dir}/ConfocalDVRConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${confocal_package_dir}/ConfocalDVRConfig.cmake"
  "${confocal_package_dir}/ConfocalDVRConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ConfocalDVR")

# The Python package (Wrapping/Python), when VTK itself is wrapped for Python.
if (CONFOCAL_WRAP_PYTHON AND VTK_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore)
  add_subdirectory(Wrapping/Python)
  set(CONFOCAL_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/${confocal_python_destination}")
else ()
  message(STATUS "ConfocalDVR: no Python package (CONFOCAL_WRAP_PYTHON off, or VTK not wrapped"
    " for Python)")
  set(CONFOCAL_PYTHON_PACKAGE_DIR "")
endif ()

add_subdirectory(Examples)

if (ParaView_FOUND)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/paraview-plugin/paraview.plugin"
    PROVIDES_PLUGINS  confocal_plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS              ${confocal_plugins}
    TARGET               ConfocalDVR_plugins
    INSTALL_EXPORT       ConfocalDVRPlugins
    CMAKE_DESTINATION    "${CMAKE_INSTALL_LIBDIR}/cmake/ConfocalDVR"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    # For PV_PLUGIN_CONFIG_FILE. Not "*.xml": ParaView 5.11 loads every .xml file of a
    # PV_PLUGIN_PATH directory as a plugin named after it, and one named ConfocalDVR would
    # stop the real plugin from loading (Testing/ParaView/test_plugin_install.py).
    PLUGINS_FILE_NAME    "ConfocalDVR.plugins"
    ADD_INSTALL_RPATHS   ON)
endif ()

if (CONFOCAL_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()
