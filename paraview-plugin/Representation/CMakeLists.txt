# The plugin's representations (they need ParaView's RemotingViews, so the VTK modules stay free
# of ParaView): "Confocal Volume", ParaView's image volume representation with
# vtkConfocalVolumeMapper; "Confocal Picture", the filter's image drawn as confocal-render's
# picture.
vtk_module_add_module(ConfocalDVR::ParaViewRepresentation
  CLASSES vtkConfocalVolumeRepresentation vtkConfocalPictureRepresentation)
vtk_module_compile_options(ConfocalDVR::ParaViewRepresentation PRIVATE ${CONFOCAL_WARNING_FLAGS})
