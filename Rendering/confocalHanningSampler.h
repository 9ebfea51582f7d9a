/**
 * @file confocalHanningSampler.h
 * @brief Sample evaluation with the paper's neighbourhood filter (§3.2, eq. 14-16): the exact
 * path, summing the (2n+1)^3 neighbours of every sample (those of non-zero weight: HanningTaps),
 * and the fast path, reading the pre-filtered volume (confocalFilteredVolume.h).
 *
 * The neighbourhood of a voxel sample P (Bresenham, exact walk) is the (2n+1)^3 voxels around
 * P; each neighbour V is weighted by the Hanning window of its distance from the line through P
 * parallel to the ray (eq. 14-15, physical or voxel units: filters::HanningMetric; the ray's own
 * direction, so it changes from ray to ray in central projection); the sample's value is the
 * weighted mean of the neighbours' normalised values and its gradient the weighted mean of their
 * eq. 13 gradients (eq. 16). The neighbourhood is clipped at the volume's faces (neighbours outside
 * are left out, the weights renormalised). A trilinear sample blends the eight filtered corner
 * values (and corner gradients) of its cell with the weights of
 * confocal::rendering::TrilinearValues (TrilinearGradient): the filter commutes with the
 * interpolation, which is what lets the fast path pre-filter the volume and interpolate it. A zero
 * weight sum (r = 0) gives the unfiltered sample. VTK-free.
 */
#ifndef confocalHanningSampler_h
#define confocalHanningSampler_h

#include "confocalFilteredVolume.h"
#include "confocalHanningFilter.h"
#include "confocalHanningSums.h"
#include "confocalVec3.h"
#include "confocalVolumeSampler.h"

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <vector>

namespace confocal::rendering
{

/**
 * The non-zero weights of a window, in the order the exact path sums the neighbours (k, then j,
 * then i ascending), and their extent. A line's window is mostly zeros (the rays of fig18 weight
 * a few dozen of the 343 neighbours of n = 3): the sums visit only these taps, in the same
 * order, so they have the bits of sums over the whole window that skip the zeros; and a voxel
 * whose taps are all inside the volume is summed without testing the faces.
 */
struct HanningTaps
{
  struct Tap
  {
    int Offset[3];
    std::ptrdiff_t Element; ///< the offset in the volume's elements (Inc)
    double Weight;
  };
  std::vector<Tap> Taps;
  HanningValueWeights Weights;                     ///< the taps' weights, for the lanes' sums
  int Low[3] = { 0, 0, 0 }, High[3] = { 0, 0, 0 }; ///< the offsets' range per axis
  std::ptrdiff_t Inc[3] = { 0, 0, 0 };             ///< the element strides of the volume
  double WeightSum = 0.0;                          ///< of the taps, in their order

  /// The taps of the window w of size n (HanningWindowIndex order) in a volume of element
  /// strides `inc` (VolumeView::Inc).
  void Build(int n, const double* w, const std::ptrdiff_t inc[3])
  {
    std::copy(inc, inc + 3, this->Inc);
    this->Taps.clear();
    this->Weights.Clear();
    this->DerivativeWeights.Clear();
    this->HasDerivative = false;
    this->WeightSum = 0.0;
    std::fill(this->Low, this->Low + 3, 0);
    std::fill(this->High, this->High + 3, 0);
    for (int k = -n; k <= n; ++k)
    {
      for (int j = -n; j <= n; ++j)
      {
        for (int i = -n; i <= n; ++i)
        {
          const double c = w[filters::HanningWindowIndex(n, i, j, k)];
          if (c == 0.0)
          {
            continue;
          }
          const Tap tap = { { i, j, k }, i * inc[0] + j * inc[1] + k * inc[2], c };
          this->Taps.push_back(tap);
          this->Weights.Add(tap.Element, &c);
          this->WeightSum += c;
          for (int a = 0; a < 3; ++a)
          {
            this->Low[a] = std::min(this->Low[a], tap.Offset[a]);
            this->High[a] = std::max(this->High[a], tap.Offset[a]);
          }
        }
      }
    }
    this->Weights.Pad();
  }
  /// Eq. 13's central differences folded into the window (HanningDerivative), over its support
  /// grown by one voxel in k, j, i order; built on first use, so taps that threads share build
  /// it before.
  const HanningDerivative& Derivative() const
  {
    if (!this->HasDerivative)
    {
      this->BuildDerivative();
    }
    return this->DerivativeWeights;
  }
  /// Whether every tap of voxel P is inside a volume of `dims` voxels, and their neighbours
  /// up to `margin` voxels away along each axis (1: eq. 13's central differences).
  bool Inside(const int dims[3], const int P[3], int margin = 0) const
  {
    for (int a = 0; a < 3; ++a)
    {
      if (P[a] + this->Low[a] < margin || P[a] + this->High[a] + margin >= dims[a])
      {
        return false;
      }
    }
    return true;
  }

private:
  void BuildDerivative() const
  {
    // The weights on a dense grid with a zero border, then their differences around each
    // offset of the grown support.
    int size[3], grid[3];
    for (int a = 0; a < 3; ++a)
    {
      size[a] = this->High[a] - this->Low[a] + 5; // the support, grown by 1, and a zero border
      grid[a] = this->Low[a] - 2;                 // the offset of the grid's first voxel
    }
    std::vector<double>& w = this->DerivativeGrid; // (kept: a thread builds one per ray)
    w.assign(static_cast<std::size_t>(size[0] * size[1] * size[2]), 0.0);
    const auto at = [&](int i, int j, int k)
    { return ((k - grid[2]) * size[1] + (j - grid[1])) * size[0] + (i - grid[0]); };
    for (const Tap& tap : this->Taps)
    {
      w[static_cast<std::size_t>(at(tap.Offset[0], tap.Offset[1], tap.Offset[2]))] = tap.Weight;
    }
    this->DerivativeWeights.Clear();
    if (!this->Taps.empty())
    {
      const int step[3] = { 1, size[0], size[0] * size[1] };
      for (int k = this->Low[2] - 1; k <= this->High[2] + 1; ++k)
      {
        for (int j = this->Low[1] - 1; j <= this->High[1] + 1; ++j)
        {
          for (int i = this->Low[0] - 1; i <= this->High[0] + 1; ++i)
          {
            const int o = at(i, j, k);
            double d[3];
            bool zero = true;
            for (int a = 0; a < 3; ++a)
            {
              d[a] = (w[static_cast<std::size_t>(o - step[a])] -
                       w[static_cast<std::size_t>(o + step[a])]) /
                2;
              zero = zero && d[a] == 0.0;
            }
            if (!zero)
            {
              this->DerivativeWeights.Add(
                i * this->Inc[0] + j * this->Inc[1] + k * this->Inc[2], d);
            }
          }
        }
      }
      this->DerivativeWeights.Pad();
    }
    this->HasDerivative = true;
  }

  mutable HanningDerivative DerivativeWeights;
  mutable std::vector<double> DerivativeGrid;
  mutable bool HasDerivative = false;
};

/// FastHanningReader::Bound: HanningDirectionErrorBound per radian of the rays' spread, as
/// measured for n = 3 at the default tolerance (2.6e-2 at 0.5 degrees on euplotes-2x27; less
/// for smaller n).
constexpr double HanningBoundPerRadian = 3.0;
/// HanningContext::RefineShare of the fast path in central projection: the share of a value's
/// direction error bound (a worst case, FastHanningReader::Bound) within which it is taken as
/// near the threshold. The measured errors stay 80-840 times below the bound far from the eye
/// (fig18: at most 8e-4 where the bound is 0.1-1), nearer it next to the eye on noisy data,
/// where the rays through a voxel spread widely (1/16: fig18 as accurate, a small stack's
/// frame in ParaView 0.51 s instead of 0.40 s; docs/hanning.md).
constexpr float HanningRefineShare = 1.0f / 64.0f;
/// HanningContext::NormalShare and NormalMargin: a normal is refined where |N . V| is below
/// the part of its bound that grows towards the eye times NormalShare, at most NormalMargin
/// (within 3 degrees of the silhouette), where the fast normals' errors can turn N round
/// (fig18: 0.78 -> 0.32 % RMS; 0.28 % with a share of 0.5, which made a small stack's frame
/// in ParaView 1.3 times slower).
constexpr double HanningNormalShare = 0.1;
constexpr double HanningNormalMargin = 0.05;
/// HanningContext::NormalInfluence (in the value range) and NormalNearBound: fig18 and an orbit
/// through the cell within 0.06 % RMS of exact and faster than with exact normals within 8
/// voxel diagonals of the eye, which erred 0.64 % RMS where a bright surface lay just beyond
/// them. Without the near zone a small stack in ParaView's view (the eye 55-75 voxel diagonals
/// away, where the fast normals are accurate) refined most of its normals (a frame 1.69 s
/// instead of 0.40 s), and the ranks of a distributed volume, which do not know the
/// transmittance in front of them, refined other normals than one rank (docs/hanning.md, "The
/// eye inside: measured").
constexpr double HanningNormalInfluence = 1.0 / 1024.0;
constexpr double HanningNormalNearBound = 0.1;

/// What the filtered evaluators of one rendering share.
struct HanningContext
{
  int N = 0;
  double Radius = 0.0;           ///< r_max, in the units of Metric
  filters::HanningMetric Metric; ///< where eq. 14 measures distances (physical or voxel units)
  std::ptrdiff_t Inc[3] = { 0, 0, 0 }; ///< the volume's element strides (VolumeView::Inc)
  /// Voxel samples read the filtered field at the ray's point along these axes (bit per axis;
  /// RayPoints), not at the voxel's centre. 0: at the centre.
  unsigned Axes = 0;
  /// Parallel projection: the taps of the view direction's window, shared by every ray (else
  /// null).
  const HanningTaps* SharedTaps = nullptr;
  /// The fast path's pre-filtered volume (null for the exact path), its bricks computed as the
  /// rays need them.
  FilteredVolume* Fast = nullptr;
  /// Central projection, the fast path, a picture that classifies samples by a threshold (FIP,
  /// the transparency model): a sample with a filtered channel nearer RefineThreshold than
  /// RefineShare times its direction error bound (FastHanningReader::Bound) is
  /// evaluated exactly (the ray's own window). The bricks' direction errors then do not move
  /// samples across the threshold, which would change a pixel by a whole sample's light. 0:
  /// never.
  float RefineShare = 0.0f;
  float RefineThreshold = 0.0f;
  /// Central projection, the fast path, shading with two-sided lighting: a normal with |N . V|
  /// below its bound times NormalShare, at most NormalMargin, is computed from the
  /// exact path's gradient. Two-sided lighting turns N towards the eye, so a small error there
  /// can turn it round and, with a light away from the eye, change the sample's light by a
  /// whole diffuse term. 0: never.
  double NormalShare = 0.0;
  double NormalMargin = 0.0;
  /// Central projection, the fast path, shading: near the eye (where the bound of the values'
  /// direction error, FastHanningReader::Bound without the tolerance, is at least
  /// NormalNearBound: within about 30 reaches), a normal is computed from the exact path's
  /// gradient where its sample's influence on the pixel (the transmittance in front of it times
  /// its emission or opacity, CompositeIntegrator::Influence) times that bound exceeds
  /// NormalInfluence: a fast normal errs with the spread of the rays through its brick, and a
  /// wrong normal moves the pixel by the sample's influence times the change of its light. Next
  /// to the eye (bound 1) that is every sample that can move the pixel by more than
  /// NormalInfluence. 0: never.
  double NormalInfluence = 0.0;
  double NormalNearBound = 1.0;

  /// The taps of a ray of world direction `direction`: the shared ones, or built in `taps`
  /// (its window in `window`).
  const HanningTaps& Taps(
    const Vec3& direction, std::vector<double>& window, HanningTaps& taps) const
  {
    if (this->SharedTaps)
    {
      return *this->SharedTaps;
    }
    const int side = 2 * this->N + 1;
    window.resize(static_cast<std::size_t>(side * side * side));
    filters::HanningWindow(this->N, this->Radius, this->Metric, direction.V, window.data());
    taps.Build(this->N, window.data(), this->Inc);
    return taps;
  }
};

/// Clamp to [0, 1] as ValueScale does (a filtered value is a mean of values in [0, 1]; this only
/// removes rounding).
inline float UnitClamp(float v)
{
  v = v > 0.0f ? v : 0.0f;
  return v < 1.0f ? v : 1.0f;
}

/// Eq. 14-16 at voxel P with the window's taps: the weighted means of every channel's
/// normalised values over the neighbours inside the volume (sums in double); the voxel's own
/// values when the weights sum to zero.
template <typename T>
void HanningVoxelValues(
  const VolumeView<T>& view, const HanningTaps& taps, const int P[3], float* values)
{
  assert(std::equal(view.Inc, view.Inc + 3, taps.Inc));
  double sum[MaxChannels] = {};
  double weights = 0.0;
  const std::ptrdiff_t centre = view.Offset(P[0], P[1], P[2]);
  if (taps.Inside(view.Dims, P) && taps.WeightSum > 0.0)
  {
    // Every tap inside: the lanes' sums, channel by channel.
    for (int ch = 0; ch < view.Channels; ++ch)
    {
      values[ch] = UnitClamp(static_cast<float>(
        HanningWeightedSum(taps.Weights, view, centre + ch, ch) / taps.WeightSum));
    }
    return;
  }
  for (const HanningTaps::Tap& tap : taps.Taps)
  {
    const int x = P[0] + tap.Offset[0], y = P[1] + tap.Offset[1], z = P[2] + tap.Offset[2];
    if (x < 0 || x >= view.Dims[0] || y < 0 || y >= view.Dims[1] || z < 0 || z >= view.Dims[2])
    {
      continue;
    }
    const double c = tap.Weight;
    weights += c;
    const std::ptrdiff_t at = centre + tap.Element;
    for (int ch = 0; ch < view.Channels; ++ch)
    {
      sum[ch] += c * static_cast<double>(view.Normalised(at + ch, ch));
    }
  }
  if (!(weights > 0.0))
  {
    VoxelValues(view, P, values);
    return;
  }
  for (int ch = 0; ch < view.Channels; ++ch)
  {
    values[ch] = UnitClamp(static_cast<float>(sum[ch] / weights));
  }
}

/// Eq. 16's normal before normalisation: the weighted mean of the neighbours' eq. 13 gradients
/// (VoxelGradient, value per index step) of channel c; the voxel's own gradient for zero weights.
template <typename T>
Vec3 HanningVoxelGradient(const VolumeView<T>& view, const HanningTaps& taps, const int P[3], int c)
{
  Vec3 sum;
  double weights = 0.0;
  if (taps.Inside(view.Dims, P, 1))
  {
    // Every tap's neighbours are inside: the central differences folded into the window, one
    // read per voxel of its support (six per tap were 41 % of fig18's time).
    assert(std::equal(view.Inc, view.Inc + 3, taps.Inc));
    sum = HanningDerivativeSum(taps.Derivative(), view, view.Offset(P[0], P[1], P[2]) + c, c);
    weights = taps.WeightSum;
  }
  else
  {
    const bool inside = taps.Inside(view.Dims, P);
    for (const HanningTaps::Tap& tap : taps.Taps)
    {
      const int x = P[0] + tap.Offset[0], y = P[1] + tap.Offset[1], z = P[2] + tap.Offset[2];
      if (!inside &&
        (x < 0 || x >= view.Dims[0] || y < 0 || y >= view.Dims[1] || z < 0 || z >= view.Dims[2]))
      {
        continue;
      }
      weights += tap.Weight;
      sum += tap.Weight * VoxelGradient(view, x, y, z, c);
    }
  }
  if (!(weights > 0.0))
  {
    return VoxelGradient(view, P[0], P[1], P[2], c);
  }
  return sum * (1.0 / weights);
}

/**
 * Where a voxel sample reads the filtered field when the filter interpolates
 * (HanningSettings::Interpolate): at the point of the ray nearest to the centre of the visited
 * voxel P (index space), along the interpolated axes (HanningContext::Axes: those coarser than
 * the finest, the slices of a confocal stack); along the others at P. The result is the cell
 * of a trilinear sample, degenerate (I1 = I0, W = 0) along the axes not interpolated. Some point
 * of the ray lies in P, so the nearest one is within half a voxel diagonal of P's centre: the
 * cell's corners are P and its neighbours, within one voxel diagonal of the ray.
 */
class RayPoints
{
public:
  /// The ray of world origin o and direction d in the volume of `geometry`.
  RayPoints(const VolumeGeometry& geometry, const Vec3& o, const Vec3& d, unsigned axes)
    : Dims(geometry.Dims)
    , Axes(axes)
    , Origin(geometry.PointToIndex(o))
    , Direction(geometry.VectorToIndex(d))
  {
    const double d2 = Dot(this->Direction, this->Direction);
    this->InverseSquare = d2 > 0.0 ? 1.0 / d2 : 0.0;
  }
  TrilinearCell Cell(const int P[3]) const
  {
    const Vec3 offset = Vec3(P[0], P[1], P[2]) - this->Origin;
    const double t = Dot(offset, this->Direction) * this->InverseSquare;
    TrilinearCell cell;
    for (int a = 0; a < 3; ++a)
    {
      if (this->Axes >> a & 1u)
      {
        const double x = std::min(std::max(this->Origin[a] + t * this->Direction[a], 0.0),
          static_cast<double>(this->Dims[a] - 1));
        cell.I0[a] = std::min(static_cast<int>(x), this->Dims[a] - 1);
        cell.I1[a] = std::min(cell.I0[a] + 1, this->Dims[a] - 1);
        cell.W[a] = static_cast<float>(x - cell.I0[a]);
      }
      else
      {
        cell.I0[a] = cell.I1[a] = P[a];
        cell.W[a] = 0.0f;
      }
    }
    return cell;
  }
  /// Cell() when a is the one interpolated axis (SingleAxis()), with the same arithmetic: small
  /// enough to be inlined in the voxel loop (Cell() was not, and took 8 % of the fast path's
  /// read at the ray's point). Written in place: a cell returned and copied was read back as
  /// vectors from its scalar stores, which the processor cannot forward.
  void AxisCell(const int P[3], int a, TrilinearCell& cell) const
  {
    const Vec3 offset = Vec3(P[0], P[1], P[2]) - this->Origin;
    const double t = Dot(offset, this->Direction) * this->InverseSquare;
    for (int b = 0; b < 3; ++b)
    {
      cell.I0[b] = cell.I1[b] = P[b];
      cell.W[b] = 0.0f;
    }
    const double x = std::min(std::max(this->Origin[a] + t * this->Direction[a], 0.0),
      static_cast<double>(this->Dims[a] - 1));
    cell.I0[a] = std::min(static_cast<int>(x), this->Dims[a] - 1);
    cell.I1[a] = std::min(cell.I0[a] + 1, this->Dims[a] - 1);
    cell.W[a] = static_cast<float>(x - cell.I0[a]);
  }
  /// The one interpolated axis, or -1 when there are none or several.
  int SingleAxis() const
  {
    return this->Axes == 1u ? 0 : this->Axes == 2u ? 1 : this->Axes == 4u ? 2 : -1;
  }

private:
  const int* Dims;
  unsigned Axes;
  Vec3 Origin, Direction; ///< index space
  double InverseSquare = 0.0;
};

/// The axes along which voxel samples interpolate: those whose voxel step is longer (world) than
/// the shortest one's (none for an isotropic volume).
inline unsigned CoarseAxes(const VolumeGeometry& geometry)
{
  double length[3], shortest = HUGE_VAL;
  for (int a = 0; a < 3; ++a)
  {
    length[a] = Norm(
      Vec3(geometry.IndexToWorld[0][a], geometry.IndexToWorld[1][a], geometry.IndexToWorld[2][a]));
    shortest = std::min(shortest, length[a]);
  }
  unsigned axes = 0;
  for (int a = 0; a < 3; ++a)
  {
    if (length[a] > shortest * (1.0 + 1e-9) && geometry.Dims[a] > 1)
    {
      axes |= 1u << a;
    }
  }
  return axes;
}

/// Trilinear blend of eight corner values v[x + 2 y + 4 z] in the order of TrilinearValues.
inline float TrilinearBlend(const float v[8], const float w[3])
{
  const float v00 = v[0] + w[0] * (v[1] - v[0]), v10 = v[2] + w[0] * (v[3] - v[2]);
  const float v01 = v[4] + w[0] * (v[5] - v[4]), v11 = v[6] + w[0] * (v[7] - v[6]);
  const float v0 = v00 + w[1] * (v10 - v00), v1 = v01 + w[1] * (v11 - v01);
  return v0 + w[2] * (v1 - v0);
}

/// The corner (x, y, z bits of `corner`) of a cell.
inline void CellCorner(const TrilinearCell& cell, int corner, int ijk[3])
{
  for (int a = 0; a < 3; ++a)
  {
    ijk[a] = (corner >> a & 1) ? cell.I1[a] : cell.I0[a];
  }
}

/// The weight of a corner in TrilinearGradient's blend.
inline float CornerWeight(const TrilinearCell& cell, int corner)
{
  float weight = 1.0f;
  for (int a = 0; a < 3; ++a)
  {
    weight *= (corner >> a & 1) ? cell.W[a] : 1.0f - cell.W[a];
  }
  return weight;
}

/// The exact path at a trilinear sample: the blend of the eight filtered corner values.
template <typename T>
void HanningTrilinearValues(
  const VolumeView<T>& view, const HanningTaps& taps, const TrilinearCell& cell, float* values)
{
  float corners[8][MaxChannels];
  for (int corner = 0; corner < 8; ++corner)
  {
    int ijk[3];
    CellCorner(cell, corner, ijk);
    HanningVoxelValues(view, taps, ijk, corners[corner]);
  }
  for (int c = 0; c < view.Channels; ++c)
  {
    const float v[8] = { corners[0][c], corners[1][c], corners[2][c], corners[3][c], corners[4][c],
      corners[5][c], corners[6][c], corners[7][c] };
    values[c] = UnitClamp(TrilinearBlend(v, cell.W));
  }
}

/// The exact path's gradient at a trilinear sample: the blend of the filtered corner gradients.
template <typename T>
Vec3 HanningTrilinearGradient(
  const VolumeView<T>& view, const HanningTaps& taps, const TrilinearCell& cell, int c)
{
  Vec3 g;
  for (int corner = 0; corner < 8; ++corner)
  {
    const float weight = CornerWeight(cell, corner);
    if (weight == 0.0f)
    {
      continue;
    }
    int ijk[3];
    CellCorner(cell, corner, ijk);
    g += static_cast<double>(weight) * HanningVoxelGradient(view, taps, ijk, c);
  }
  return g;
}

/// The corner of a cell along its one interpolated axis a: I0, or I0 with I1[a].
inline void AxisCorner(const TrilinearCell& cell, int a, int high, int ijk[3])
{
  ijk[0] = cell.I0[0];
  ijk[1] = cell.I0[1];
  ijk[2] = cell.I0[2];
  ijk[a] = high ? cell.I1[a] : cell.I0[a];
}

/// The exact path at a cell interpolated along one axis a only (the others degenerate): the
/// blend of its two filtered corners, the same arithmetic (and bits) as HanningTrilinearValues.
template <typename T>
void HanningAxisValues(const VolumeView<T>& view, const HanningTaps& taps,
  const TrilinearCell& cell, int a, float* values)
{
  float v0[MaxChannels], v1[MaxChannels];
  int ijk[3];
  AxisCorner(cell, a, 0, ijk);
  HanningVoxelValues(view, taps, ijk, v0);
  AxisCorner(cell, a, 1, ijk);
  HanningVoxelValues(view, taps, ijk, v1);
  for (int c = 0; c < view.Channels; ++c)
  {
    values[c] = UnitClamp(v0[c] + cell.W[a] * (v1[c] - v0[c]));
  }
}

/// The gradient at such a cell, as HanningTrilinearGradient.
template <typename T>
Vec3 HanningAxisGradient(
  const VolumeView<T>& view, const HanningTaps& taps, const TrilinearCell& cell, int a, int c)
{
  Vec3 g;
  for (int high = 0; high < 2; ++high)
  {
    const float weight = CornerWeight(cell, high << a);
    if (weight != 0.0f)
    {
      int ijk[3];
      AxisCorner(cell, a, high, ijk);
      g += static_cast<double>(weight) * HanningVoxelGradient(view, taps, ijk, c);
    }
  }
  return g;
}

/**
 * The fast path's reads of the pre-filtered volume, whose bricks are computed on first use
 * (with the thread's workspace). Bricks evaluated exactly (central projection next to the eye)
 * fall back to the exact path with the ray's window, built on first need; channels that are not
 * stored are read unfiltered (the ray caster stores every channel that can contribute: the
 * others contribute nothing either way).
 */
template <typename T>
class FastHanningReader
{
public:
  FastHanningReader(const VolumeView<T>& view, const HanningContext& context, const Vec3& direction,
    std::vector<double>* window, HanningTaps* taps, FilteredBrickWorkspace* workspace)
    : View(view)
    , Context(context)
    , Store(*context.Fast)
    , Direction(direction)
    , WindowScratch(window)
    , TapsScratch(taps)
    , Workspace(workspace)
  {
    const std::ptrdiff_t stored = this->Store.GetStoredChannels();
    this->Stride[0] = stored;
    this->Stride[1] = stored * filters::HanningBrick;
    this->Stride[2] = stored * filters::HanningBrick * filters::HanningBrick;
  }

  /// All channels of voxel P.
  void Values(const int P[3], float* values)
  {
    const float* tuple = this->Store.Tuple(P[0], P[1], P[2], this->View, *this->Workspace);
    if (!tuple)
    {
      HanningVoxelValues(this->View, this->Taps(), P, values);
      return;
    }
    if (this->Store.AreAllChannelsStored())
    {
      for (int c = 0; c < this->View.Channels; ++c)
      {
        values[c] = tuple[c];
      }
      return;
    }
    VoxelValues(this->View, P, values);
    for (int c = 0; c < this->View.Channels; ++c)
    {
      const int slot = this->Store.GetSlot(c);
      if (slot >= 0)
      {
        values[c] = tuple[slot];
      }
    }
  }

  /// Stored channel `slot` of voxel (i, j, k).
  float Value(int i, int j, int k, int slot, int c)
  {
    if (const float* tuple = this->Store.Tuple(i, j, k, this->View, *this->Workspace))
    {
      return tuple[slot];
    }
    float values[MaxChannels];
    const int P[3] = { i, j, k };
    HanningVoxelValues(this->View, this->Taps(), P, values);
    return values[c];
  }

  /**
   * An estimate of the direction error bound of a value at `distance` (world) from the eye
   * along the ray (central projection): the rays through a voxel there are within the tolerance
   * plus about Reach / distance of the direction it was filtered with, and
   * HanningDirectionErrorBound grows about HanningBoundPerRadian times that angle (at most 1).
   * It depends on the sample's place alone, not on the bricks or pieces the volume is cut into.
   * Without `tolerance`: the part of the spread that grows towards the eye alone.
   */
  float Bound(double distance, bool tolerance = true) const
  {
    const FilterDirections& d = this->Store.GetDirections();
    const double spread = (tolerance ? d.Tolerance : 0.0) + d.Reach / std::max(distance, d.Reach);
    return static_cast<float>(std::min(1.0, HanningBoundPerRadian * spread));
  }

  ///@{
  /// Refinement near the threshold (HanningContext::RefineShare): whether a stored channel of
  /// the `values` of a sample at `distance` from the eye is that near it, and the exact path's
  /// values of the stored channels at a voxel, an axis cell or a trilinear cell.
  bool NearThreshold(const float* values, double distance) const
  {
    const float margin = this->Bound(distance) * this->Context.RefineShare;
    const float threshold = this->Context.RefineThreshold;
    bool near = false;
    for (int c = 0; c < this->View.Channels; ++c)
    {
      near = near || (this->Store.GetSlot(c) >= 0 && std::abs(values[c] - threshold) <= margin);
    }
    return near;
  }
  void ExactValues(const int P[3], float* values)
  {
    float exact[MaxChannels];
    HanningVoxelValues(this->View, this->Taps(), P, exact);
    this->KeepStored(exact, values);
  }
  void ExactAxisValues(const TrilinearCell& cell, int a, float* values)
  {
    float exact[MaxChannels];
    HanningAxisValues(this->View, this->Taps(), cell, a, exact);
    this->KeepStored(exact, values);
  }
  void ExactTrilinearValues(const TrilinearCell& cell, float* values)
  {
    float exact[MaxChannels];
    HanningTrilinearValues(this->View, this->Taps(), cell, exact);
    this->KeepStored(exact, values);
  }
  ///@}

  ///@{
  /// The exact path's gradient of channel c (refinement of normals near a two-sided flip,
  /// HanningContext::NormalMargin); a channel read unfiltered keeps its unfiltered gradient.
  Vec3 ExactGradient(const int P[3], int c)
  {
    return this->Store.GetSlot(c) < 0 ? VoxelGradient(this->View, P[0], P[1], P[2], c)
                                      : HanningVoxelGradient(this->View, this->Taps(), P, c);
  }
  Vec3 ExactAxisGradient(const TrilinearCell& cell, int a, int c)
  {
    return this->Store.GetSlot(c) < 0 ? confocal::rendering::TrilinearGradient(this->View, cell, c)
                                      : HanningAxisGradient(this->View, this->Taps(), cell, a, c);
  }
  Vec3 ExactTrilinearGradient(const TrilinearCell& cell, int c)
  {
    return this->Store.GetSlot(c) < 0 ? confocal::rendering::TrilinearGradient(this->View, cell, c)
                                      : HanningTrilinearGradient(this->View, this->Taps(), cell, c);
  }
  ///@}

  /// Eq. 16's gradient of channel c at voxel P (value per index step): per axis the central
  /// difference of F, or in the axis' shell the stored filtered component; in an exact brick
  /// the exact path's.
  Vec3 Gradient(const int P[3], int c)
  {
    const int slot = this->Store.GetSlot(c);
    if (slot < 0)
    {
      return VoxelGradient(this->View, P[0], P[1], P[2], c);
    }
    const float* centre = this->Store.Tuple(P[0], P[1], P[2], this->View, *this->Workspace);
    if (!centre)
    {
      // (one filtered gradient, not the filtered values of six neighbours)
      return HanningVoxelGradient(this->View, this->Taps(), P, c);
    }
    const int stored = this->Store.GetStoredChannels();
    Vec3 g;
    for (int a = 0; a < 3; ++a)
    {
      if (this->View.Dims[a] < 2)
      {
        continue;
      }
      if (this->Store.InShell(a, P[a]))
      {
        if (const float* shell =
              this->Store.ShellTuple(a, P[0], P[1], P[2], this->View, *this->Workspace))
        {
          g[a] = static_cast<double>(shell[slot]);
        }
        else
        {
          g[a] = HanningVoxelGradient(this->View, this->Taps(), P, c)[a];
        }
        continue;
      }
      // Neighbours in the same brick are read directly, the others through their brick.
      const int within = P[a] & (filters::HanningBrick - 1);
      const std::ptrdiff_t step = static_cast<std::ptrdiff_t>(a == 0 ? 1
                                      : a == 1                       ? filters::HanningBrick
                                               : filters::HanningBrick * filters::HanningBrick) *
        stored;
      int lo[3] = { P[0], P[1], P[2] }, hi[3] = { P[0], P[1], P[2] };
      --lo[a];
      ++hi[a];
      const float high = within < filters::HanningBrick - 1
        ? centre[step + slot]
        : this->Value(hi[0], hi[1], hi[2], slot, c);
      const float low =
        within > 0 ? centre[slot - step] : this->Value(lo[0], lo[1], lo[2], slot, c);
      g[a] = static_cast<double>((high - low) * 0.5f);
    }
    return g;
  }

  /// All channels at a trilinear sample.
  void TrilinearValues(const TrilinearCell& cell, float* values)
  {
    if (this->Store.AreAllChannelsStored() && this->LoadCell(cell))
    {
      for (int c = 0; c < this->View.Channels; ++c)
      {
        const float* const* q = this->Corner;
        const float v[8] = { q[0][c], q[1][c], q[2][c], q[3][c], q[4][c], q[5][c], q[6][c],
          q[7][c] };
        values[c] = UnitClamp(TrilinearBlend(v, cell.W));
      }
      return;
    }
    this->SlowTrilinearValues(cell, values);
  }

  /// All channels at a cell interpolated along axis a only: the blend of its two corners, the
  /// same arithmetic as TrilinearValues.
  void AxisValues(const TrilinearCell& cell, int a, float* values)
  {
    int ijk[3];
    AxisCorner(cell, a, 0, ijk);
    const float* t0 = this->Store.Tuple(ijk[0], ijk[1], ijk[2], this->View, *this->Workspace);
    AxisCorner(cell, a, 1, ijk);
    const float* t1 = t0 && (cell.I0[a] & 7) < 7 && cell.I1[a] == cell.I0[a] + 1
      ? t0 + this->Stride[a]
      : this->Store.Tuple(ijk[0], ijk[1], ijk[2], this->View, *this->Workspace);
    this->AxisA = a;
    std::copy(cell.I0, cell.I0 + 3, this->AxisQ0);
    this->AxisTuples[0] = t0;
    this->AxisTuples[1] = t1;
    float exact[2][MaxChannels];
    if (!t0 || !t1)
    {
      // An exact brick: the two corners' values through Values(), laid out as stored tuples.
      for (int high = 0; high < 2; ++high)
      {
        float v[MaxChannels];
        AxisCorner(cell, a, high, ijk);
        this->Values(ijk, v);
        for (int c = 0; c < this->View.Channels; ++c)
        {
          const int slot = this->Store.GetSlot(c);
          if (slot >= 0)
          {
            exact[high][slot] = v[c];
          }
        }
      }
      t0 = exact[0];
      t1 = exact[1];
    }
    float raw[MaxChannels];
    if (!this->Store.AreAllChannelsStored())
    {
      confocal::rendering::TrilinearValues(this->View, cell, raw);
    }
    const float w = cell.W[a];
    for (int c = 0; c < this->View.Channels; ++c)
    {
      const int slot = this->Store.GetSlot(c);
      values[c] = slot < 0 ? raw[c] : UnitClamp(t0[slot] + w * (t1[slot] - t0[slot]));
    }
  }

  /// The gradient at such a cell: the blend of its two corners' Gradient(). Call after
  /// AxisValues() for the same cell: away from the shells it reads the corners' neighbours
  /// through the corners' tuples found there (the same arithmetic as the blend below).
  Vec3 AxisGradient(const TrilinearCell& cell, int a, int c)
  {
    const int slot = this->Store.GetSlot(c);
    if (slot < 0)
    {
      return confocal::rendering::TrilinearGradient(this->View, cell, c);
    }
    if (this->AxisTuples[0] && this->AxisTuples[1] && this->AxisA == a &&
      std::equal(cell.I0, cell.I0 + 3, this->AxisQ0) && cell.I1[a] == cell.I0[a] + 1 &&
      !this->TouchesShell(cell))
    {
      Vec3 g;
      const float w = cell.W[a];
      for (int high = 0; high < 2; ++high)
      {
        const float weight = high ? w : 1.0f - w;
        if (weight == 0.0f)
        {
          continue;
        }
        int q[3] = { cell.I0[0], cell.I0[1], cell.I0[2] };
        q[a] = cell.I1[a] * high + cell.I0[a] * (1 - high);
        const float* centre = this->AxisTuples[high];
        Vec3 gc;
        for (int b = 0; b < 3; ++b)
        {
          if (this->View.Dims[b] < 2)
          {
            continue;
          }
          const int within = q[b] & (filters::HanningBrick - 1);
          int lo[3] = { q[0], q[1], q[2] }, hi[3] = { q[0], q[1], q[2] };
          --lo[b];
          ++hi[b];
          const float highValue = within < filters::HanningBrick - 1
            ? centre[this->Stride[b] + slot]
            : this->Value(hi[0], hi[1], hi[2], slot, c);
          const float lowValue =
            within > 0 ? centre[slot - this->Stride[b]] : this->Value(lo[0], lo[1], lo[2], slot, c);
          gc[b] = static_cast<double>((highValue - lowValue) * 0.5f);
        }
        g += static_cast<double>(weight) * gc;
      }
      return g;
    }
    Vec3 g;
    for (int high = 0; high < 2; ++high)
    {
      const float weight = CornerWeight(cell, high << a);
      if (weight != 0.0f)
      {
        int ijk[3];
        AxisCorner(cell, a, high, ijk);
        g += static_cast<double>(weight) * this->Gradient(ijk, c);
      }
    }
    return g;
  }

  /// The gradient at a trilinear sample: the blend of the corners' gradients. Call after
  /// TrilinearValues() for the same cell.
  Vec3 TrilinearGradient(const TrilinearCell& cell, int c)
  {
    const int slot = this->Store.GetSlot(c);
    if (slot < 0)
    {
      return confocal::rendering::TrilinearGradient(this->View, cell, c);
    }
    if (!this->SameCell(cell) && !this->LoadCell(cell))
    {
      return this->SlowTrilinearGradient(cell, c);
    }
    // Every corner's a-component is the central difference of F (Gradient()), unless the cell
    // touches an a-shell: then the slow path reads the stored components.
    bool axes[3];
    for (int a = 0; a < 3; ++a)
    {
      axes[a] = this->View.Dims[a] >= 2;
      if (axes[a] && (this->Store.InShell(a, cell.I0[a]) || this->Store.InShell(a, cell.I1[a])))
      {
        return this->SlowTrilinearGradient(cell, c);
      }
    }
    Vec3 g;
    for (int corner = 0; corner < 8; ++corner)
    {
      const float weight = CornerWeight(cell, corner);
      if (weight == 0.0f)
      {
        continue;
      }
      int ijk[3];
      CellCorner(cell, corner, ijk);
      Vec3 gc;
      for (int a = 0; a < 3; ++a)
      {
        if (!axes[a])
        {
          continue;
        }
        // The neighbours along a: the cell's other corner when it is one, else a read.
        const int bit = 1 << a;
        const bool wide = cell.I1[a] == cell.I0[a] + 1;
        int lo[3] = { ijk[0], ijk[1], ijk[2] }, hi[3] = { ijk[0], ijk[1], ijk[2] };
        --lo[a];
        ++hi[a];
        // (neighbours in the corner's brick at an offset, as Gradient() reads them)
        const float* at = this->Corner[corner];
        const int local = ijk[a] & 7;
        const float* high = wide && !(corner & bit) ? this->Corner[corner | bit]
          : local < 7                               ? at + this->Stride[a]
                                                    : this->Get(hi);
        const float* low = wide && (corner & bit) ? this->Corner[corner & ~bit]
          : local > 0                             ? at - this->Stride[a]
                                                  : this->Get(lo);
        if (!high || !low)
        {
          return this->SlowTrilinearGradient(cell, c);
        }
        gc[a] = static_cast<double>((high[slot] - low[slot]) * 0.5f);
      }
      g += static_cast<double>(weight) * gc;
    }
    return g;
  }

  /// TrilinearValues through Values() and Tuple() corner by corner (any stored channels, exact
  /// bricks): the reference of the fast reads above, the same arithmetic.
  void SlowTrilinearValues(const TrilinearCell& cell, float* values)
  {
    float corners[8][MaxChannels];
    for (int corner = 0; corner < 8; ++corner)
    {
      int ijk[3];
      CellCorner(cell, corner, ijk);
      const float* tuple = this->Store.Tuple(ijk[0], ijk[1], ijk[2], this->View, *this->Workspace);
      if (tuple && this->Store.AreAllChannelsStored())
      {
        for (int c = 0; c < this->View.Channels; ++c)
        {
          corners[corner][c] = tuple[c];
        }
      }
      else
      {
        this->Values(ijk, corners[corner]);
      }
    }
    float raw[MaxChannels];
    if (!this->Store.AreAllChannelsStored())
    {
      confocal::rendering::TrilinearValues(this->View, cell, raw);
    }
    for (int c = 0; c < this->View.Channels; ++c)
    {
      if (this->Store.GetSlot(c) < 0)
      {
        values[c] = raw[c];
        continue;
      }
      const float v[8] = { corners[0][c], corners[1][c], corners[2][c], corners[3][c],
        corners[4][c], corners[5][c], corners[6][c], corners[7][c] };
      values[c] = UnitClamp(TrilinearBlend(v, cell.W));
    }
  }

  /// TrilinearGradient through Gradient() corner by corner (shells, exact bricks).
  Vec3 SlowTrilinearGradient(const TrilinearCell& cell, int c)
  {
    if (this->Store.GetSlot(c) < 0)
    {
      return confocal::rendering::TrilinearGradient(this->View, cell, c);
    }
    Vec3 g;
    for (int corner = 0; corner < 8; ++corner)
    {
      const float weight = CornerWeight(cell, corner);
      if (weight == 0.0f)
      {
        continue;
      }
      int ijk[3];
      CellCorner(cell, corner, ijk);
      g += static_cast<double>(weight) * this->Gradient(ijk, c);
    }
    return g;
  }

private:
  /// Reads the stored channels of the cell's corners (Corner) through the at most 2 x 2 x 2
  /// bricks that the cell and its neighbours along the axes span; false when one of the corners'
  /// bricks is evaluated exactly.
  bool LoadCell(const TrilinearCell& cell)
  {
    this->Loaded = false;
    this->Fetched = 0;
    for (int a = 0; a < 3; ++a)
    {
      this->B0[a] = std::max(cell.I0[a] - 1, 0) >> 3;
      this->I0[a] = cell.I0[a];
      this->I1[a] = cell.I1[a];
    }
    this->Corner[0] = this->Get(cell.I0);
    if (!this->Corner[0])
    {
      return false;
    }
    for (int corner = 1; corner < 8; ++corner)
    {
      int ijk[3];
      CellCorner(cell, corner, ijk);
      // In corner 0's brick: an offset from it; else through its own brick.
      const float* q = this->Corner[0];
      for (int a = 0; a < 3 && q; ++a)
      {
        if (ijk[a] != cell.I0[a])
        {
          q = (cell.I0[a] & 7) < 7 ? q + this->Stride[a] : nullptr;
        }
      }
      this->Corner[corner] = q ? q : this->Get(ijk);
      if (!this->Corner[corner])
      {
        return false;
      }
    }
    this->Loaded = true;
    return true;
  }
  /// Whether a corner of the cell is in the shell of an axis (of at least 2 voxels).
  bool TouchesShell(const TrilinearCell& cell) const
  {
    for (int b = 0; b < 3; ++b)
    {
      if (this->View.Dims[b] >= 2 &&
        (this->Store.InShell(b, cell.I0[b]) || this->Store.InShell(b, cell.I1[b])))
      {
        return true;
      }
    }
    return false;
  }
  bool SameCell(const TrilinearCell& cell) const
  {
    return this->Loaded && std::equal(cell.I0, cell.I0 + 3, this->I0) &&
      std::equal(cell.I1, cell.I1 + 3, this->I1);
  }
  /// The stored channels of voxel ijk of the loaded cell's neighbourhood (null: exact brick).
  const float* Get(const int ijk[3])
  {
    const int slot = ((ijk[0] >> 3) - this->B0[0]) | ((ijk[1] >> 3) - this->B0[1]) << 1 |
      ((ijk[2] >> 3) - this->B0[2]) << 2;
    if (!(this->Fetched >> slot & 1))
    {
      this->Bricks[slot] =
        this->Store.Brick(this->Store.BlockOfBrick(ijk[0] >> 3, ijk[1] >> 3, ijk[2] >> 3),
          this->View, *this->Workspace);
      this->Fetched |= 1 << slot;
    }
    const float* brick = this->Bricks[slot];
    return brick
      ? brick + FilteredVolume::Local(ijk[0], ijk[1], ijk[2]) * this->Store.GetStoredChannels()
      : nullptr;
  }

  /// The stored channels of `exact` into `values` (the others are read unfiltered).
  void KeepStored(const float* exact, float* values) const
  {
    for (int c = 0; c < this->View.Channels; ++c)
    {
      values[c] = this->Store.GetSlot(c) >= 0 ? exact[c] : values[c];
    }
  }

  const HanningTaps& Taps()
  {
    if (!this->RayTaps)
    {
      this->RayTaps =
        &this->Context.Taps(this->Direction, *this->WindowScratch, *this->TapsScratch);
    }
    return *this->RayTaps;
  }

  const VolumeView<T>& View;
  const HanningContext& Context;
  FilteredVolume& Store;
  Vec3 Direction;
  std::vector<double>* WindowScratch;
  HanningTaps* TapsScratch;
  FilteredBrickWorkspace* Workspace;
  const HanningTaps* RayTaps = nullptr; ///< the ray's taps, built on first need
  // The loaded cell (LoadCell): its corners' tuples and the bricks around it.
  bool Loaded = false;
  int I0[3] = { 0, 0, 0 }, I1[3] = { 0, 0, 0 };
  int B0[3] = { 0, 0, 0 };                ///< the first brick of the cell's neighbourhood
  unsigned Fetched = 0;                   ///< bit per brick of Bricks looked up
  std::ptrdiff_t Stride[3] = { 0, 0, 0 }; ///< the steps along the axes within a brick
  const float* Bricks[8] = {};
  const float* Corner[8] = {};
  // The cell of the last AxisValues(): its axis, first corner and the corners' tuples (null:
  // an exact brick).
  int AxisA = -1;
  int AxisQ0[3] = { 0, 0, 0 };
  const float* AxisTuples[2] = {};
};

} // namespace confocal::rendering

#endif
