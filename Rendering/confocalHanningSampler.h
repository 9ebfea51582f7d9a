/**
 * @file confocalHanningSampler.h
 * @brief Sample evaluation with the paper's neighbourhood filter (§3.2, eq. 14-16): the exact
 * path, summing the (2n+1)^3 neighbours of every sample, and the fast path, reading the
 * pre-filtered volume (confocalFilteredVolume.h).
 *
 * The neighbourhood of a voxel sample P (Bresenham, exact walk) is the (2n+1)^3 voxels around
 * P; each neighbour V is weighted by the Hanning window of its distance from the line through P
 * parallel to the ray (eq. 14-15, world units, the ray's own direction, so it changes from ray to
 * ray in central projection); the sample's value is the weighted mean of the neighbours'
 * normalised values and its gradient the weighted mean of their eq. 13 gradients (eq. 16). The
 * neighbourhood is clipped at the volume's faces (neighbours outside are left out, the weights
 * renormalised). A trilinear sample blends the eight filtered corner values (and corner
 * gradients) of its cell with the weights of confocal::rendering::TrilinearValues
 * (TrilinearGradient): the filter commutes with the interpolation, which is what lets the fast path
 * pre-filter the volume and interpolate it. A zero weight sum (r = 0) gives the unfiltered sample.
 * VTK-free.
 */
#ifndef confocalHanningSampler_h
#define confocalHanningSampler_h

#include "confocalFilteredVolume.h"
#include "confocalHanningFilter.h"
#include "confocalVec3.h"
#include "confocalVolumeSampler.h"

#include <algorithm>
#include <vector>

namespace confocal::rendering
{

/// What the filtered evaluators of one rendering share.
struct HanningContext
{
  int N = 0;
  double Radius = 0.0; ///< r_max, world units
  double IndexToWorld[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  /// Parallel projection: the window of the view direction, shared by every ray (else null).
  const double* SharedWindow = nullptr;
  /// The fast path's pre-filtered volume (null for the exact path), its bricks computed as the
  /// rays need them.
  FilteredVolume* Fast = nullptr;

  /// The window of a ray of world direction `direction`: the shared one, or built in `scratch`.
  const double* Window(const Vec3& direction, std::vector<double>& scratch) const
  {
    if (this->SharedWindow)
    {
      return this->SharedWindow;
    }
    const int side = 2 * this->N + 1;
    scratch.resize(static_cast<std::size_t>(side * side * side));
    filters::HanningWindow(this->N, this->Radius, direction.V, this->IndexToWorld, scratch.data());
    return scratch.data();
  }
};

/// Clamp to [0, 1] as ValueScale does (a filtered value is a mean of values in [0, 1]; this only
/// removes rounding).
inline float UnitClamp(float v)
{
  v = v > 0.0f ? v : 0.0f;
  return v < 1.0f ? v : 1.0f;
}

/// Eq. 14-16 at voxel P with the window w: the weighted means of every channel's normalised
/// values over the neighbours inside the volume (sums in double); the voxel's own values when
/// the weights sum to zero.
template <typename T>
void HanningVoxelValues(
  const VolumeView<T>& view, int n, const double* w, const int P[3], float* values)
{
  double sum[MaxChannels] = {};
  double weights = 0.0;
  for (int k = -n; k <= n; ++k)
  {
    const int z = P[2] + k;
    if (z < 0 || z >= view.Dims[2])
    {
      continue;
    }
    for (int j = -n; j <= n; ++j)
    {
      const int y = P[1] + j;
      if (y < 0 || y >= view.Dims[1])
      {
        continue;
      }
      for (int i = -n; i <= n; ++i)
      {
        const int x = P[0] + i;
        const double c = w[filters::HanningWindowIndex(n, i, j, k)];
        if (x < 0 || x >= view.Dims[0] || c == 0.0)
        {
          continue;
        }
        weights += c;
        for (int ch = 0; ch < view.Channels; ++ch)
        {
          sum[ch] += c * static_cast<double>(view.Value(x, y, z, ch));
        }
      }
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
Vec3 HanningVoxelGradient(const VolumeView<T>& view, int n, const double* w, const int P[3], int c)
{
  Vec3 sum;
  double weights = 0.0;
  for (int k = -n; k <= n; ++k)
  {
    for (int j = -n; j <= n; ++j)
    {
      for (int i = -n; i <= n; ++i)
      {
        const int x = P[0] + i, y = P[1] + j, z = P[2] + k;
        const double weight = w[filters::HanningWindowIndex(n, i, j, k)];
        if (x < 0 || x >= view.Dims[0] || y < 0 || y >= view.Dims[1] || z < 0 ||
          z >= view.Dims[2] || weight == 0.0)
        {
          continue;
        }
        weights += weight;
        sum += weight * VoxelGradient(view, x, y, z, c);
      }
    }
  }
  if (!(weights > 0.0))
  {
    return VoxelGradient(view, P[0], P[1], P[2], c);
  }
  return sum * (1.0 / weights);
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
  const VolumeView<T>& view, int n, const double* w, const TrilinearCell& cell, float* values)
{
  float corners[8][MaxChannels];
  for (int corner = 0; corner < 8; ++corner)
  {
    int ijk[3];
    CellCorner(cell, corner, ijk);
    HanningVoxelValues(view, n, w, ijk, corners[corner]);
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
  const VolumeView<T>& view, int n, const double* w, const TrilinearCell& cell, int c)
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
    g += static_cast<double>(weight) * HanningVoxelGradient(view, n, w, ijk, c);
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
    std::vector<double>* scratch, FilteredBrickWorkspace* workspace)
    : View(view)
    , Context(context)
    , Store(*context.Fast)
    , Direction(direction)
    , Scratch(scratch)
    , Workspace(workspace)
  {
  }

  /// All channels of voxel P.
  void Values(const int P[3], float* values)
  {
    const float* tuple = this->Store.Tuple(P[0], P[1], P[2], this->View, *this->Workspace);
    if (!tuple)
    {
      HanningVoxelValues(this->View, this->Context.N, this->Window(), P, values);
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
    HanningVoxelValues(this->View, this->Context.N, this->Window(), P, values);
    return values[c];
  }

  /// Eq. 16's gradient of channel c at voxel P (value per index step): per axis the central
  /// difference of F, or in the axis' shell the stored filtered component.
  Vec3 Gradient(const int P[3], int c)
  {
    const int slot = this->Store.GetSlot(c);
    if (slot < 0)
    {
      return VoxelGradient(this->View, P[0], P[1], P[2], c);
    }
    const float* centre = this->Store.Tuple(P[0], P[1], P[2], this->View, *this->Workspace);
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
          g[a] = HanningVoxelGradient(this->View, this->Context.N, this->Window(), P, c)[a];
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
      const float high = centre && within < filters::HanningBrick - 1
        ? centre[step + slot]
        : this->Value(hi[0], hi[1], hi[2], slot, c);
      const float low =
        centre && within > 0 ? centre[slot - step] : this->Value(lo[0], lo[1], lo[2], slot, c);
      g[a] = static_cast<double>((high - low) * 0.5f);
    }
    return g;
  }

  /// All channels at a trilinear sample.
  void TrilinearValues(const TrilinearCell& cell, float* values)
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

  /// The gradient at a trilinear sample: the blend of the corners' gradients.
  Vec3 TrilinearGradient(const TrilinearCell& cell, int c)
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
  const double* Window()
  {
    if (!this->RayWindow)
    {
      this->RayWindow = this->Context.Window(this->Direction, *this->Scratch);
    }
    return this->RayWindow;
  }

  const VolumeView<T>& View;
  const HanningContext& Context;
  FilteredVolume& Store;
  Vec3 Direction;
  std::vector<double>* Scratch;
  FilteredBrickWorkspace* Workspace;
  const double* RayWindow = nullptr;
};

} // namespace confocal::rendering

#endif
