/**
 * @class vtkConfocalRayCastFilter
 * @brief CPU direct volume rendering of a confocal stack along arbitrary rays (the paper's DVR).
 *
 * Input: a vtkImageData volume with point scalars (the array to process, by default the active
 * point scalars, "Intensity" in the stack layout of vtkConfocalStackMetadata) of any numeric
 * type and 1 to 8 components (channels; an RGB stack is three channels), any spacing (µm),
 * origin and extent. The voxels are read in place: nothing is copied or converted.
 *
 * Output: a 2D vtkImageData of OutputSize W x H (dimensions W x H x 1, spacing 1, origin 0)
 * with point data
 * - "Intensity" (float, one component per channel; the active scalars): the value of the mode,
 *   in units of the value range (see ValueRange);
 * - "RGBA" (float, 4 components): RGB = sum over channels of colour_c * Intensity_c (colours of
 *   SetChannelColor, else the stack's (field data "ChannelColors": an ImageJ LUT, a palette, an
 *   LSM or OME colour), else confocal::rendering::DefaultChannelColors; a colour transfer
 *   function replaces the colour of its channel), not windowed; alpha = 1 - prod_c T_c (T_c the
 *   transmittance of channel c) for compositing, 1 for the projections;
 * - "Depth" (float, when ComputeDepth is on): world distance from the eye (from the camera plane
 *   in parallel projection) along the ray to the first contributing sample, -1 when there is
 *   none.
 *
 * One ray per pixel through the pixel centre (pixel (i, j), j = 0 at the bottom; see
 * confocalRayCamera.h). World coordinates are the image's physical coordinates (origin +
 * direction * index * spacing), as in VTK. The camera is a vtkCamera (SetCamera; a VTK
 * application passes its renderer's camera) or, without one, the plain properties Position,
 * FocalPoint, ViewUp, ViewAngle (degrees, vertical), ParallelScale (half-height, world units),
 * ParallelProjection, as vtkCamera's; AutomaticCamera replaces them by the default view of
 * ResetCamera(): from +z looking down -z at the centre of the stack, view-up +y, far enough to
 * see the whole stack. A camera inside the volume renders what lies in front of it.
 *
 * Modes (values v normalised to [0, 1] by the value range; ℓ_i the world length a sample
 * stands for, L the length of the ray inside the volume):
 * - FIRST_INTENSITY (FIP): the first sample with v > Threshold, its value;
 * - MAXIMUM_INTENSITY (MIP): max v_i;
 * - SUM_INTENSITY (SIP): sum v_i ℓ_i (value x world length, e.g. µm);
 * - AVERAGE_INTENSITY (AIP): SIP / L, the mean along the ray;
 * - BACK_TO_FRONT (BtF, eq. 5) and FRONT_TO_BACK (FtB, eq. 6): compositing with light I0 =
 *   BackgroundIntensity entering from behind, in one convention, eq. 5's: a sample's emission
 *   is attenuated by the samples in front of it, not by its own transparency. Both give the same
 *   image to rounding. Opacity from the paper's transparency model (TRANSPARENCY_MODEL:
 *   samples with v > Threshold have transparency Transparency and emission v per whole sample,
 *   the others are skipped) or from transfer functions (TRANSFER_FUNCTION_MODEL: per channel a
 *   vtkPiecewiseFunction of v giving the opacity per unit world length α_tf; a sample of length
 *   ℓ has α = 1 - (1 - α_tf)^ℓ and emits S α, S = v (VALUE_EMISSION) or 1 (UNIT_EMISSION);
 *   a vtkColorTransferFunction of v gives the channel's RGB).
 *
 * Traversals: BRESENHAM (§3.1, eq. 8-10: one voxel per step of the driving axis, samples of
 * length L / n), EXACT (every voxel crossed, with its chord length) and TRILINEAR (samples every
 * SampleDistance, in units of the smallest spacing, trilinear interpolation).
 *
 * Shading (FtB and BtF only; ignored by the projections): Phong's eq. 1 with the lights added
 * (a headlight of intensity 1 when none is), coefficients Ambient (a), Diffuse (d), Specular
 * (s), SpecularPower (h) and AmbientLightIntensity (Ia), normals from eq. 12-13 central
 * differences in world units; a sample's emission is multiplied by I_P.
 *
 * The paper's neighbourhood filter (§3.2, eq. 14-16; NeighbourhoodSize n > 0): every sample P
 * becomes the weighted mean of the (2n+1)^3 voxels around it, each weighted by the Hanning
 * window 1/2 (1 + cos(pi d / r)) of its distance d (world units, or voxel indices: FilterUnits)
 * from the line through P along the ray (0 for d >= r = ActivityRadius); normals are the
 * weighted mean of the neighbours' gradients. With a voxel traversal on an anisotropic stack the
 * filtered field is read at the ray's point nearest each visited voxel, interpolated between
 * slices (FilterInterpolation, the default: what makes the filter compensate for a coarse
 * z-step, docs/hanning.md). It applies to every traversal and mode. FilterMethod EXACT_FILTER sums
 * the neighbourhood at every sample (the reference); FAST_FILTER filters the volume once along
 * the view direction and samples the result (exact to rounding in parallel projection; in
 * central projection per brick, within FastAngularTolerance of every ray's direction), cached
 * until the direction, n, r, the value range or the input change; AUTOMATIC_FILTER (default)
 * is the fast path, or the exact one where that costs less. See docs/hanning.md.
 *
 * Speed: empty-space skipping over a cached min-max grid of 8^3 blocks, early ray termination
 * (FIP hit, MIP at 1, FtB when what the rest of the ray can add is below TerminationTolerance),
 * vtkSMPTools over image tiles; the image does not depend on the number of threads. See
 * docs/rendering.md for the formulas, conventions and timings.
 */
#ifndef vtkConfocalRayCastFilter_h
#define vtkConfocalRayCastFilter_h

#include "ConfocalDVRRenderingModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkCamera;
class vtkColorTransferFunction;
class vtkImageData;
class vtkPiecewiseFunction;

class CONFOCALDVRRENDERING_EXPORT vtkConfocalRayCastFilter : public vtkImageAlgorithm
{
public:
  static vtkConfocalRayCastFilter* New();
  vtkTypeMacro(vtkConfocalRayCastFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The most channels rendered at once.
  static constexpr int MaximumNumberOfChannels = 8;

  enum ProjectionModes
  {
    FIRST_INTENSITY = 0,
    MAXIMUM_INTENSITY = 1,
    SUM_INTENSITY = 2,
    AVERAGE_INTENSITY = 3,
    BACK_TO_FRONT = 4,
    FRONT_TO_BACK = 5
  };
  enum Traversals
  {
    BRESENHAM = 0,
    EXACT = 1,
    TRILINEAR = 2
  };
  enum OpacityModels
  {
    TRANSPARENCY_MODEL = 0,
    TRANSFER_FUNCTION_MODEL = 1
  };
  enum EmissionModels
  {
    VALUE_EMISSION = 0,
    UNIT_EMISSION = 1
  };
  enum FilterMethods
  {
    EXACT_FILTER = 0,
    FAST_FILTER = 1,
    AUTOMATIC_FILTER = 2 ///< fast, or exact where that costs less (confocalFilterChoice.h)
  };
  enum FilterUnitsTypes
  {
    PHYSICAL_UNITS = 0,
    VOXEL_UNITS = 1
  };

  ///@{
  /// The camera object; when set, it defines the view and the plain camera properties are
  /// ignored. A VTK application passes its renderer's camera. Its ViewAngle,
  /// UseHorizontalViewAngle, ParallelScale and ParallelProjection are honoured; clipping range,
  /// window centre and view shear are not (rays start at the eye).
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// The camera when no camera object is set (world units), as vtkCamera's. Defaults:
  /// (0, 0, 1), (0, 0, 0), (0, 1, 0), 30 degrees, 1, off.
  vtkSetVector3Macro(Position, double);
  vtkGetVector3Macro(Position, double);
  vtkSetVector3Macro(FocalPoint, double);
  vtkGetVector3Macro(FocalPoint, double);
  vtkSetVector3Macro(ViewUp, double);
  vtkGetVector3Macro(ViewUp, double);
  /// Vertical view angle of the central projection, degrees, in (0, 180) (checked when
  /// rendering: outside it is an error).
  vtkSetMacro(ViewAngle, double);
  vtkGetMacro(ViewAngle, double);
  /// Half the height of the parallel view, world units, > 0 (checked when rendering).
  vtkSetMacro(ParallelScale, double);
  vtkGetMacro(ParallelScale, double);
  vtkSetMacro(ParallelProjection, vtkTypeBool);
  vtkGetMacro(ParallelProjection, vtkTypeBool);
  vtkBooleanMacro(ParallelProjection, vtkTypeBool);
  ///@}

  ///@{
  /// When on and no camera object is set, every rendering uses the default view of
  /// ResetCamera() instead of Position, FocalPoint, ViewUp and ParallelScale (ViewAngle and
  /// ParallelProjection are kept). Default off.
  vtkSetMacro(AutomaticCamera, vtkTypeBool);
  vtkGetMacro(AutomaticCamera, vtkTypeBool);
  vtkBooleanMacro(AutomaticCamera, vtkTypeBool);
  ///@}

  ///@{
  /// Sets the camera (the camera object if one is set, the plain properties otherwise) to the
  /// default view of a volume: from +z looking down -z at the box centre, view-up +y, at the
  /// distance where the box's bounding sphere fits the view angle (vtkRenderer::ResetCamera's
  /// rule); ParallelScale the sphere's radius. `bounds` are world bounds (xmin, xmax, ..., zmax);
  /// for an image, those of its voxel box (points +/- half a voxel). Returns false (and changes
  /// nothing) for an empty image.
  bool ResetCamera(vtkImageData* volume);
  void ResetCamera(const double bounds[6]);
  ///@}

  ///@{
  /// Output image size W x H, pixels, each in [1, 32768] (checked when rendering). Default
  /// 256 x 256.
  vtkSetVector2Macro(OutputSize, int);
  vtkGetVector2Macro(OutputSize, int);
  ///@}

  ///@{
  /// The projection mode (see the class comment). Default MAXIMUM_INTENSITY.
  vtkSetClampMacro(Mode, int, FIRST_INTENSITY, FRONT_TO_BACK);
  vtkGetMacro(Mode, int);
  void SetModeToFirstIntensity() { this->SetMode(FIRST_INTENSITY); }
  void SetModeToMaximumIntensity() { this->SetMode(MAXIMUM_INTENSITY); }
  void SetModeToSumIntensity() { this->SetMode(SUM_INTENSITY); }
  void SetModeToAverageIntensity() { this->SetMode(AVERAGE_INTENSITY); }
  void SetModeToBackToFront() { this->SetMode(BACK_TO_FRONT); }
  void SetModeToFrontToBack() { this->SetMode(FRONT_TO_BACK); }
  /// "FIP", "MIP", "SIP", "AIP", "BtF" or "FtB".
  const char* GetModeAsString() const;
  ///@}

  ///@{
  /// The voxel traversal. Default BRESENHAM (the paper's).
  vtkSetClampMacro(Traversal, int, BRESENHAM, TRILINEAR);
  vtkGetMacro(Traversal, int);
  void SetTraversalToBresenham() { this->SetTraversal(BRESENHAM); }
  void SetTraversalToExact() { this->SetTraversal(EXACT); }
  void SetTraversalToTrilinear() { this->SetTraversal(TRILINEAR); }
  ///@}

  ///@{
  /// Step of the TRILINEAR traversal in voxel units (units of the smallest spacing), >= 0.001
  /// (checked when rendering). Default 1.
  vtkSetMacro(SampleDistance, double);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /// The value range [low, high] (raw voxel units) that maps to [0, 1], the same for every
  /// channel. When empty (high <= low, the default (0, 0)) each channel uses its own finite data
  /// range [min, max] (a constant channel c > 0 uses [0, c]).
  vtkSetVector2Macro(ValueRange, double);
  vtkGetVector2Macro(ValueRange, double);
  ///@}

  ///@{
  /// FIP and the transparency model count samples with v > Threshold (normalised units,
  /// [0, 1]). Default 0.
  vtkSetClampMacro(Threshold, double, 0.0, 1.0);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /// The transparency model's t of a whole sample, [0, 1]. Default 0.85 (the paper's figures).
  vtkSetClampMacro(Transparency, double, 0.0, 1.0);
  vtkGetMacro(Transparency, double);
  ///@}

  ///@{
  /// I0 of eq. 5-6: light entering the volume from behind, normalised units, >= 0. Default 0.
  vtkSetClampMacro(BackgroundIntensity, double, 0.0, 1e30);
  vtkGetMacro(BackgroundIntensity, double);
  ///@}

  ///@{
  /// How compositing gets opacity. Default TRANSPARENCY_MODEL.
  vtkSetClampMacro(OpacityModel, int, TRANSPARENCY_MODEL, TRANSFER_FUNCTION_MODEL);
  vtkGetMacro(OpacityModel, int);
  void SetOpacityModelToTransparency() { this->SetOpacityModel(TRANSPARENCY_MODEL); }
  void SetOpacityModelToTransferFunction() { this->SetOpacityModel(TRANSFER_FUNCTION_MODEL); }
  /// The source of the transfer-function model. Default VALUE_EMISSION.
  vtkSetClampMacro(EmissionModel, int, VALUE_EMISSION, UNIT_EMISSION);
  vtkGetMacro(EmissionModel, int);
  ///@}

  ///@{
  /// Per channel: opacity per unit world length (per µm) as a function of the normalised value
  /// v in [0, 1]. A channel without one uses α_tf(v) = v.
  void SetOpacityTransferFunction(int channel, vtkPiecewiseFunction* function);
  vtkPiecewiseFunction* GetOpacityTransferFunction(int channel);
  /// Per channel: RGB as a function of v (transfer-function model only). Optional.
  void SetColorTransferFunction(int channel, vtkColorTransferFunction* function);
  vtkColorTransferFunction* GetColorTransferFunction(int channel);
  /// The same function for every channel (0 to MaximumNumberOfChannels - 1); nullptr removes
  /// them. For ParaView's server-manager XML, which passes an object without a channel index.
  void SetOpacityTransferFunctionForAllChannels(vtkPiecewiseFunction* function);
  void SetColorTransferFunctionForAllChannels(vtkColorTransferFunction* function);
  ///@}

  ///@{
  /// The colour of a channel in RGBA (components clamped to [0, 1]). Unset channels use the
  /// stack's colour (field data "ChannelColors"), else confocal::rendering::DefaultChannelColors.
  /// GetChannelColor returns false (rgb untouched) for an unset channel.
  void SetChannelColor(int channel, double r, double g, double b);
  bool GetChannelColor(int channel, double rgb[3]);
  void RemoveAllChannelColors();
  ///@}

  ///@{
  /// Phong shading (eq. 1) of the compositing modes. Default off.
  vtkSetMacro(Shade, vtkTypeBool);
  vtkGetMacro(Shade, vtkTypeBool);
  vtkBooleanMacro(Shade, vtkTypeBool);
  /// Ia, >= 0. Default 0.2.
  vtkSetClampMacro(AmbientLightIntensity, double, 0.0, 1e30);
  vtkGetMacro(AmbientLightIntensity, double);
  /// a, d, s in [0, 1]. Defaults 0.2, 0.4, 0.4 (the paper's Fig. 15-18).
  vtkSetClampMacro(Ambient, double, 0.0, 1.0);
  vtkGetMacro(Ambient, double);
  vtkSetClampMacro(Diffuse, double, 0.0, 1.0);
  vtkGetMacro(Diffuse, double);
  vtkSetClampMacro(Specular, double, 0.0, 1.0);
  vtkGetMacro(Specular, double);
  /// h in [0, 1024]. Default 10.
  vtkSetClampMacro(SpecularPower, double, 0.0, 1024.0);
  vtkGetMacro(SpecularPower, double);
  /// Two-sided lighting: normals facing away from the viewer are flipped. Default on.
  vtkSetMacro(TwoSidedLighting, vtkTypeBool);
  vtkGetMacro(TwoSidedLighting, vtkTypeBool);
  vtkBooleanMacro(TwoSidedLighting, vtkTypeBool);
  ///@}

  ///@{
  /// Lights (world coordinates), intensity >= 0. A directional light is given by the direction
  /// towards the light (L of eq. 1), a positional one by its position. With no light, a
  /// headlight: directional, from the eye along the view direction, intensity 1.
  void AddLight(const double vector[3], double intensity, bool positional);
  void AddDirectionalLight(double x, double y, double z, double intensity);
  void AddPositionalLight(double x, double y, double z, double intensity);
  /// AddLight with plain values, one repeatable tuple of ParaView's XML: positional != 0 makes
  /// (x, y, z) a position, else the direction towards the light.
  void AddLight(double x, double y, double z, double intensity, double positional);
  void RemoveAllLights();
  int GetNumberOfLights() const;
  ///@}

  ///@{
  /// Write the "Depth" array. Default off.
  vtkSetMacro(ComputeDepth, vtkTypeBool);
  vtkGetMacro(ComputeDepth, vtkTypeBool);
  vtkBooleanMacro(ComputeDepth, vtkTypeBool);
  ///@}

  ///@{
  /// Front-to-back rays stop when what they can still add is below this, in normalised units,
  /// [0, 1]; 0 never stops them. Default 1e-4.
  vtkSetClampMacro(TerminationTolerance, double, 0.0, 1.0);
  vtkGetMacro(TerminationTolerance, double);
  ///@}

  ///@{
  /// Testing switches: early ray termination and empty-space skipping (both default on) never
  /// change the image beyond TerminationTolerance (termination) or rounding (skipping).
  vtkSetMacro(EarlyRayTermination, vtkTypeBool);
  vtkGetMacro(EarlyRayTermination, vtkTypeBool);
  vtkBooleanMacro(EarlyRayTermination, vtkTypeBool);
  vtkSetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkGetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkBooleanMacro(EmptySpaceSkipping, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The paper's neighbourhood filter (eq. 14-16). NeighbourhoodSize n: the (2n+1)^3 voxels
   * around a sample, 0 to 8; 0 (the default) turns the filter off. ActivityRadius r_max of eq.
   * 15 in the units of FilterUnits: by default (PHYSICAL_UNITS) in units of the smallest
   * spacing (as SampleDistance), distances physical, so with anisotropic spacing a neighbour one
   * z-slice away is s_z / s_min units away; in voxels with VOXEL_UNITS. Default 3 (with n = 3,
   * the paper's figures). 0 makes every weight vanish: the filter
   * is then the identity (the unfiltered image).
   */
  vtkSetClampMacro(NeighbourhoodSize, int, 0, 8);
  vtkGetMacro(NeighbourhoodSize, int);
  vtkSetClampMacro(ActivityRadius, double, 0.0, 1e6);
  vtkGetMacro(ActivityRadius, double);
  ///@}

  ///@{
  /**
   * The units of the filter's distances (eq. 14) and of ActivityRadius. PHYSICAL_UNITS:
   * world distances, ActivityRadius in units of the smallest spacing (a neighbour one z-slice
   * away is s_z / s_min units away). VOXEL_UNITS: distances between voxel indices, the paper's
   * eq. 14 applied to the indices literally, ActivityRadius in voxels along every axis (a
   * neighbour one slice away is 1 away, however thick the slices). Default PHYSICAL_UNITS, which
   * the resolution study of docs/hanning.md found closer to an isotropic stack's rendering.
   */
  vtkSetClampMacro(FilterUnits, int, PHYSICAL_UNITS, VOXEL_UNITS);
  vtkGetMacro(FilterUnits, int);
  void SetFilterUnitsToPhysical() { this->SetFilterUnits(PHYSICAL_UNITS); }
  void SetFilterUnitsToVoxel() { this->SetFilterUnits(VOXEL_UNITS); }
  /// "Physical" or "Voxel".
  const char* GetFilterUnitsAsString() const;
  ///@}

  ///@{
  /**
   * With a voxel traversal (Bresenham, exact), where a sample reads the filtered field. On (the
   * default): at the point of the ray nearest the visited voxel's centre (index space), along
   * the axes coarser than the finest (the z-slices of a confocal stack) linearly between the two
   * filtered voxels around that point, along the others at the voxel; so that the neighbourhood
   * follows the ray across a thick slice (eq. 14 measures distances from the projection line
   * itself) and the picture varies continuously between slices instead of in terraces. An
   * isotropic volume is read at the voxels either way. Off: at the voxel's centre. The
   * trilinear traversal always interpolates.
   */
  vtkSetMacro(FilterInterpolation, vtkTypeBool);
  vtkGetMacro(FilterInterpolation, vtkTypeBool);
  vtkBooleanMacro(FilterInterpolation, vtkTypeBool);
  ///@}

  ///@{
  /**
   * EXACT_FILTER: eq. 14-16 summed at every sample with the ray's own direction (the reference:
   * (2n+1)^3 reads per sample). FAST_FILTER: the volume is filtered once along the
   * view direction (bricks of 8^3 voxels, only those the scene can sample, only the shown
   * channels, normal components only when shading) and the rays sample it; in parallel
   * projection this equals EXACT_FILTER up to float rounding. AUTOMATIC_FILTER (default): fast,
   * or the exact one where it costs less (few rays for the blocks they cross: small images,
   * blocks far from the eye; confocalFilterChoice.h), unless the filtered volume of an earlier
   * rendering serves this one; GetFilterMethodUsed() tells which.
   */
  vtkSetClampMacro(FilterMethod, int, EXACT_FILTER, AUTOMATIC_FILTER);
  vtkGetMacro(FilterMethod, int);
  void SetFilterMethodToExact() { this->SetFilterMethod(EXACT_FILTER); }
  void SetFilterMethodToFast() { this->SetFilterMethod(FAST_FILTER); }
  void SetFilterMethodToAutomatic() { this->SetFilterMethod(AUTOMATIC_FILTER); }
  /// "Exact", "Fast" or "Automatic".
  const char* GetFilterMethodAsString() const;
  ///@}

  ///@{
  /**
   * Central projection, FAST_FILTER: the largest angle in degrees, (0, 45], between a ray and
   * the direction its samples were filtered with. Each brick of 8^3 voxels (or sub-brick of 4^3,
   * 2^3) is filtered with the direction from the eye to its centre. Bricks too close to the eye
   * for 2^3 are split into boxes down to single voxels whose voxels' centres are within the
   * tolerance of the box's direction (the rays' spread around a voxel's centre is then not
   * counted; GetFastErrorBound() still does); only bricks within a voxel diagonal of the eye are
   * evaluated exactly. Default 0.5: every central row of BenchmarkHanning is then within
   * 0.5 % RMS of the exact path, in about the time at 1 degree (0.93-1.04 x, docs/hanning.md).
   */
  vtkSetClampMacro(FastAngularTolerance, double, 1e-3, 45.0);
  vtkGetMacro(FastAngularTolerance, double);
  ///@}

  ///@{
  /**
   * FAST_FILTER: the most memory, in MiB (2^20 bytes), that the filtered volume keeps between
   * two bands of 16 image rows; 0: no limit. When a band leaves more, the bricks computed first
   * are freed, down to the limit less the most a band has added, and computed again if a later
   * ray needs them: the limit costs time when the rays reach more bricks than it holds, never a
   * different image. A band that needs more than the limit holds more while it is drawn.
   * Default 256 (docs/hanning.md measures it).
   */
  vtkSetClampMacro(FilteredVolumeMemoryLimit, double, 0.0, 1.0e9);
  vtkGetMacro(FilteredVolumeMemoryLimit, double);
  /// How many bricks the limit has freed since the filtered volume was started.
  vtkIdType GetNumberOfFreedFilteredBricks();
  ///@}

  ///@{
  /**
   * About the fast path's filtered volume after a rendering: its memory in bytes (kept until
   * the input, the direction (parallel) or the eye (central), n, r, the tolerance or the value
   * range change, or ReleaseFilteredVolume()); its number of bricks; the worst-case bound on
   * the value error (normalised units, at voxels with unclipped neighbourhoods) of the
   * central-projection approximation, 0 in parallel projection (see docs/hanning.md).
   */
  vtkIdType GetFilteredVolumeBytes();
  int GetNumberOfFilteredBricks();
  double GetFastErrorBound();
  void ReleaseFilteredVolume();
  ///@}

  /**
   * The filter method the last rendering used: FilterMethod (the fast path serves every camera,
   * the eye inside the volume too, docs/hanning.md); -1 before a rendering with the filter on
   * (NeighbourhoodSize and ActivityRadius > 0).
   */
  int GetFilterMethodUsed() const { return this->FilterMethodUsed; }
  /// What AUTOMATIC_FILTER weighed in the last rendering: the samples the rays take in occupied
  /// blocks (the exact path's sums) and the voxels of the occupied blocks they reach (the fast
  /// path's); both 0 when it weighed nothing (another method, a filtered volume kept, a piece).
  void GetLastFilterWork(double& samples, double& voxels) const;

  /// Includes the camera's and the transfer functions' modification times.
  vtkMTimeType GetMTime() override;

protected:
  vtkConfocalRayCastFilter();
  ~vtkConfocalRayCastFilter() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkCamera* Camera = nullptr;
  double Position[3] = { 0.0, 0.0, 1.0 };
  double FocalPoint[3] = { 0.0, 0.0, 0.0 };
  double ViewUp[3] = { 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0;
  double ParallelScale = 1.0;
  vtkTypeBool ParallelProjection = 0;
  vtkTypeBool AutomaticCamera = 0;
  int OutputSize[2] = { 256, 256 };
  int Mode = MAXIMUM_INTENSITY;
  int Traversal = BRESENHAM;
  double SampleDistance = 1.0;
  double ValueRange[2] = { 0.0, 0.0 };
  double Threshold = 0.0;
  double Transparency = 0.85;
  double BackgroundIntensity = 0.0;
  int OpacityModel = TRANSPARENCY_MODEL;
  int EmissionModel = VALUE_EMISSION;
  vtkTypeBool Shade = 0;
  double AmbientLightIntensity = 0.2;
  double Ambient = 0.2;
  double Diffuse = 0.4;
  double Specular = 0.4;
  double SpecularPower = 10.0;
  vtkTypeBool TwoSidedLighting = 1;
  vtkTypeBool ComputeDepth = 0;
  double TerminationTolerance = 1e-4;
  vtkTypeBool EarlyRayTermination = 1;
  vtkTypeBool EmptySpaceSkipping = 1;
  int NeighbourhoodSize = 0;
  double ActivityRadius = 3.0;
  int FilterMethod = AUTOMATIC_FILTER;
  int FilterUnits = PHYSICAL_UNITS;
  vtkTypeBool FilterInterpolation = 1;
  double FastAngularTolerance = 0.5;
  double FilteredVolumeMemoryLimit = 256.0;
  int FilterMethodUsed = -1;

private:
  vtkConfocalRayCastFilter(const vtkConfocalRayCastFilter&) = delete;
  void operator=(const vtkConfocalRayCastFilter&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
