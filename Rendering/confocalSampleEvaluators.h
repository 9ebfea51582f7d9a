/**
 * @file confocalSampleEvaluators.h
 * @brief Sample evaluation along a ray: the values (and, when shading, the gradient) of a sample.
 *
 * One evaluator per traversal kind and filter path: the voxel's own values (Bresenham, exact
 * traversal), trilinear interpolation, and the paper's neighbourhood filter (eq. 14-16) in its
 * exact path (per-sample sums) and fast path (the pre-filtered volume). An evaluator is made per
 * ray from the volume and the ray's context and answers Values() for every channel and
 * Gradient() for a channel. VTK-free.
 */
#ifndef confocalSampleEvaluators_h
#define confocalSampleEvaluators_h

#include "confocalHanningSampler.h"
#include "confocalRenderSettings.h"
#include "confocalVolumeGeometry.h"
#include "confocalVolumeSampler.h"
#include "confocalVoxelTraversal.h"

#include <vector>

namespace confocal::rendering
{

/// What a ray gives a pixel.
struct PixelValue
{
  float Intensity[MaxChannels];
  float Rgb[3];
  float Alpha = 1.0f;
  float Depth = NoDepth;
  /// Compositing, per channel: the transmittance of the ray and the channel's own light (RGB),
  /// for composing the images of a volume's pieces (confocalPieceCompositing.h).
  float Transmittance[MaxChannels];
  float ChannelRgb[MaxChannels][3];
};

class SkipGrid;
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
  float Background = 0.0f;    ///< the light entering from behind this ray (I0, or 0)
  const CompositeConstants* Composite = nullptr;
  std::vector<float>* Record = nullptr;     ///< back-to-front samples, the thread's buffer
  const HanningContext* Hanning = nullptr;  ///< the neighbourhood filter, when on
  std::vector<double>* Window = nullptr;    ///< the thread's buffer for a ray's Hanning window
  HanningTaps* Taps = nullptr;              ///< and for its taps
  FilteredBrickWorkspace* Bricks = nullptr; ///< the thread's workspace for the fast path's bricks
};

/// One thread's buffers, reused from ray to ray.
struct RayScratch
{
  std::vector<float> Record;     ///< back-to-front samples
  std::vector<double> Window;    ///< a ray's Hanning window (central projection)
  HanningTaps Taps;              ///< its taps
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
 * neighbours (those of non-zero weight: HanningTaps), with the window of the ray's direction
 * (shared in parallel projection, built per ray in central projection). Along the axes
 * HanningContext::Axes the filtered field is read at the ray's point (RayPoints): the blend of the
 * cell's filtered corners (two for one axis). The reference: clear rather than fast.
 */
template <typename T>
class HanningExactVoxelEvaluator
{
public:
  using Sample = VoxelSample;
  HanningExactVoxelEvaluator(const VolumeView<T>& view, const RayContext& ray)
    : View(view)
    , Points(*ray.Geometry, ray.Origin, ray.Direction, ray.Hanning->Axes)
    , Axes(ray.Hanning->Axes)
    , Axis(Points.SingleAxis())
    , Taps(ray.Hanning->Taps(ray.Direction, *ray.Window, *ray.Taps))
  {
  }
  void Values(const VoxelSample& s, float* values)
  {
    if (!this->Axes)
    {
      HanningVoxelValues(this->View, this->Taps, s.Index, values);
      return;
    }
    this->Cell = this->Points.Cell(s.Index);
    if (this->Axis >= 0)
    {
      HanningAxisValues(this->View, this->Taps, this->Cell, this->Axis, values);
      return;
    }
    HanningTrilinearValues(this->View, this->Taps, this->Cell, values);
  }
  /// Call after Values() for the same sample.
  Vec3 Gradient(const VoxelSample& s, int c) const
  {
    if (!this->Axes)
    {
      return HanningVoxelGradient(this->View, this->Taps, s.Index, c);
    }
    if (this->Axis >= 0)
    {
      return HanningAxisGradient(this->View, this->Taps, this->Cell, this->Axis, c);
    }
    return HanningTrilinearGradient(this->View, this->Taps, this->Cell, c);
  }
  static Vec3 IndexPoint(const VoxelSample& s) { return Vec3(s.Index[0], s.Index[1], s.Index[2]); }

private:
  const VolumeView<T>& View;
  RayPoints Points;
  unsigned Axes;
  int Axis;
  const HanningTaps& Taps;
  TrilinearCell Cell;
};

/// The exact path at trilinear samples: the blend of the cell's eight filtered corners.
template <typename T>
class HanningExactTrilinearEvaluator
{
public:
  using Sample = PointSample;
  HanningExactTrilinearEvaluator(const VolumeView<T>& view, const RayContext& ray)
    : View(view)
    , Taps(ray.Hanning->Taps(ray.Direction, *ray.Window, *ray.Taps))
  {
  }
  void Values(const PointSample& s, float* values)
  {
    HanningTrilinearValues(this->View, this->Taps, s.Cell, values);
  }
  Vec3 Gradient(const PointSample& s, int c) const
  {
    return HanningTrilinearGradient(this->View, this->Taps, s.Cell, c);
  }
  static Vec3 IndexPoint(const PointSample& s) { return Vec3(s.Position); }

private:
  const VolumeView<T>& View;
  const HanningTaps& Taps;
};

/// The fast path at voxel samples: the pre-filtered volume (FilteredVolume), read as the exact
/// path reads the filtered field (at the voxel, or at the ray's point along HanningContext::Axes).
template <typename T>
class HanningFastVoxelEvaluator
{
public:
  using Sample = VoxelSample;
  HanningFastVoxelEvaluator(const VolumeView<T>& view, const RayContext& ray)
    : Points(*ray.Geometry, ray.Origin, ray.Direction, ray.Hanning->Axes)
    , Axes(ray.Hanning->Axes)
    , Axis(Points.SingleAxis())
    , Reader(view, *ray.Hanning, ray.Direction, ray.Window, ray.Taps, ray.Bricks)
    , Refine(ray.Hanning->RefineShare > 0.0f)
  {
  }
  void Values(const VoxelSample& s, float* values)
  {
    if (!this->Axes)
    {
      this->Reader.Values(s.Index, values);
      if (this->Refine && this->Reader.NearThreshold(values, s.Distance))
      {
        this->Reader.ExactValues(s.Index, values);
      }
      return;
    }
    if (this->Axis >= 0)
    {
      this->Points.AxisCell(s.Index, this->Axis, this->Cell);
      this->Reader.AxisValues(this->Cell, this->Axis, values);
      if (this->Refine && this->Reader.NearThreshold(values, s.Distance))
      {
        this->Reader.ExactAxisValues(this->Cell, this->Axis, values);
      }
      return;
    }
    this->Cell = this->Points.Cell(s.Index);
    this->Reader.TrilinearValues(this->Cell, values);
    if (this->Refine && this->Reader.NearThreshold(values, s.Distance))
    {
      this->Reader.ExactTrilinearValues(this->Cell, values);
    }
  }
  /// Call after Values() for the same sample.
  Vec3 Gradient(const VoxelSample& s, int c) const
  {
    if (!this->Axes)
    {
      return this->Reader.Gradient(s.Index, c);
    }
    if (this->Axis >= 0)
    {
      return this->Reader.AxisGradient(this->Cell, this->Axis, c);
    }
    return this->Reader.TrilinearGradient(this->Cell, c);
  }
  /// The exact path's gradient at the sample, for normals near a two-sided flip
  /// (HanningContext::NormalMargin). Call after Gradient() for the same sample.
  Vec3 ExactGradient(const VoxelSample& s, int c) const
  {
    if (!this->Axes)
    {
      return this->Reader.ExactGradient(s.Index, c);
    }
    if (this->Axis >= 0)
    {
      return this->Reader.ExactAxisGradient(this->Cell, this->Axis, c);
    }
    return this->Reader.ExactTrilinearGradient(this->Cell, c);
  }
  /// The estimated direction error bound of the sample's value from the rays' spread near the
  /// eye (FastHanningReader::Bound without the tolerance).
  double Bound(const VoxelSample& s) const { return this->Reader.Bound(s.Distance, false); }
  static Vec3 IndexPoint(const VoxelSample& s) { return Vec3(s.Index[0], s.Index[1], s.Index[2]); }

private:
  RayPoints Points;
  unsigned Axes;
  int Axis;
  mutable FastHanningReader<T> Reader; // builds the ray's window on first need
  bool Refine;                         // near the threshold, the exact path's values
  TrilinearCell Cell;
};

/// The fast path at trilinear samples: trilinear interpolation of the pre-filtered volume.
template <typename T>
class HanningFastTrilinearEvaluator
{
public:
  using Sample = PointSample;
  HanningFastTrilinearEvaluator(const VolumeView<T>& view, const RayContext& ray)
    : Reader(view, *ray.Hanning, ray.Direction, ray.Window, ray.Taps, ray.Bricks)
    , Refine(ray.Hanning->RefineShare > 0.0f)
  {
  }
  void Values(const PointSample& s, float* values)
  {
    this->Reader.TrilinearValues(s.Cell, values);
    if (this->Refine && this->Reader.NearThreshold(values, s.Distance))
    {
      this->Reader.ExactTrilinearValues(s.Cell, values);
    }
  }
  Vec3 Gradient(const PointSample& s, int c) const
  {
    return this->Reader.TrilinearGradient(s.Cell, c);
  }
  /// As HanningFastVoxelEvaluator's.
  Vec3 ExactGradient(const PointSample& s, int c) const
  {
    return this->Reader.ExactTrilinearGradient(s.Cell, c);
  }
  double Bound(const PointSample& s) const { return this->Reader.Bound(s.Distance, false); }
  static Vec3 IndexPoint(const PointSample& s) { return Vec3(s.Position); }

private:
  mutable FastHanningReader<T> Reader;
  bool Refine; // near the threshold, the exact path's values
};

} // namespace confocal::rendering

#endif
