# The ParaView plugin: server-manager XML over the modules, which stay free of ParaView, and the
# "Confocal Volume" representation (Representation/, which needs ParaView's RemotingViews). All
# are built by the top level (confocal_modules) and client-server wrapped here.
set(xml_files
  xml/ConfocalReaders.xml
  xml/ConfocalSources.xml
  xml/ConfocalFilters.xml
  xml/ConfocalRendering.xml
  xml/ConfocalRepresentation.xml)

# The pure-Python part of the package confocaldvr (Wrapping/Python/confocaldvr; the folder
# here is a link to it), embedded so that `import confocaldvr` works after LoadPlugin wherever
# the plugin is installed; the package then finds the wrapped modules beside the plugin.
set(python_files
  confocaldvr/__init__.py
  confocaldvr/paraview.py)

paraview_add_plugin(ConfocalDVR
  VERSION            "${PROJECT_VERSION}"
  MODULES            ${confocal_modules}
  SERVER_MANAGER_XML ${xml_files}
  PYTHON_MODULES     ${python_files}
  SOURCES            ConfocalDVRPluginStartup.cxx ConfocalDVRPluginStartup.h
  INITIALIZERS       ConfocalDVRPluginStartup
  EXTRA_INCLUDES     ConfocalDVRPluginStartup.h)
target_include_directories(ConfocalDVR PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")

# The macro that copies a view's camera to the renderer (Macros > Import new macro...).
install(FILES macros/ConfocalCameraFromView.py
  DESTINATION "${CMAKE_INSTALL_DATADIR}/ConfocalDVR/macros")
