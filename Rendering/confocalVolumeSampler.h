/**
 * @file confocalVolumeSampler.h
 * @brief Reading a volume in place: a typed view of the voxels, value normalisation, voxel and
 * trilinear samples, central-difference gradients (the paper's eq. 12-13).
 *
 * Nothing is copied or converted wholesale: VolumeView<T> points at the input's own scalars
 * (interleaved channels, as in a vtkDataArray), and every read converts one voxel. All values
 * that leave this file are normalised: v = clamp((raw - low) / (high - low), 0, 1) per channel,
 * NaN read as 0. This is the "sample evaluation" seam of the ray caster: a neighbourhood
 * filter (the paper's eq. 14-16) replaces these functions by weighted sums around the sample.
 * VTK-free.
 */
#ifndef confocalVolumeSampler_h
#define confocalVolumeSampler_h

#include "confocalVec3.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <type_traits>

namespace confocal::rendering
{

/// The most channels the ray caster composites (each keeps its own transparency).
constexpr int MaxChannels = 8;

/// v = clamp((raw - Low) * Scale, 0, 1); NaN gives 0. An empty range (high <= low) is a step:
/// values above low give 1, the others 0 (as confocal::rendering::Window).
struct ValueScale
{
  float Low = 0.0f;
  float Scale = 1.0f;

  static ValueScale FromRange(double low, double high)
  {
    ValueScale s;
    s.Low = static_cast<float>(low);
    const double width = high - low;
    s.Scale = width > 0.0 && std::isfinite(width) ? static_cast<float>(1.0 / width) : FLT_MAX;
    return s;
  }

  float operator()(float raw) const
  {
    float v = (raw - this->Low) * this->Scale;
    v = v > 0.0f ? v : 0.0f; // also maps NaN to 0
    return v < 1.0f ? v : 1.0f;
  }
};

/// Whether voxels of type T are normalised through a table of their 256 values (NormalTable).
template <typename T>
constexpr bool HasNormalTable = sizeof(T) == 1 && std::is_integral<T>::value;

/// The normalised value of every 8-bit raw value, channel by channel (256 floats per channel):
/// Scales[c](float(raw)) computed once, so a voxel read is one table load (the same floats).
struct NormalTable
{
  float Values[MaxChannels][256];

  template <typename T>
  void Fill(const ValueScale* scales, int channels)
  {
    for (int c = 0; c < channels; ++c)
    {
      for (int v = 0; v < 256; ++v)
      {
        this->Values[c][v] = scales[c](static_cast<float>(static_cast<T>(v)));
      }
    }
  }
};

/// The voxels of a volume in place. Inc are element strides: Inc[0] = number of channels.
/// Table (optional, 8-bit types only) holds the normalised value of every raw value; without it
/// voxels are normalised one by one (the same floats).
template <typename T>
struct VolumeView
{
  const T* Data = nullptr;
  int Dims[3] = { 0, 0, 0 };
  std::ptrdiff_t Inc[3] = { 0, 0, 0 };
  int Channels = 1;
  ValueScale Scales[MaxChannels];
  const NormalTable* Table = nullptr;

  std::ptrdiff_t Offset(int i, int j, int k) const
  {
    return i * this->Inc[0] + j * this->Inc[1] + k * this->Inc[2];
  }
  /// The normalised value of channel c of the voxel at element offset `at` (Offset() + c).
  float Normalised(std::ptrdiff_t at, int c) const
  {
    if constexpr (HasNormalTable<T>)
    {
      if (this->Table)
      {
        return this->Table->Values[c][static_cast<unsigned char>(this->Data[at])];
      }
    }
    return this->Scales[c](static_cast<float>(this->Data[at]));
  }
  float Value(int i, int j, int k, int c) const
  {
    return this->Normalised(this->Offset(i, j, k) + c, c);
  }
};

/// The normalised values of all channels at voxel ijk.
template <typename T>
inline void VoxelValues(const VolumeView<T>& view, const int ijk[3], float* values)
{
  const std::ptrdiff_t at = view.Offset(ijk[0], ijk[1], ijk[2]);
  for (int c = 0; c < view.Channels; ++c)
  {
    values[c] = view.Normalised(at + c, c);
  }
}

/**
 * The gradient of channel c at voxel ijk, in value per index step: eq. 13's first central
 * differences (G(i+1) - G(i-1)) / 2, one-sided G(i+1) - G(i) or G(i) - G(i-1) on the border,
 * 0 along an axis of a single voxel. Convert to world units with VolumeGeometry::GradientToWorld
 * (which divides by the spacing: physical units).
 */
template <typename T>
inline Vec3 VoxelGradient(const VolumeView<T>& view, int i, int j, int k, int c)
{
  const int ijk[3] = { i, j, k };
  Vec3 g;
  for (int a = 0; a < 3; ++a)
  {
    const int n = view.Dims[a];
    if (n < 2)
    {
      continue;
    }
    int lo[3] = { i, j, k }, hi[3] = { i, j, k };
    lo[a] = std::max(ijk[a] - 1, 0);
    hi[a] = std::min(ijk[a] + 1, n - 1);
    const float difference =
      view.Value(hi[0], hi[1], hi[2], c) - view.Value(lo[0], lo[1], lo[2], c);
    g[a] = static_cast<double>(difference) / (hi[a] - lo[a]);
  }
  return g;
}

/**
 * The cell of a continuous index point for trilinear interpolation: the point is first clamped
 * to [0, dim - 1] on each axis (the half voxel outside the outermost points repeats them), then
 * I0 = floor, I1 = min(I0 + 1, dim - 1), W the fractional part.
 */
struct TrilinearCell
{
  int I0[3];
  int I1[3];
  float W[3];
};

inline int CellIndex(double p, int dim)
{
  const double clamped = std::min(std::max(p, 0.0), static_cast<double>(dim - 1));
  return std::min(static_cast<int>(clamped), dim - 1);
}

inline TrilinearCell LocateCell(const int dims[3], const double p[3])
{
  TrilinearCell cell;
  for (int a = 0; a < 3; ++a)
  {
    const double clamped = std::min(std::max(p[a], 0.0), static_cast<double>(dims[a] - 1));
    cell.I0[a] = std::min(static_cast<int>(clamped), dims[a] - 1);
    cell.I1[a] = std::min(cell.I0[a] + 1, dims[a] - 1);
    cell.W[a] = static_cast<float>(clamped - cell.I0[a]);
  }
  return cell;
}

/// Trilinear interpolation of the raw values of every channel, then normalisation.
template <typename T>
inline void TrilinearValues(const VolumeView<T>& view, const TrilinearCell& cell, float* values)
{
  const T* p = view.Data + view.Offset(cell.I0[0], cell.I0[1], cell.I0[2]);
  const std::ptrdiff_t dx = (cell.I1[0] - cell.I0[0]) * view.Inc[0];
  const std::ptrdiff_t dy = (cell.I1[1] - cell.I0[1]) * view.Inc[1];
  const std::ptrdiff_t dz = (cell.I1[2] - cell.I0[2]) * view.Inc[2];
  const float wx = cell.W[0], wy = cell.W[1], wz = cell.W[2];
  for (int c = 0; c < view.Channels; ++c, ++p)
  {
    const float v000 = static_cast<float>(p[0]), v100 = static_cast<float>(p[dx]);
    const float v010 = static_cast<float>(p[dy]), v110 = static_cast<float>(p[dx + dy]);
    const float v001 = static_cast<float>(p[dz]), v101 = static_cast<float>(p[dx + dz]);
    const float v011 = static_cast<float>(p[dy + dz]), v111 = static_cast<float>(p[dx + dy + dz]);
    const float v00 = v000 + wx * (v100 - v000), v10 = v010 + wx * (v110 - v010);
    const float v01 = v001 + wx * (v101 - v001), v11 = v011 + wx * (v111 - v011);
    const float v0 = v00 + wy * (v10 - v00), v1 = v01 + wy * (v11 - v01);
    values[c] = view.Scales[c](v0 + wz * (v1 - v0));
  }
}

/// The gradient (value per index step) at a trilinear sample: the trilinear interpolation of
/// the eq. 13 gradients (VoxelGradient) at the cell's eight corners, with the neighbours' offsets
/// and spans computed once per axis; corners of zero weight are left out.
template <typename T>
inline Vec3 TrilinearGradient(const VolumeView<T>& view, const TrilinearCell& cell, int c)
{
  std::ptrdiff_t at[3][2], lo[3][2], hi[3][2];
  float inverseSpan[3][2], w[3][2];
  for (int a = 0; a < 3; ++a)
  {
    const int n = view.Dims[a];
    w[a][0] = 1.0f - cell.W[a];
    w[a][1] = cell.W[a];
    for (int side = 0; side < 2; ++side)
    {
      const int i = side ? cell.I1[a] : cell.I0[a];
      const int l = std::max(i - 1, 0), h = std::min(i + 1, n - 1);
      at[a][side] = i * view.Inc[a];
      lo[a][side] = l * view.Inc[a];
      hi[a][side] = h * view.Inc[a];
      inverseSpan[a][side] = h > l ? 1.0f / static_cast<float>(h - l) : 0.0f;
    }
  }
  auto value = [&view, c](std::ptrdiff_t offset) { return view.Normalised(offset + c, c); };
  // The corners' values, read once: along an axis where the cell is one voxel wide, a corner's
  // inner neighbour is the other corner (a third fewer reads; the same values, so the same bits).
  float corner[2][2][2];
  for (int z = 0; z < 2; ++z)
  {
    for (int y = 0; y < 2; ++y)
    {
      for (int x = 0; x < 2; ++x)
      {
        corner[z][y][x] = value(at[0][x] + at[1][y] + at[2][z]);
      }
    }
  }
  bool wide[3];
  for (int a = 0; a < 3; ++a)
  {
    wide[a] = cell.I1[a] == cell.I0[a] + 1;
  }
  float g[3] = { 0.0f, 0.0f, 0.0f };
  for (int z = 0; z < 2; ++z)
  {
    for (int y = 0; y < 2; ++y)
    {
      for (int x = 0; x < 2; ++x)
      {
        const float weight = w[0][x] * w[1][y] * w[2][z];
        if (weight == 0.0f)
        {
          continue;
        }
        const std::ptrdiff_t ox = at[0][x], oy = at[1][y], oz = at[2][z];
        const float gxHi = wide[0] && x == 0 ? corner[z][y][1] : value(hi[0][x] + oy + oz);
        const float gxLo = wide[0] && x == 1 ? corner[z][y][0] : value(lo[0][x] + oy + oz);
        const float gyHi = wide[1] && y == 0 ? corner[z][1][x] : value(ox + hi[1][y] + oz);
        const float gyLo = wide[1] && y == 1 ? corner[z][0][x] : value(ox + lo[1][y] + oz);
        const float gzHi = wide[2] && z == 0 ? corner[1][y][x] : value(ox + oy + hi[2][z]);
        const float gzLo = wide[2] && z == 1 ? corner[0][y][x] : value(ox + oy + lo[2][z]);
        g[0] += weight * (gxHi - gxLo) * inverseSpan[0][x];
        g[1] += weight * (gyHi - gyLo) * inverseSpan[1][y];
        g[2] += weight * (gzHi - gzLo) * inverseSpan[2][z];
      }
    }
  }
  return Vec3(static_cast<double>(g[0]), static_cast<double>(g[1]), static_cast<double>(g[2]));
}

} // namespace confocal::rendering

#endif
