# Pseudocolour and window/level: channels to an RGBA picture (Fig. 4 and 12 of the paper).
set(colour_classes
  vtkConfocalPseudocolorFilter)
set(colour_kernel_headers
  confocalPseudocolor.h)

# Direct volume rendering along arbitrary rays (§2.2-3.2): camera, traversals (3D Bresenham,
# exact voxel walk, trilinear), compositing (eq. 5-6), Phong (eq. 1), empty-space skipping, the
# Hanning neighbourhood filter (eq. 14-16; its kernel is in Filters).
set(raycast_classes
  vtkConfocalRayCastFilter)
set(raycast_kernels
  confocalHanningSums
  confocalPieceCompositing
  confocalRayCamera
  confocalVolumeGeometry)
# The core under the VTK adapters (the filter, the volume mapper): caches, threads, abort.
set(raycast_private_classes
  vtkConfocalDistributedRendering
  vtkConfocalRayCastEngine)
set(raycast_kernel_headers
  confocalBlockGrid.h
  confocalCompositing.h
  confocalFilterChoice.h
  confocalFilteredVolume.h
  confocalHanningSampler.h
  confocalPhong.h
  confocalRayBox.h
  confocalRayCaster.h
  confocalRayIntegrators.h
  confocalRenderSettings.h
  confocalSampleEvaluators.h
  confocalSkipGrid.h
  confocalTransferTable.h
  confocalVolumeSampler.h
  confocalVoxelTraversal.h)

# The engine's rendering per scalar type (vtkConfocalRayCastEngineRender.txx; other types are
# rendered from a copy as double, vtkConfocalRayCastEngine::Render). Every type's kernels in one
# translation unit were the longest step of the build: CMake writes one per group of types, which
# compile in parallel.
set(engine_render_sources)
foreach (group IN ITEMS
    "8|signed char|unsigned char"
    "16|short|unsigned short"
    "Float|float"
    "Double|double")
  string(REPLACE "|" ";" types "${group}")
  list(POP_FRONT types name)
  set(CONFOCAL_ENGINE_INSTANTIATIONS "")
  foreach (type IN LISTS types)
    string(APPEND CONFOCAL_ENGINE_INSTANTIATIONS "CONFOCAL_RAYCAST_ENGINE_INSTANTIATE(${type})\n")
  endforeach ()
  set(source "${CMAKE_CURRENT_BINARY_DIR}/vtkConfocalRayCastEngineRender${name}.cxx")
  configure_file(vtkConfocalRayCastEngineRender.cxx.in "${source}" @ONLY)
  list(APPEND engine_render_sources "${source}")
endforeach ()

vtk_module_add_module(ConfocalDVR::Rendering
  CLASSES        ${colour_classes} ${raycast_classes}
  PRIVATE_CLASSES ${raycast_kernels} ${raycast_private_classes}
  SOURCES        ${engine_render_sources}
  PRIVATE_HEADERS ${colour_kernel_headers} ${raycast_kernel_headers}
    vtkConfocalRayCastEngineInternals.h
  PRIVATE_TEMPLATES vtkConfocalRayCastEngineRender.txx)
vtk_module_compile_options(ConfocalDVR::Rendering PRIVATE ${CONFOCAL_WARNING_FLAGS})
