/**
 * @class vtkConfocalVolumeMapper
 * @brief The paper's CPU direct volume rendering in a VTK render window: a vtkVolumeMapper over
 * the ray-casting core of vtkConfocalRayCastFilter.
 *
 * Every frame casts one ray per pixel of the renderer's active camera (parallel or central, any
 * view angle, the camera anywhere, inside the cell too), with the same kernels, settings and
 * caches as vtkConfocalRayCastFilter (vtkConfocalRayCastEngine), and draws the image into the
 * window as premultiplied RGBA (alpha = the accumulated opacity), a textured quad blended
 * "over" the scene, as vtkFixedPointVolumeRayCastMapper does with its image display helper (but
 * pixel for pixel: vtkConfocalImageDisplay). Rays are built from the camera's
 * projection matrix (explicit projections, tiles and window centres included), so they agree
 * with the geometry OpenGL draws: opaque props rendered before the volume (a Marching Cubes
 * surface, an outline, a slice) stop the rays at the depth buffer (IntermixIntersectingGeometry).
 * The volume's matrix (position, orientation, scale) is honoured.
 *
 * Input: vtkImageData with 1 to 8 components (channels) of any numeric type, the array chosen
 * with the mapper's scalar mode / SelectScalarArray (point data). Values are normalised per
 * channel by ValueRange (empty: the channel's data range) to [0, 1], the units of Threshold.
 *
 * What it reads from the vtkVolumeProperty: Shade, Ambient, Diffuse, Specular, SpecularPower of
 * component 0 (Phong's eq. 1, the renderer's switched-on lights; a headlight when there is none;
 * the ambient term is Ambient), ScalarOpacityUnitDistance, and the transfer functions:
 * - one channel: the colour transfer function gives the RGB of a sample (of a projection's
 *   value), and with OpacityModel TRANSFER_FUNCTION_MODEL the scalar opacity gives its opacity
 *   per ScalarOpacityUnitDistance;
 * - several channels: each channel in its colour (SetChannelColor, else the stack's channel
 *   colours, field data "ChannelColors", else red, green, blue, ...), or through the property's
 *   colour function of its component when IndependentComponents is on and every channel's
 *   component has an RGB function set (vtkVolumeProperty::SetColor(c, f); ParaView sets
 *   component 0's alone, so its stacks keep their channel colours); opacities per component with
 *   IndependentComponents (component 0's function for all channels otherwise).
 * Its own settings are the paper's model, as the filter's: Mode (FIP, MIP, SIP, AIP, BtF, FtB;
 * SetBlendMode maps VTK's COMPOSITE, MAXIMUM_INTENSITY, AVERAGE_INTENSITY and ADDITIVE blend
 * modes to BtF, MIP, AIP and SIP and refuses the others), Traversal, SampleDistance, the
 * transparency model (Threshold, Transparency, BackgroundIntensity I0: the light entering from
 * behind the stack, seen through the volume only; elsewhere the window's background is what lies
 * behind), and the Hanning filter (NeighbourhoodSize n, ActivityRadius r_max, FilterMethod).
 *
 * Drawn pictures: RGB times Exposure, premultiplied; alpha = 1 - T for compositing, and for the
 * projections the brightest drawn component (their value as light of that opacity: one
 * channel through its colour function, several as the sum of colour times value; SIP divided
 * by the length of the volume's diagonal, since a sum of values times µm is unbounded).
 * Exposure 0 (the default) is automatic, as confocal-render's window: each still frame is
 * scaled so that its 99.9th percentile of lit pixels is white, and interactive frames keep the
 * last still frame's factor (no flicker while turning). GetEffectiveExposure() tells the factor.
 *
 * Interaction: when the volume's allocated render time is below 1 s (VTK's interactor and
 * ParaView set it while the camera moves) and AutoAdjustSampleDistances is on, the image is
 * rendered at a lower resolution chosen from the last frames' cost per ray to meet the budget
 * (at most MaximumImageSampleDistance pixels per ray), and the Hanning fast path keeps the
 * volume it filtered for the last view direction instead of filtering it again for each new one
 * (the preview's samples are filtered across a direction up to the camera's turn away from the
 * ray's); when still, one ray per pixel (ImageSampleDistance), filtered along the view. Only the
 * pixels the volume's box covers are cast. Caches (the block grid, the fast Hanning volume of a
 * direction) are kept across frames. A frame is abandoned when the render window's
 * CheckAbortStatus() says so (checked between bands of 16 rows).
 */
#ifndef vtkConfocalVolumeMapper_h
#define vtkConfocalVolumeMapper_h

#include "ConfocalDVRRenderingVolumeModule.h" // for export macro
#include "vtkVolumeMapper.h"

#include <memory> // for std::unique_ptr

class vtkRenderer;
class vtkVolume;
class vtkWindow;

class CONFOCALDVRRENDERINGVOLUME_EXPORT vtkConfocalVolumeMapper : public vtkVolumeMapper
{
public:
  static vtkConfocalVolumeMapper* New();
  vtkTypeMacro(vtkConfocalVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The most channels rendered at once.
  static constexpr int MaximumNumberOfChannels = 8;

  /// The same values as vtkConfocalRayCastFilter's enumerations.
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

  /// Renders the volume into the renderer (see the class comment).
  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /// The box the rays sample: the voxels' cells, half a spacing beyond the points (the input's
  /// bounds). For a piece of a distributed volume under MPI, the whole volume's cells, on every
  /// rank: every rank then takes part in each frame, or none does (the frame is agreed on by
  /// all), and IceT, which reads back only the part of each rank's picture inside its props'
  /// bounds, reads all of a picture composed on rank 0. The renderer takes the camera's
  /// clipping range and ResetCamera's framing from them.
  double* GetBounds() VTK_SIZEHINT(6) override;
  using Superclass::GetBounds;
  /// The cells of the voxels this piece owns (a piece of a distributed volume), else the
  /// input's: the box ParaView's ordered compositing sorts the ranks by. False for a piece
  /// without voxels of its own.
  bool GetPieceBounds(double bounds[6]);

  /// VTK's blend modes where they mean one of ours (COMPOSITE: BtF unless FtB is set); others
  /// are an error and change nothing.
  void SetBlendMode(int mode) override;

  ///@{
  /// The projection mode, as vtkConfocalRayCastFilter's. Default BACK_TO_FRONT.
  vtkSetClampMacro(Mode, int, FIRST_INTENSITY, FRONT_TO_BACK);
  vtkGetMacro(Mode, int);
  /// "FIP", "MIP", "SIP", "AIP", "BtF" or "FtB".
  const char* GetModeAsString() const;
  ///@}

  ///@{
  /// The voxel traversal (BRESENHAM, the paper's, by default) and the trilinear traversal's step
  /// in units of the smallest spacing (> 0.001, default 1).
  vtkSetClampMacro(Traversal, int, BRESENHAM, TRILINEAR);
  vtkGetMacro(Traversal, int);
  vtkSetClampMacro(SampleDistance, double, 1e-3, 1e3);
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /// Raw values [low, high] mapped to [0, 1] for every channel; empty (high <= low, the
  /// default 0 0): each channel's data range.
  vtkSetVector2Macro(ValueRange, double);
  vtkGetVector2Macro(ValueRange, double);
  ///@}

  ///@{
  /// The transparency model (the paper's, default) or the property's scalar opacity.
  vtkSetClampMacro(OpacityModel, int, TRANSPARENCY_MODEL, TRANSFER_FUNCTION_MODEL);
  vtkGetMacro(OpacityModel, int);
  /// Samples with a normalised value above Threshold count (FIP, the transparency model), in
  /// [0, 1]. Default 0.15.
  vtkSetClampMacro(Threshold, double, 0.0, 1.0);
  vtkGetMacro(Threshold, double);
  /// t of the transparency model: the transparency of one whole sample, in [0, 1]. Default 0.85.
  vtkSetClampMacro(Transparency, double, 0.0, 1.0);
  vtkGetMacro(Transparency, double);
  /// I0 of eq. 5-6, the light entering from behind the stack (>= 0). Default 0.
  vtkSetClampMacro(BackgroundIntensity, double, 0.0, 1e30);
  vtkGetMacro(BackgroundIntensity, double);
  ///@}

  ///@{
  /// The factor of the drawn RGB (>= 0); 0 (the default): automatic (see the class comment).
  vtkSetClampMacro(Exposure, double, 0.0, 1e6);
  vtkGetMacro(Exposure, double);
  /// The factor of the last frame (Exposure, or the automatic one; 1 before any frame).
  double GetEffectiveExposure() const;
  ///@}

  ///@{
  /// The colour of channel c in [0, MaximumNumberOfChannels) for multichannel stacks (each
  /// component clamped to [0, 1]); RemoveAllChannelColors goes back to the stack's colours.
  void SetChannelColor(int channel, double r, double g, double b);
  void RemoveAllChannelColors();
  ///@}

  ///@{
  /// The paper's neighbourhood filter (eq. 14-16), as vtkConfocalRayCastFilter's: n in [0, 8]
  /// (0: off, default); r_max (default 3) in the units of FilterUnits: by default
  /// (PHYSICAL_UNITS) in units of the smallest spacing with physical distances, in voxels with
  /// VOXEL_UNITS; FilterInterpolation (on by default): voxel traversals read the filtered field
  /// at the ray's point between coarse slices; the path (AUTOMATIC_FILTER by default: the fast
  /// one, or the exact one where that costs less; GetFilterMethodUsed() tells which), the fast
  /// path's angular tolerance in central projection (degrees, default 0.5) and the most memory its
  /// filtered volume keeps between bands of rows (MiB, default 256, 0: no limit).
  vtkSetClampMacro(NeighbourhoodSize, int, 0, 8);
  vtkGetMacro(NeighbourhoodSize, int);
  vtkSetClampMacro(ActivityRadius, double, 0.0, 1e6);
  vtkGetMacro(ActivityRadius, double);
  vtkSetClampMacro(FilterUnits, int, PHYSICAL_UNITS, VOXEL_UNITS);
  vtkGetMacro(FilterUnits, int);
  void SetFilterUnitsToPhysical() { this->SetFilterUnits(PHYSICAL_UNITS); }
  void SetFilterUnitsToVoxel() { this->SetFilterUnits(VOXEL_UNITS); }
  vtkSetMacro(FilterInterpolation, vtkTypeBool);
  vtkGetMacro(FilterInterpolation, vtkTypeBool);
  vtkBooleanMacro(FilterInterpolation, vtkTypeBool);
  vtkSetClampMacro(FilterMethod, int, EXACT_FILTER, AUTOMATIC_FILTER);
  vtkGetMacro(FilterMethod, int);
  vtkSetClampMacro(FastAngularTolerance, double, 1e-3, 45.0);
  vtkGetMacro(FastAngularTolerance, double);
  vtkSetClampMacro(FilteredVolumeMemoryLimit, double, 0.0, 1.0e9);
  vtkGetMacro(FilteredVolumeMemoryLimit, double);
  ///@}

  ///@{
  /// Early ray termination (FtB stops when what the rest can add is below TerminationTolerance,
  /// in [0, 1], default 1e-4) and empty-space skipping; both on by default.
  vtkSetMacro(EarlyRayTermination, vtkTypeBool);
  vtkGetMacro(EarlyRayTermination, vtkTypeBool);
  vtkBooleanMacro(EarlyRayTermination, vtkTypeBool);
  vtkSetClampMacro(TerminationTolerance, double, 0.0, 1.0);
  vtkGetMacro(TerminationTolerance, double);
  vtkSetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkGetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkBooleanMacro(EmptySpaceSkipping, vtkTypeBool);
  ///@}

  ///@{
  /// Image resolution: pixels per ray when still (ImageSampleDistance, >= 1, default 1) and,
  /// with AutoAdjustSampleDistances (default on), between that and MaximumImageSampleDistance
  /// (default 8) while interacting, chosen to meet the allocated render time.
  vtkSetClampMacro(ImageSampleDistance, double, 1.0, 64.0);
  vtkGetMacro(ImageSampleDistance, double);
  vtkSetClampMacro(MaximumImageSampleDistance, double, 1.0, 64.0);
  vtkGetMacro(MaximumImageSampleDistance, double);
  vtkSetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkGetMacro(AutoAdjustSampleDistances, vtkTypeBool);
  vtkBooleanMacro(AutoAdjustSampleDistances, vtkTypeBool);
  ///@}

  ///@{
  /// Whether a one-channel volume takes its colours from the property's RGB transfer function
  /// (when one is set with vtkVolumeProperty::SetColor; default on). ParaView's representation
  /// turns it off while no colour array is chosen (its lookup table then means nothing).
  vtkSetMacro(UseColorTransferFunction, vtkTypeBool);
  vtkGetMacro(UseColorTransferFunction, vtkTypeBool);
  vtkBooleanMacro(UseColorTransferFunction, vtkTypeBool);
  ///@}

  ///@{
  /// Whether opaque geometry drawn before the volume stops the rays (default on).
  vtkSetMacro(IntermixIntersectingGeometry, vtkTypeBool);
  vtkGetMacro(IntermixIntersectingGeometry, vtkTypeBool);
  vtkBooleanMacro(IntermixIntersectingGeometry, vtkTypeBool);
  ///@}

  ///@{
  /// What the last frame did: its image size in rays (the part of the viewport the volume
  /// covers, at the frame's image sample distance), that distance, whether the frame was
  /// interactive, and its ray-casting time (seconds, drawing excluded).
  vtkGetVector2Macro(LastImageSize, int);
  vtkGetMacro(LastImageSampleDistance, double);
  vtkGetMacro(LastFrameInteractive, bool);
  vtkGetMacro(LastCastTime, double);
  ///@}

  ///@{
  /**
   * Distributed rendering (docs/distributed.md): the point extent of the whole volume when the
   * input is one piece of it, with ghost voxels around the voxels it owns (under MPI the
   * "Confocal Volume" representation sets it on every rank). The mapper then casts only the
   * owned voxels (vtkConfocalPieces::OwnVoxels), with samples aligned to the whole volume's, the
   * light from behind only where a ray leaves the whole volume. Under MPI the ranks then draw
   * each frame together (a collective step per frame on the global controller):
   * - one channel in BtF or FtB: each rank draws premultiplied RGBA whose alpha is the
   *   accumulated opacity, and IceT's ordered "over" compositing blends the ranks' pictures;
   *   the automatic exposure, which depends on the whole picture, is 1 for such a piece (set
   *   Exposure);
   * - FIP, MIP, SIP, AIP, and several channels in any mode ("over" composes neither maxima,
   *   sums and first values nor several transparencies with one alpha): each rank casts its
   *   part of the rays into float pictures (light, transmittance and colour per channel, depth),
   *   rank 0 gathers and composes them in ray order as the ray-cast filter does
   *   (vtkConfocalDistributedRendering) and draws the whole picture; the other ranks draw
   *   nothing.
   * Default empty (0, -1, ...): the input is the whole volume.
   */
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  /// The whole volume's value range of channel `c`, which a piece cannot know from its own
  /// voxels: a piece uses it instead of its data's range when ValueRange is empty (the
  /// representation sets it from every rank's range). RemoveWholeValueRanges forgets them.
  void SetWholeValueRange(int c, double low, double high);
  void RemoveWholeValueRanges();
  /// The ghost voxels a piece needs around its own for these settings (`shade`: the volume
  /// property's): 1 for trilinear samples, n for the Hanning filter, 1 for shading gradients.
  int GetRequiredGhostLevels(bool shade) const;
  ///@}

  ///@{
  /// Bytes of the Hanning fast path's filtered volume kept for the next frame; Release frees it.
  /// The bricks FilteredVolumeMemoryLimit has freed since the filtered volume was started.
  vtkIdType GetFilteredVolumeBytes();
  void ReleaseFilteredVolume();
  vtkIdType GetNumberOfFreedFilteredBricks();
  /// How many times the block grid was built and the fast path's filtered volume started since
  /// the mapper was made: each frame that keeps its caches adds nothing (a new view direction
  /// starts the filtered volume again, except while the camera moves; new voxels rebuild both).
  int GetNumberOfBlockGridBuilds();
  /// The last frame's filter path: EXACT_FILTER or FAST_FILTER (-1: no filter, or no frame).
  int GetFilterMethodUsed();
  int GetNumberOfFilteredVolumeStarts();
  ///@}

protected:
  vtkConfocalVolumeMapper();
  ~vtkConfocalVolumeMapper() override;

  int Mode = BACK_TO_FRONT;
  int Traversal = BRESENHAM;
  double SampleDistance = 1.0;
  double ValueRange[2] = { 0.0, 0.0 };
  int OpacityModel = TRANSPARENCY_MODEL;
  double Threshold = 0.15;
  double Transparency = 0.85;
  double BackgroundIntensity = 0.0;
  double Exposure = 0.0;
  int NeighbourhoodSize = 0;
  double ActivityRadius = 3.0;
  int FilterUnits = PHYSICAL_UNITS;
  vtkTypeBool FilterInterpolation = 1;
  int FilterMethod = AUTOMATIC_FILTER;
  double FastAngularTolerance = 0.5;
  double FilteredVolumeMemoryLimit = 256.0; ///< MiB, 0: none
  vtkTypeBool EarlyRayTermination = 1;
  double TerminationTolerance = 1e-4;
  vtkTypeBool EmptySpaceSkipping = 1;
  double ImageSampleDistance = 1.0;
  double MaximumImageSampleDistance = 8.0;
  vtkTypeBool AutoAdjustSampleDistances = 1;
  vtkTypeBool IntermixIntersectingGeometry = 1;
  vtkTypeBool UseColorTransferFunction = 1;
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };

  int LastImageSize[2] = { 0, 0 };
  double LastImageSampleDistance = 1.0;
  bool LastFrameInteractive = false;
  double LastCastTime = 0.0;

private:
  vtkConfocalVolumeMapper(const vtkConfocalVolumeMapper&) = delete;
  void operator=(const vtkConfocalVolumeMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
