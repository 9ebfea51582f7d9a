# The "Confocal Volume" representation: ParaView's image volume representation with
# vtkConfocalVolumeMapper. Built by the plugin (it needs ParaView's RemotingViews), so that the
# VTK modules stay free of ParaView.
vtk_module_add_module(ConfocalDVR::ParaViewRepresentation
  CLASSES vtkConfocalVolumeRepresentation)
vtk_module_compile_options(ConfocalDVR::ParaViewRepresentation PRIVATE ${CONFOCAL_WARNING_FLAGS})
