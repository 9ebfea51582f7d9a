# The Python package confocaldvr: every ConfocalDVR module wrapped by VTK's Python wrapping (an
# extension module per VTK module, named after its library: confocaldvr.ConfocalDVRIO, ...)
# and the pure-Python part (confocaldvr/__init__.py, which gathers the classes, and
# confocaldvr/paraview.py, the paraview.simple helpers that the plugin embeds too). The build
# tree's package is <build>/${confocal_python_destination}/confocaldvr, which is what
# PYTHONPATH needs (the parent directory); cmake --install puts it in the same place under
# the prefix. Only arguments that VTK 9.1's vtk_module_wrap_python knows are used.
vtk_module_python_default_destination(confocal_python_destination)
set(confocal_python_destination "${confocal_python_destination}" PARENT_SCOPE)

# The modules free of ParaView (confocal_library_modules), in the order vtk_module_scan sorted.
string(REPLACE ";" "|" pattern "${confocal_library_modules}")
set(modules ${confocal_modules})
list(FILTER modules INCLUDE REGEX "^(${pattern})$")
vtk_module_wrap_python(
  MODULES             ${modules}
  WRAPPED_MODULES     confocal_python_modules
  PYTHON_PACKAGE      confocaldvr
  MODULE_DESTINATION  "${confocal_python_destination}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  SOABI               "${Python3_SOABI}"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF)

# _wrapped.py: the extension modules of this build, in dependency order (as vtk_module_scan
# sorted them), for __init__.py to import.
set(confocal_python_names)
foreach (module IN LISTS confocal_python_modules)
  _vtk_module_get_module_property("${module}" PROPERTY "library_name" VARIABLE library_name)
  list(APPEND confocal_python_names "\"${library_name}\"")
endforeach ()
list(JOIN confocal_python_names ", " confocal_python_names)
set(package_dir "${CMAKE_BINARY_DIR}/${confocal_python_destination}/confocaldvr")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/_wrapped.py.in"
  "# Written by Wrapping/Python/CMakeLists.txt: the wrapped modules of this build.\n"
  "MODULES = (${confocal_python_names},)\n"
  "VERSION = \"${PROJECT_VERSION}\"\n")
configure_file("${CMAKE_CURRENT_BINARY_DIR}/_wrapped.py.in" "${package_dir}/_wrapped.py"
  COPYONLY)

set(package_files
  confocaldvr/__init__.py
  confocaldvr/paraview.py)
foreach (file IN LISTS package_files)
  configure_file("${file}" "${CMAKE_BINARY_DIR}/${confocal_python_destination}/${file}" COPYONLY)
endforeach ()
install(FILES ${package_files} "${package_dir}/_wrapped.py"
  DESTINATION "${confocal_python_destination}/confocaldvr"
  COMPONENT   python)

message(STATUS "ConfocalDVR: the Python package confocaldvr (${confocal_python_modules}) in "
  "${CMAKE_BINARY_DIR}/${confocal_python_destination}")
