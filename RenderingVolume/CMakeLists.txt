# The ray caster in a VTK render window: vtkConfocalVolumeMapper, a vtkVolumeMapper over the
# Rendering module's core (vtkConfocalRayCastEngine), its image drawn as an OpenGL textured quad
# (vtkConfocalImageDisplay). A module of its own so that the data modules stay free of OpenGL.
set(classes
  vtkConfocalVolumeMapper)
set(private_classes
  vtkConfocalImageDisplay)

vtk_module_add_module(ConfocalDVR::RenderingVolume
  CLASSES         ${classes}
  PRIVATE_CLASSES ${private_classes})
vtk_module_compile_options(ConfocalDVR::RenderingVolume PRIVATE ${CONFOCAL_WARNING_FLAGS})
