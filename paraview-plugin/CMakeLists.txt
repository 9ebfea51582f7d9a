# The ParaView plugin: server-manager XML over the four modules, which stay free of ParaView.
# The modules are built (and client-server wrapped here) by the top level.
set(xml_files
  xml/ConfocalReaders.xml
  xml/ConfocalSources.xml
  xml/ConfocalFilters.xml
  xml/ConfocalRendering.xml)

paraview_add_plugin(ConfocalDVR
  VERSION            "${PROJECT_VERSION}"
  MODULES            ConfocalDVR::Common ConfocalDVR::IO ConfocalDVR::Filters ConfocalDVR::Rendering
  SERVER_MANAGER_XML ${xml_files}
  PYTHON_MODULES     confocaldvr.py
  SOURCES            ConfocalDVRPluginStartup.cxx ConfocalDVRPluginStartup.h
  INITIALIZERS       ConfocalDVRPluginStartup
  EXTRA_INCLUDES     ConfocalDVRPluginStartup.h)
target_include_directories(ConfocalDVR PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")

# The macro that copies a view's camera to the renderer (Macros > Import new macro...).
install(FILES macros/ConfocalCameraFromView.py
  DESTINATION "${CMAKE_INSTALL_DATADIR}/ConfocalDVR/macros")
