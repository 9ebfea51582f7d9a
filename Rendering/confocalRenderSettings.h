/**
 * @file confocalRenderSettings.h
 * @brief What decides a rendering besides the volume and the camera: mode, traversal, opacity
 * model, shading, the neighbourhood filter, and where the pixels go.
 *
 * Plain values shared by the ray caster's parts (confocalRayCaster.h) and filled by the two VTK
 * adapters (vtkConfocalRayCastFilter, vtkConfocalVolumeMapper). Values (Threshold,
 * BackgroundIntensity, the output) are in normalised units of the value range. VTK-free.
 */
#ifndef confocalRenderSettings_h
#define confocalRenderSettings_h

#include "confocalHanningFilter.h"
#include "confocalPhong.h"
#include "confocalPseudocolor.h"
#include "confocalTransferTable.h"
#include "confocalVolumeSampler.h"

#include <cfloat>
#include <vector>

namespace confocal::rendering
{

enum class ProjectionMode : int
{
  FirstIntensity = 0,
  MaximumIntensity = 1,
  SumIntensity = 2,
  AverageIntensity = 3,
  BackToFront = 4,
  FrontToBack = 5
};

enum class TraversalMethod : int
{
  Bresenham = 0,
  Exact = 1,
  Trilinear = 2
};

enum class OpacityModel : int
{
  Transparency = 0,    ///< the paper's: samples above the threshold have transparency t
  TransferFunction = 1 ///< opacity per unit length from a table, length-corrected
};

enum class EmissionModel : int
{
  Value = 0, ///< a sample's source is its value v
  Unit = 1   ///< a sample's source is 1 (the channel colour): the picture shows opacity
};

/// The Depth of a pixel whose ray has no contributing sample.
constexpr float NoDepth = -1.0f;

/// The paper's neighbourhood filter (eq. 14-16): on when N > 0 and Radius > 0 (with Radius 0
/// every weight vanishes and the filter is the identity).
struct HanningSettings
{
  int N = 0;           ///< the neighbourhood is (2N + 1)^3 voxels
  double Radius = 0.0; ///< r_max: world units (Physical) or voxels (Voxel)
  bool Fast = true;    ///< pre-filtered volume (FilteredVolume) instead of per-sample sums
  /// With Fast: the exact path instead where it costs less (confocalFilterChoice.h), unless the
  /// filtered volume of an earlier rendering serves this one.
  bool Automatic = false;
  /// The units of eq. 14's distances and of Radius (filters::HanningMetric).
  filters::HanningUnits Units = filters::HanningUnits::Physical;
  /// Voxel traversals (Bresenham, exact) read the filtered field by trilinear interpolation at
  /// the ray's point nearest each visited voxel's centre instead of at the centre.
  bool Interpolate = true;

  bool Active() const { return this->N > 0 && this->Radius > 0.0; }
  /// How far rounding can take a filtered sample (float sums of up to (2N + 1)^3 terms, a
  /// division, trilinear lerps) beyond its neighbours' normalised range.
  float RoundingMargin() const
  {
    const int side = 2 * this->N + 1;
    return this->Active() ? (2.0f * static_cast<float>(side * side * side) + 16.0f) * FLT_EPSILON
                          : 0.0f;
  }
};

/// Everything that decides the picture besides the volume and the camera. Values (Threshold,
/// BackgroundIntensity, the output) are in normalised units of the value range.
struct RenderSettings
{
  ProjectionMode Mode = ProjectionMode::MaximumIntensity;
  TraversalMethod Traversal = TraversalMethod::Bresenham;
  OpacityModel Opacity = OpacityModel::Transparency;
  EmissionModel Emission = EmissionModel::Value;
  float Threshold = 0.0f;           ///< FIP and the transparency model: samples above it count
  float Transparency = 0.85f;       ///< t of the transparency model, per nominal sample
  float BackgroundIntensity = 0.0f; ///< I0 of eq. 5-6, the light entering from behind
  double SampleDistance = 1.0;      ///< trilinear step, world units
  bool Shade = false;
  bool TwoSidedLighting = true;
  PhongMaterial Material;
  std::vector<PhongLight> Lights; ///< world coordinates; the caster adds none
  /// Compositing: whether the light from behind, I0, is seen where a ray misses the volume or
  /// is stopped by opaque geometry (RenderTarget::MaxDistance) as well as through the volume.
  /// The filter's picture has it everywhere; the volume mapper only through the volume, since
  /// the render window's own background (or the geometry) is what lies behind elsewhere.
  bool BackgroundEverywhere = true;
  bool EarlyTermination = true;
  double TerminationTolerance = 1e-4;
  bool SkipEmptySpace = true;
  int Channels = 1;
  Rgb ChannelColors[MaxChannels];
  /// The transfer-function model's tables, one per channel (required by that model).
  const TransferTable* Tables[MaxChannels] = {};
  HanningSettings Hanning;

  bool IsCompositing() const
  {
    return this->Mode == ProjectionMode::BackToFront || this->Mode == ProjectionMode::FrontToBack;
  }
};

/// Where the pixels go: W x H row-major (j = 0 the bottom row), Intensity with one value per
/// channel, RGBA four, Depth one (may be null). MaxDistance (may be null) stops each ray at that
/// world distance from its start: opaque geometry drawn before the volume (the depth buffer).
/// For composing the images of a volume's pieces, compositing can also give per channel the
/// transmittance (one value) and the channel's own light (three, RGB); each may be null.
struct RenderTarget
{
  int Width = 0;
  int Height = 0;
  float* Intensity = nullptr;
  float* Rgba = nullptr;
  float* Depth = nullptr;
  const float* MaxDistance = nullptr;
  float* Transmittance = nullptr;
  float* ChannelRgb = nullptr;
};

} // namespace confocal::rendering

#endif
