# The phantom: a synthetic confocal stack with a known clean volume (ground truth).
set(phantom_classes
  vtkConfocalPhantomSource)
set(phantom_kernels
  confocalPhantomGeometry
  confocalPhantomModel
  confocalRandom)

# The 2D processing of the paper's Fig. 6: FIP, MIP, SIP, AIP along an axis.
set(projection_classes
  vtkIntensityProjectionFilter)
set(projection_kernel_headers
  confocalIntensityProjection.h)

# The paper's neighbourhood filter (§3.2, eq. 14-16) along one direction; its kernel is shared
# with the ray caster's fast path.
set(hanning_classes
  vtkHanningLineFilter)
set(hanning_kernels
  confocalHanningFilter)

vtk_module_add_module(ConfocalDVR::Filters
  CLASSES        ${phantom_classes} ${projection_classes} ${hanning_classes}
  PRIVATE_CLASSES ${phantom_kernels} ${hanning_kernels}
  PRIVATE_HEADERS ${projection_kernel_headers})
vtk_module_compile_options(ConfocalDVR::Filters PRIVATE ${CONFOCAL_WARNING_FLAGS})
