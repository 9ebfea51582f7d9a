/**
 * @file confocalRayCaster.h
 * @brief Direct volume rendering along arbitrary rays: one pixel per ray, image tiles on demand.
 *
 * For each pixel, RayCaster takes the camera ray (confocalRayCamera.h), clips it to the volume
 * box in index space (confocalRayBox.h), walks it with one of the three traversals
 * (confocalVoxelTraversal.h) and hands every sample to an integrator:
 *
 *   traversal -> sample evaluation (values, gradient) -> classification -> accumulation
 *
 * - sample evaluation (VoxelEvaluator, TrilinearEvaluator) reads the voxels in place
 *   (confocalVolumeSampler.h); with the paper's neighbourhood filter (eq. 14-16) the Hanning
 *   evaluators replace them: the exact path sums the (2n+1)^3 neighbours of every sample, the
 *   fast path reads the volume pre-filtered along the view direction (confocalHanningSampler.h,
 *   confocalFilteredVolume.h);
 * - the integrators implement the modes: FIP (the first sample above the threshold, its value),
 *   MIP (the largest sample), SIP (sum of v_i ℓ_i, ℓ_i the world length a sample stands for),
 *   AIP (SIP / L with L the length of the ray inside the volume: the mean along the ray), and
 *   compositing (confocalCompositing.h) back to front (eq. 5) or front to back (eq. 6), with the
 *   transparency model or the transfer-function model and optional Phong shading (eq. 1);
 * - each channel is integrated on its own.
 *
 * The pixel loop is templated on the scalar type, the traversal and the mode; a pixel depends
 * on nothing but its ray, so any tiling and any number of threads give the same image, bit for
 * bit. Work done per sample is only what the mode needs (no gradient unless shading), rays stop
 * early (FIP hit, MIP at the top of the range, front-to-back opacity saturated: see
 * RemainingContributionBound) and blocks that cannot contribute are skipped (SkipGrid).
 * VTK-free: the VTK adapter is vtkConfocalRayCastFilter.
 */
#ifndef confocalRayCaster_h
#define confocalRayCaster_h

#include "confocalBlockGrid.h"
#include "confocalCompositing.h"
#include "confocalHanningSampler.h"
#include "confocalPhong.h"
#include "confocalPseudocolor.h"
#include "confocalRayBox.h"
#include "confocalRayCamera.h"
#include "confocalTransferTable.h"
#include "confocalVolumeGeometry.h"
#include "confocalVolumeSampler.h"
#include "confocalVoxelTraversal.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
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
  double Radius = 0.0; ///< r_max, world units
  bool Fast = true;    ///< pre-filtered volume (FilteredVolume) instead of per-sample sums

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
  bool EarlyTermination = true;
  double TerminationTolerance = 1e-4;
  bool SkipEmptySpace = true;
  int Channels = 1;
  Rgb ChannelColors[MaxChannels];
  /// The transfer-function model's tables, one per channel (required by that model).
  const TransferTable* Tables[MaxChannels] = {};
  HanningSettings Hanning;
};

/// Where the pixels go: W x H row-major (j = 0 the bottom row), Intensity with one value per
/// channel, RGBA four, Depth one (may be null).
struct RenderTarget
{
  int Width = 0;
  int Height = 0;
  float* Intensity = nullptr;
  float* Rgba = nullptr;
  float* Depth = nullptr;
};

/**
 * The block grid seen by one rendering: per block and channel the normalised range, and a bit
 * per channel saying whether a sample in the block can contribute in this mode: above the
 * threshold (FIP, transparency model), non-zero (SIP, AIP), with some opacity (transfer-function
 * model). MIP compares the normalised maximum with the ray's current maximum. A voxel sample is
 * one of the block's values, so these tests are exact.
 *
 * A trilinear sample is three nested float lerps a + w (b - a) of the corners' raw values;
 * rounding can take it outside the corners' range, by at most about 4.5 ulp of the largest
 * magnitude M (1.5 ulp per level). The raw range of a non-constant block is therefore widened by
 * 16 FLT_EPSILON M before normalisation (a constant block interpolates exactly), which keeps
 * skipping exact for every type at the price of a few blocks whose maximum equals the ray's.
 *
 * With the Hanning filter a sample is a weighted mean over a neighbourhood of radius n (in
 * voxels per axis): the block grid must then be built with an apron of n points (BlockGrid's
 * apron), and the normalised range is widened by HanningSettings::RoundingMargin().
 */
class SkipGrid
{
public:
  void Build(const BlockGrid& grid, const ValueScale* scales, const RenderSettings& settings)
  {
    this->Layout = grid.GetLayout();
    const int nb = grid.GetNumberOfBlocks(), nc = grid.GetNumberOfChannels();
    this->Channels = nc;
    const bool trilinear = settings.Traversal == TraversalMethod::Trilinear;
    this->NormalisedMax.resize(static_cast<std::size_t>(nb) * nc);
    this->Occupancy.assign(static_cast<std::size_t>(nb), 0);
    const bool transferFunction = settings.Opacity == OpacityModel::TransferFunction &&
      (settings.Mode == ProjectionMode::BackToFront ||
        settings.Mode == ProjectionMode::FrontToBack);
    const bool sum = settings.Mode == ProjectionMode::SumIntensity ||
      settings.Mode == ProjectionMode::AverageIntensity;
    for (int b = 0; b < nb; ++b)
    {
      std::uint8_t bits = 0;
      for (int c = 0; c < nc; ++c)
      {
        float rlo = grid.GetMin(b, c), rhi = grid.GetMax(b, c);
        if (trilinear && rlo != rhi)
        {
          const float margin = 16.0f * FLT_EPSILON * std::max(std::abs(rlo), std::abs(rhi));
          if (std::isfinite(margin))
          {
            rlo -= margin;
            rhi += margin;
          }
        }
        // A filtered sample of a block whose values are all 0 is exactly 0 (no margin).
        const float margin = settings.Hanning.RoundingMargin();
        const float lo = std::max(scales[c](rlo) - margin, 0.0f);
        float hi = scales[c](rhi);
        hi = hi > 0.0f ? std::min(hi + margin, 1.0f) : hi;
        this->NormalisedMax[static_cast<std::size_t>(b) * nc + c] = hi;
        bool occupied;
        if (transferFunction)
        {
          occupied = settings.Tables[c] && settings.Tables[c]->AnyOpacity(lo, hi);
        }
        else
        {
          occupied = hi > (sum ? 0.0f : settings.Threshold);
        }
        bits = static_cast<std::uint8_t>(bits | (occupied ? 1u << c : 0u));
      }
      this->Occupancy[static_cast<std::size_t>(b)] = bits;
    }
  }

  const BlockLayout& GetLayout() const { return this->Layout; }
  std::uint8_t GetOccupancy(int block) const
  {
    return this->Occupancy[static_cast<std::size_t>(block)];
  }
  /// The block's normalised maximum of channel c (bounding trilinear samples too).
  float GetMaximum(int block, int c) const
  {
    return this->NormalisedMax[static_cast<std::size_t>(block) * this->Channels + c];
  }

private:
  BlockLayout Layout;
  int Channels = 0;
  std::vector<float> NormalisedMax;
  std::vector<std::uint8_t> Occupancy;
};

/**
 * The channels that can contribute to a rendering somewhere (bit c): a block's occupancy bit
 * (for MIP, a channel maximum above 0) in some block; every channel without a skip grid. The
 * Hanning fast path filters only these: a channel that cannot contribute in any block contributes
 * nothing whatever its samples' values, as the skip grid's ranges bound both the filtered and the
 * unfiltered samples, so it is read unfiltered.
 */
inline std::uint8_t ContributingChannels(
  const SkipGrid* skip, int blocks, const RenderSettings& settings)
{
  const int nc = settings.Channels;
  if (!skip)
  {
    return static_cast<std::uint8_t>((1u << nc) - 1u);
  }
  std::uint8_t channels = 0;
  for (int b = 0; b < blocks; ++b)
  {
    if (settings.Mode == ProjectionMode::MaximumIntensity)
    {
      for (int c = 0; c < nc; ++c)
      {
        channels =
          static_cast<std::uint8_t>(channels | (skip->GetMaximum(b, c) > 0.0f ? 1u << c : 0u));
      }
    }
    else
    {
      channels = static_cast<std::uint8_t>(channels | skip->GetOccupancy(b));
    }
  }
  return channels;
}

/// What a ray gives a pixel.
struct PixelValue
{
  float Intensity[MaxChannels];
  float Rgb[3];
  float Alpha = 1.0f;
  float Depth = NoDepth;
};

struct CompositeConstants;

/// What every integrator of one ray knows.
struct RayContext
{
  const RenderSettings* Settings = nullptr;
  const SkipGrid* Skip = nullptr;
  const VolumeGeometry* Geometry = nullptr;
  Vec3 Origin, Direction;     ///< world ray
  double Length = 0.0;        ///< T1 - T0, world units
  double NominalLength = 1.0; ///< the length of one whole sample of the traversal
  const CompositeConstants* Composite = nullptr;
  std::vector<float>* Record = nullptr;     ///< back-to-front samples, the thread's buffer
  const HanningContext* Hanning = nullptr;  ///< the neighbourhood filter, when on
  std::vector<double>* Window = nullptr;    ///< the thread's buffer for a ray's Hanning window
  FilteredBrickWorkspace* Bricks = nullptr; ///< the thread's workspace for the fast path's bricks
};

/// One thread's buffers, reused from ray to ray.
struct RayScratch
{
  std::vector<float> Record;     ///< back-to-front samples
  std::vector<double> Window;    ///< a ray's Hanning window (central projection)
  FilteredBrickWorkspace Bricks; ///< computing the fast path's bricks
};

/**
 * The sample evaluation of the voxel traversals: the voxel's own values and eq. 13 gradient.
 *
 * An evaluator is made per ray from the volume and the ray (RayContext: world origin and
 * direction, the settings) and answers two calls per sample: Values() for every channel, then,
 * when shading, Gradient() for a channel. A neighbourhood filter (the paper's eq. 14-16: weights
 * from the distance of each neighbour to the ray) is a third evaluator with the same calls; the
 * block grid's apron must then grow by the neighbourhood's radius.
 */
template <typename T>
class VoxelEvaluator
{
public:
  using Sample = VoxelSample;
  VoxelEvaluator(const VolumeView<T>& view, const RayContext&)
    : View(view)
  {
  }
  void Values(const VoxelSample& s, float* values) { VoxelValues(this->View, s.Index, values); }
  /// Value per index step; call after Values() for the same sample.
  Vec3 Gradient(const VoxelSample& s, int c) const
  {
    return VoxelGradient(this->View, s.Index[0], s.Index[1], s.Index[2], c);
  }
  static Vec3 IndexPoint(const VoxelSample& s) { return Vec3(s.Index[0], s.Index[1], s.Index[2]); }

private:
  const VolumeView<T>& View;
};

/// The sample evaluation of the trilinear traversal.
template <typename T>
class TrilinearEvaluator
{
public:
  using Sample = PointSample;
  TrilinearEvaluator(const VolumeView<T>& view, const RayContext&)
    : View(view)
  {
  }
  void Values(const PointSample& s, float* values) { TrilinearValues(this->View, s.Cell, values); }
  /// Value per index step.
  Vec3 Gradient(const PointSample& s, int c) const
  {
    return TrilinearGradient(this->View, s.Cell, c);
  }
  static Vec3 IndexPoint(const PointSample& s) { return Vec3(s.Position); }

private:
  const VolumeView<T>& View;
};

/**
 * The exact path of the Hanning filter at voxel samples: eq. 14-16 summed over the (2n+1)^3
 * neighbours, with the window of the ray's direction (shared in parallel projection, built per
 * ray in central projection). The reference: clear rather than fast.
 */
template <typename T>
class HanningExactVoxelEvaluator
{
public:
  using Sample = VoxelSample;
  HanningExactVoxelEvaluator(const VolumeView<T>& view, const RayContext& ray)
    : View(view)
    , N(ray.Hanning->N)
    , Window(ray.Hanning->Window(ray.Direction, *ray.Window))
  {
  }
  void Values(const VoxelSample& s, float* values)
  {
    HanningVoxelValues(this->View, this->N, this->Window, s.Index, values);
  }
  Vec3 Gradient(const VoxelSample& s, int c) const
  {
    return HanningVoxelGradient(this->View, this->N, this->Window, s.Index, c);
  }
  static Vec3 IndexPoint(const VoxelSample& s) { return Vec3(s.Index[0], s.Index[1], s.Index[2]); }

private:
  const VolumeView<T>& View;
  int N;
  const double* Window;
};

/// The exact path at trilinear samples: the blend of the cell's eight filtered corners.
template <typename T>
class HanningExactTrilinearEvaluator
{
public:
  using Sample = PointSample;
  HanningExactTrilinearEvaluator(const VolumeView<T>& view, const RayContext& ray)
    : View(view)
    , N(ray.Hanning->N)
    , Window(ray.Hanning->Window(ray.Direction, *ray.Window))
  {
  }
  void Values(const PointSample& s, float* values)
  {
    HanningTrilinearValues(this->View, this->N, this->Window, s.Cell, values);
  }
  Vec3 Gradient(const PointSample& s, int c) const
  {
    return HanningTrilinearGradient(this->View, this->N, this->Window, s.Cell, c);
  }
  static Vec3 IndexPoint(const PointSample& s) { return Vec3(s.Position); }

private:
  const VolumeView<T>& View;
  int N;
  const double* Window;
};

/// The fast path at voxel samples: the pre-filtered volume (FilteredVolume).
template <typename T>
class HanningFastVoxelEvaluator
{
public:
  using Sample = VoxelSample;
  HanningFastVoxelEvaluator(const VolumeView<T>& view, const RayContext& ray)
    : Reader(view, *ray.Hanning, ray.Direction, ray.Window, ray.Bricks)
  {
  }
  void Values(const VoxelSample& s, float* values) { this->Reader.Values(s.Index, values); }
  Vec3 Gradient(const VoxelSample& s, int c) const { return this->Reader.Gradient(s.Index, c); }
  static Vec3 IndexPoint(const VoxelSample& s) { return Vec3(s.Index[0], s.Index[1], s.Index[2]); }

private:
  mutable FastHanningReader<T> Reader; // builds the ray's window on first need
};

/// The fast path at trilinear samples: trilinear interpolation of the pre-filtered volume.
template <typename T>
class HanningFastTrilinearEvaluator
{
public:
  using Sample = PointSample;
  HanningFastTrilinearEvaluator(const VolumeView<T>& view, const RayContext& ray)
    : Reader(view, *ray.Hanning, ray.Direction, ray.Window, ray.Bricks)
  {
  }
  void Values(const PointSample& s, float* values) { this->Reader.TrilinearValues(s.Cell, values); }
  Vec3 Gradient(const PointSample& s, int c) const
  {
    return this->Reader.TrilinearGradient(s.Cell, c);
  }
  static Vec3 IndexPoint(const PointSample& s) { return Vec3(s.Position); }

private:
  mutable FastHanningReader<T> Reader;
};

/// Per-execution constants of compositing, shared by all rays.
struct CompositeConstants
{
  float LogTransparency = 0.0f;
  double Bound[MaxChannels]; ///< max(S_max, I0) per channel, or +inf: never stop
  bool Colored[MaxChannels]; ///< channel with an RGB table
  bool AnyColored = false;
  std::vector<Vec3> LightDirections; ///< unit, world (directional lights)
  bool AllDirectional = true;

  void Prepare(const RenderSettings& s)
  {
    this->LogTransparency = std::log(s.Transparency);
    const double shadeMax =
      s.Shade ? PhongMaximum(s.Lights.data(), static_cast<int>(s.Lights.size()), s.Material) : 1.0;
    this->AnyColored = false;
    for (int c = 0; c < s.Channels; ++c)
    {
      const TransferTable* table = s.Tables[c];
      double source;
      this->Colored[c] = false;
      if (s.Opacity == OpacityModel::Transparency)
      {
        source = s.Transparency < 1.0f ? 1.0 / (1.0 - static_cast<double>(s.Transparency))
                                       : std::numeric_limits<double>::infinity();
      }
      else
      {
        source = 1.0;
        if (table && table->HasColor())
        {
          this->Colored[c] = true;
          this->AnyColored = true;
          source = std::max(source, static_cast<double>(table->GetMaximumColor()));
        }
      }
      this->Bound[c] = std::max(source * shadeMax, static_cast<double>(s.BackgroundIntensity));
    }
    this->AllDirectional = true;
    this->LightDirections.clear();
    for (const PhongLight& light : s.Lights)
    {
      this->LightDirections.push_back(Normalized(light.Vector));
      this->AllDirectional = this->AllDirectional && !light.Positional;
    }
  }
};

/// FIP: per channel the first sample above the threshold.
template <class Evaluator>
class FirstIntensityIntegrator
{
public:
  using EvaluatorType = Evaluator;
  FirstIntensityIntegrator(const RayContext& ray, Evaluator evaluator)
    : Ray(ray)
    , Eval(evaluator)
  {
    const int nc = ray.Settings->Channels;
    this->Pending = static_cast<std::uint8_t>((1u << nc) - 1u);
    std::fill(this->Value, this->Value + nc, 0.0f);
  }
  bool CanSkipBlock(int block) const
  {
    return (this->Ray.Skip->GetOccupancy(block) & this->Pending) == 0;
  }
  bool Visit(const typename Evaluator::Sample& s)
  {
    float v[MaxChannels];
    this->Eval.Values(s, v);
    const float threshold = this->Ray.Settings->Threshold;
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      if ((this->Pending >> c & 1u) && v[c] > threshold)
      {
        this->Value[c] = v[c];
        this->Pending = static_cast<std::uint8_t>(this->Pending & ~(1u << c));
        if (this->Depth < 0.0)
        {
          this->Depth = s.Distance;
        }
      }
    }
    return this->Pending != 0 || !this->Ray.Settings->EarlyTermination;
  }
  void Finish(PixelValue& p) const
  {
    std::copy(this->Value, this->Value + this->Ray.Settings->Channels, p.Intensity);
    p.Depth = this->Depth < 0.0 ? NoDepth : static_cast<float>(this->Depth);
  }

private:
  const RayContext& Ray;
  Evaluator Eval;
  std::uint8_t Pending = 0;
  float Value[MaxChannels];
  double Depth = -1.0;
};

/// MIP: per channel the largest sample; Depth where the first one of them is.
template <class Evaluator>
class MaximumIntensityIntegrator
{
public:
  using EvaluatorType = Evaluator;
  MaximumIntensityIntegrator(const RayContext& ray, Evaluator evaluator)
    : Ray(ray)
    , Eval(evaluator)
  {
    std::fill(this->Max, this->Max + MaxChannels, 0.0f);
    std::fill(this->At, this->At + MaxChannels, -1.0);
  }
  /// A block whose maximum does not exceed the current maximum cannot change it (nor the
  /// position of its first occurrence).
  bool CanSkipBlock(int block) const
  {
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      if (this->Ray.Skip->GetMaximum(block, c) > this->Max[c])
      {
        return false;
      }
    }
    return true;
  }
  bool Visit(const typename Evaluator::Sample& s)
  {
    float v[MaxChannels];
    this->Eval.Values(s, v);
    bool saturated = true;
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      if (v[c] > this->Max[c])
      {
        this->Max[c] = v[c];
        this->At[c] = s.Distance;
      }
      saturated = saturated && this->Max[c] >= 1.0f;
    }
    return !(saturated && this->Ray.Settings->EarlyTermination);
  }
  void Finish(PixelValue& p) const
  {
    double depth = std::numeric_limits<double>::infinity();
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      p.Intensity[c] = this->Max[c];
      if (this->At[c] >= 0.0)
      {
        depth = std::min(depth, this->At[c]);
      }
    }
    p.Depth = std::isfinite(depth) ? static_cast<float>(depth) : NoDepth;
  }

private:
  const RayContext& Ray;
  Evaluator Eval;
  float Max[MaxChannels];
  double At[MaxChannels];
};

/// SIP (sum of v_i ℓ_i) and AIP (that sum / L).
template <class Evaluator>
class SumIntensityIntegrator
{
public:
  using EvaluatorType = Evaluator;
  SumIntensityIntegrator(const RayContext& ray, Evaluator evaluator)
    : Ray(ray)
    , Eval(evaluator)
  {
    std::fill(this->Sum, this->Sum + MaxChannels, 0.0);
    this->All = static_cast<std::uint8_t>((1u << ray.Settings->Channels) - 1u);
  }
  bool CanSkipBlock(int block) const
  {
    return (this->Ray.Skip->GetOccupancy(block) & this->All) == 0;
  }
  bool Visit(const typename Evaluator::Sample& s)
  {
    float v[MaxChannels];
    this->Eval.Values(s, v);
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      this->Sum[c] += static_cast<double>(v[c]) * s.Length;
      if (v[c] > 0.0f && this->Depth < 0.0)
      {
        this->Depth = s.Distance;
      }
    }
    return true;
  }
  void Finish(PixelValue& p) const
  {
    const bool average = this->Ray.Settings->Mode == ProjectionMode::AverageIntensity;
    for (int c = 0; c < this->Ray.Settings->Channels; ++c)
    {
      const double value =
        average ? (this->Ray.Length > 0.0 ? this->Sum[c] / this->Ray.Length : 0.0) : this->Sum[c];
      p.Intensity[c] = static_cast<float>(value);
    }
    p.Depth = this->Depth < 0.0 ? NoDepth : static_cast<float>(this->Depth);
  }

private:
  const RayContext& Ray;
  Evaluator Eval;
  double Sum[MaxChannels];
  double Depth = -1.0;
  std::uint8_t All = 0;
};

/**
 * Compositing, eq. 5 (BackToFront) or eq. 6 (FrontToBack) in eq. 5's convention (see
 * confocalCompositing.h). Both classify and shade the same samples in the same order; front to
 * back accumulates as it goes and may stop early, back to front records the samples that
 * contribute (per thread, reused from ray to ray) and runs eq. 5's recursion from the far end.
 */
template <class Evaluator>
class CompositeIntegrator
{
public:
  using EvaluatorType = Evaluator;
  CompositeIntegrator(const RayContext& ray, Evaluator evaluator)
    : Ray(ray)
    , Eval(evaluator)
    , K(*ray.Composite)
    , Record(ray.Record)
  {
    const RenderSettings& s = *ray.Settings;
    this->BackToFrontMode = s.Mode == ProjectionMode::BackToFront;
    this->Active = static_cast<std::uint8_t>((1u << s.Channels) - 1u);
    this->Stride = s.Channels * (this->K.AnyColored ? 5 : 2);
    if (this->BackToFrontMode)
    {
      this->Record->clear();
    }
    for (int c = 0; c < s.Channels; ++c)
    {
      this->Acc[c] = FrontToBack();
      this->RgbI[c][0] = this->RgbI[c][1] = this->RgbI[c][2] = 0.0;
    }
  }

  bool CanSkipBlock(int block) const
  {
    return (this->Ray.Skip->GetOccupancy(block) & this->Active) == 0;
  }

  bool Visit(const typename Evaluator::Sample& s)
  {
    const RenderSettings& settings = *this->Ray.Settings;
    const int nc = settings.Channels;
    float v[MaxChannels];
    this->Eval.Values(s, v);
    SlabSample slab[MaxChannels];
    float rgb[MaxChannels][3];
    bool any = false;
    for (int c = 0; c < nc; ++c)
    {
      if (!(this->Active >> c & 1u) || !this->Classify(c, v[c], s.Length, slab[c]))
      {
        slab[c] = SlabSample();
        rgb[c][0] = rgb[c][1] = rgb[c][2] = 0.0f;
        continue;
      }
      any = true;
      float factor = 1.0f;
      if (settings.Shade)
      {
        factor = static_cast<float>(this->Shade(s, c));
        slab[c].Emission *= factor;
      }
      if (this->K.Colored[c])
      {
        settings.Tables[c]->GetColor(v[c], rgb[c]);
        const float weight = (1.0f - slab[c].Transparency) * factor;
        for (float& x : rgb[c])
        {
          x *= weight;
        }
      }
      else
      {
        rgb[c][0] = rgb[c][1] = rgb[c][2] = 0.0f;
      }
    }
    if (!any)
    {
      return true;
    }
    if (this->Depth < 0.0)
    {
      this->Depth = s.Distance;
    }
    if (this->BackToFrontMode)
    {
      for (int c = 0; c < nc; ++c)
      {
        this->Record->push_back(slab[c].Emission);
        this->Record->push_back(slab[c].Transparency);
        if (this->K.AnyColored)
        {
          this->Record->insert(this->Record->end(), rgb[c], rgb[c] + 3);
        }
      }
      return true;
    }
    for (int c = 0; c < nc; ++c)
    {
      const double T = this->Acc[c].T;
      for (int k = 0; k < 3; ++k)
      {
        this->RgbI[c][k] += T * static_cast<double>(rgb[c][k]);
      }
      this->Acc[c].Add(
        static_cast<double>(slab[c].Emission), static_cast<double>(slab[c].Transparency));
    }
    if (settings.EarlyTermination && settings.TerminationTolerance > 0.0)
    {
      for (int c = 0; c < nc; ++c)
      {
        if ((this->Active >> c & 1u) &&
          this->Acc[c].T * this->K.Bound[c] < settings.TerminationTolerance)
        {
          this->Active = static_cast<std::uint8_t>(this->Active & ~(1u << c));
        }
      }
      return this->Active != 0;
    }
    return true;
  }

  void Finish(PixelValue& p)
  {
    const RenderSettings& settings = *this->Ray.Settings;
    const int nc = settings.Channels;
    const double i0 = static_cast<double>(settings.BackgroundIntensity);
    double rgb[3] = { 0.0, 0.0, 0.0 };
    double transmittance = 1.0;
    if (this->BackToFrontMode)
    {
      double I[MaxChannels], T[MaxChannels], C[MaxChannels][3];
      for (int c = 0; c < nc; ++c)
      {
        I[c] = i0;
        T[c] = 1.0;
        for (int k = 0; k < 3; ++k)
        {
          C[c][k] = i0 * static_cast<double>(settings.ChannelColors[c][k]);
        }
      }
      const std::vector<float>& r = *this->Record;
      for (std::size_t end = r.size(); end > 0; end -= static_cast<std::size_t>(this->Stride))
      {
        const float* sample = r.data() + end - this->Stride;
        for (int c = 0; c < nc; ++c)
        {
          const float* e = sample + c * (this->K.AnyColored ? 5 : 2);
          const double t = static_cast<double>(e[1]);
          I[c] = static_cast<double>(e[0]) + t * I[c];
          T[c] *= t;
          if (this->K.AnyColored)
          {
            for (int k = 0; k < 3; ++k)
            {
              C[c][k] = static_cast<double>(e[2 + k]) + t * C[c][k];
            }
          }
        }
      }
      for (int c = 0; c < nc; ++c)
      {
        p.Intensity[c] = static_cast<float>(I[c]);
        transmittance *= T[c];
        for (int k = 0; k < 3; ++k)
        {
          rgb[k] +=
            this->K.Colored[c] ? C[c][k] : I[c] * static_cast<double>(settings.ChannelColors[c][k]);
        }
      }
    }
    else
    {
      for (int c = 0; c < nc; ++c)
      {
        const double I = this->Acc[c].Result(i0);
        p.Intensity[c] = static_cast<float>(I);
        transmittance *= this->Acc[c].T;
        for (int k = 0; k < 3; ++k)
        {
          const double colour = static_cast<double>(settings.ChannelColors[c][k]);
          rgb[k] +=
            this->K.Colored[c] ? this->RgbI[c][k] + this->Acc[c].T * i0 * colour : I * colour;
        }
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      p.Rgb[k] = static_cast<float>(rgb[k]);
    }
    p.Alpha = static_cast<float>(1.0 - transmittance);
    p.Depth = this->Depth < 0.0 ? NoDepth : static_cast<float>(this->Depth);
  }

private:
  /// The sample's slab in channel c; false when it adds nothing (below the threshold, zero
  /// opacity).
  bool Classify(int c, float v, double length, SlabSample& slab) const
  {
    const RenderSettings& s = *this->Ray.Settings;
    if (s.Opacity == OpacityModel::Transparency)
    {
      if (!(v > s.Threshold))
      {
        return false;
      }
      const double fraction =
        length == this->Ray.NominalLength ? 1.0 : length / this->Ray.NominalLength;
      slab = TransparencySample(v, s.Transparency, this->K.LogTransparency, fraction);
      return true;
    }
    const TransferTable& table = *s.Tables[c];
    const float t = length == table.GetFixedLength() ? table.GetFixedTransparency(v)
                                                     : table.GetTransparency(v, length);
    if (!(t < 1.0f))
    {
      return false;
    }
    slab = ExtinctionSample(s.Emission == EmissionModel::Value ? v : 1.0f, t);
    return true;
  }

  /// Eq. 1 at the sample, with N = -grad G / |grad G| in world units (pointing out of bright
  /// structures), V towards the eye.
  double Shade(const typename Evaluator::Sample& s, int c) const
  {
    const RenderSettings& settings = *this->Ray.Settings;
    const Vec3 g = this->Ray.Geometry->GradientToWorld(this->Eval.Gradient(s, c));
    const double g2 = Dot(g, g);
    const Vec3 n = g2 > 1e-30 ? g * (-1.0 / std::sqrt(g2)) : Vec3();
    const Vec3 view = -this->Ray.Direction;
    const int nl = static_cast<int>(settings.Lights.size());
    if (this->K.AllDirectional)
    {
      // Directions are known: avoid normalising them per sample.
      double intensity = settings.Material.Ambient * settings.Material.AmbientIntensity;
      if (!(g2 > 1e-30))
      {
        return intensity;
      }
      Vec3 normal = n;
      if (settings.TwoSidedLighting && Dot(normal, view) < 0.0)
      {
        normal = -normal;
      }
      for (int i = 0; i < nl; ++i)
      {
        intensity += PhongLightTerm(normal, view, this->K.LightDirections[i],
          settings.Lights[i].Intensity, settings.Material);
      }
      return intensity;
    }
    const Vec3 point = this->Ray.Geometry->IndexToPoint(Evaluator::IndexPoint(s));
    return PhongIntensity(
      n, view, point, settings.Lights.data(), nl, settings.Material, settings.TwoSidedLighting);
  }

  const RayContext& Ray;
  Evaluator Eval;
  const CompositeConstants& K;
  std::vector<float>* Record;
  FrontToBack Acc[MaxChannels];
  double RgbI[MaxChannels][3];
  double Depth = -1.0;
  std::uint8_t Active = 0;
  int Stride = 2;
  bool BackToFrontMode = false;
};

/// Renders image tiles of one view of one volume; see the file comment.
template <typename T>
class RayCaster
{
public:
  /// `skip` may be null (no empty-space skipping). With the Hanning filter on
  /// (settings.Hanning), `hanning` is required (and its FilteredVolume for the fast path); the
  /// skip grid must then come from a block grid with an apron of N points. The objects must
  /// outlive the caster.
  RayCaster(const VolumeView<T>& view, const VolumeGeometry& geometry, const RayCamera& camera,
    const RenderSettings& settings, const SkipGrid* skip, const HanningContext* hanning = nullptr)
    : View(view)
    , Geometry(geometry)
    , Camera(camera)
    , Settings(settings)
    , Skip(settings.SkipEmptySpace ? skip : nullptr)
    , Hanning(settings.Hanning.Active() ? hanning : nullptr)
  {
    this->Composite.Prepare(settings);
  }

  /// Renders the pixels [x0, x1) x [y0, y1). `scratch` holds the calling thread's buffers
  /// (grown as needed, reused).
  void RenderTile(
    int x0, int x1, int y0, int y1, const RenderTarget& target, RayScratch& scratch) const
  {
    const bool filtered = this->Hanning != nullptr;
    const bool fast = filtered && this->Hanning->Fast != nullptr;
    switch (this->Settings.Traversal)
    {
      case TraversalMethod::Bresenham:
        this->RenderVoxelTile<BresenhamTraversal>(filtered, fast, x0, x1, y0, y1, target, scratch);
        break;
      case TraversalMethod::Exact:
        this->RenderVoxelTile<ExactTraversal>(filtered, fast, x0, x1, y0, y1, target, scratch);
        break;
      case TraversalMethod::Trilinear:
        if (fast)
        {
          this->RenderTileWith<UniformTraversal, HanningFastTrilinearEvaluator<T>>(
            x0, x1, y0, y1, target, scratch);
        }
        else if (filtered)
        {
          this->RenderTileWith<UniformTraversal, HanningExactTrilinearEvaluator<T>>(
            x0, x1, y0, y1, target, scratch);
        }
        else
        {
          this->RenderTileWith<UniformTraversal, TrilinearEvaluator<T>>(
            x0, x1, y0, y1, target, scratch);
        }
        break;
    }
  }

  /// The world ray of pixel (i, j) clipped to the volume, in index space; false if it misses.
  bool PixelRay(int i, int j, Vec3& origin, Vec3& direction, IndexRay& ray) const
  {
    this->Camera.PixelRay(i, j, origin, direction);
    const Vec3 p = this->Geometry.PointToIndex(origin);
    Vec3 d = this->Geometry.VectorToIndex(direction);
    const double largest = std::max({ std::abs(d[0]), std::abs(d[1]), std::abs(d[2]) });
    for (int a = 0; a < 3; ++a)
    {
      if (std::abs(d[a]) < 1e-12 * largest)
      {
        d[a] = 0.0; // a ray parallel to an axis up to rounding is parallel to it
      }
    }
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = -0.5;
      hi[a] = this->Geometry.Dims[a] - 0.5;
    }
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    if (!ClipRayToBox(p.V, d.V, lo, hi, t0, t1))
    {
      return false;
    }
    ray.Entry = p + t0 * d;
    ray.Direction = d;
    ray.T0 = t0;
    ray.T1 = t1;
    return true;
  }

private:
  template <class Traversal>
  void RenderVoxelTile(bool filtered, bool fast, int x0, int x1, int y0, int y1,
    const RenderTarget& target, RayScratch& scratch) const
  {
    if (fast)
    {
      this->RenderTileWith<Traversal, HanningFastVoxelEvaluator<T>>(
        x0, x1, y0, y1, target, scratch);
    }
    else if (filtered)
    {
      this->RenderTileWith<Traversal, HanningExactVoxelEvaluator<T>>(
        x0, x1, y0, y1, target, scratch);
    }
    else
    {
      this->RenderTileWith<Traversal, VoxelEvaluator<T>>(x0, x1, y0, y1, target, scratch);
    }
  }

  template <class Traversal, class Evaluator>
  void RenderTileWith(
    int x0, int x1, int y0, int y1, const RenderTarget& target, RayScratch& scratch) const
  {
    switch (this->Settings.Mode)
    {
      case ProjectionMode::FirstIntensity:
        this->Loop<Traversal, FirstIntensityIntegrator<Evaluator>>(x0, x1, y0, y1, target, scratch);
        break;
      case ProjectionMode::MaximumIntensity:
        this->Loop<Traversal, MaximumIntensityIntegrator<Evaluator>>(
          x0, x1, y0, y1, target, scratch);
        break;
      case ProjectionMode::SumIntensity:
      case ProjectionMode::AverageIntensity:
        this->Loop<Traversal, SumIntensityIntegrator<Evaluator>>(x0, x1, y0, y1, target, scratch);
        break;
      case ProjectionMode::BackToFront:
      case ProjectionMode::FrontToBack:
        this->Loop<Traversal, CompositeIntegrator<Evaluator>>(x0, x1, y0, y1, target, scratch);
        break;
    }
  }

  template <class Traversal, class Integrator>
  void Loop(int x0, int x1, int y0, int y1, const RenderTarget& target, RayScratch& scratch) const
  {
    const BlockLayout* layout = this->Skip ? &this->Skip->GetLayout() : nullptr;
    const int nc = this->Settings.Channels;
    RayContext context;
    context.Settings = &this->Settings;
    context.Skip = this->Skip;
    context.Geometry = &this->Geometry;
    context.Composite = &this->Composite;
    context.Record = &scratch.Record;
    context.Hanning = this->Hanning;
    context.Window = &scratch.Window;
    context.Bricks = &scratch.Bricks;
    const bool composite = this->Settings.Mode == ProjectionMode::BackToFront ||
      this->Settings.Mode == ProjectionMode::FrontToBack;
    for (int j = y0; j < y1; ++j)
    {
      for (int i = x0; i < x1; ++i)
      {
        PixelValue pixel;
        IndexRay ray;
        if (this->PixelRay(i, j, context.Origin, context.Direction, ray))
        {
          context.Length = ray.T1 - ray.T0;
          Traversal traversal;
          this->SetupTraversal(traversal, ray, context);
          Integrator integrator(context, typename Integrator::EvaluatorType(this->View, context));
          traversal.Walk(integrator, layout);
          integrator.Finish(pixel);
          if (!composite)
          {
            pixel.Alpha = 1.0f;
            MixInto(pixel, nc);
          }
        }
        else
        {
          this->Miss(pixel, composite);
        }
        const std::size_t index = static_cast<std::size_t>(j) * target.Width + i;
        std::copy(pixel.Intensity, pixel.Intensity + nc, target.Intensity + index * nc);
        float* rgba = target.Rgba + 4 * index;
        rgba[0] = pixel.Rgb[0];
        rgba[1] = pixel.Rgb[1];
        rgba[2] = pixel.Rgb[2];
        rgba[3] = pixel.Alpha;
        if (target.Depth)
        {
          target.Depth[index] = pixel.Depth;
        }
      }
    }
  }

  void SetupTraversal(BresenhamTraversal& t, const IndexRay& ray, RayContext& context) const
  {
    t.Setup(ray, this->Geometry.Dims);
    context.NominalLength = t.GetSampleLength();
  }
  void SetupTraversal(ExactTraversal& t, const IndexRay& ray, RayContext& context) const
  {
    t.Setup(ray, this->Geometry.Dims);
    context.NominalLength = t.GetNominalLength();
  }
  void SetupTraversal(UniformTraversal& t, const IndexRay& ray, RayContext& context) const
  {
    t.Setup(ray, this->Settings.SampleDistance, this->Geometry.Dims);
    context.NominalLength = this->Settings.SampleDistance;
  }

  /// RGB of a projection: sum over channels of colour times value.
  void MixInto(PixelValue& pixel, int nc) const
  {
    const Rgb rgb = MixChannels(pixel.Intensity, this->Settings.ChannelColors, nc);
    std::copy(rgb.begin(), rgb.end(), pixel.Rgb);
  }

  /// A ray that misses the volume: nothing for the projections; the light from behind, I0,
  /// for compositing (with opacity 0).
  void Miss(PixelValue& pixel, bool composite) const
  {
    const int nc = this->Settings.Channels;
    const float i0 = composite ? this->Settings.BackgroundIntensity : 0.0f;
    std::fill(pixel.Intensity, pixel.Intensity + nc, i0);
    this->MixInto(pixel, nc);
    pixel.Alpha = composite ? 0.0f : 1.0f;
    pixel.Depth = NoDepth;
  }

  const VolumeView<T>& View;
  const VolumeGeometry& Geometry;
  const RayCamera& Camera;
  const RenderSettings& Settings;
  const SkipGrid* Skip;
  const HanningContext* Hanning;
  CompositeConstants Composite;
};

} // namespace confocal::rendering

#endif
