/**
 * @file confocalBlockGrid.h
 * @brief A coarse min-max grid over a volume for empty-space skipping.
 *
 * Block (bx, by, bz) holds, per channel, the smallest and largest raw value (as float) of the
 * points [8 bx, 8 bx + 8] x [8 by, 8 by + 8] x [8 bz, 8 bz + 8] clipped to the volume: the
 * block's own 8^3 voxels plus the next point on each axis, so that the range also bounds every
 * trilinear sample whose cell starts in the block. With an apron a > 0 the points
 * [8 bx - a, 8 bx + 8 + a] (and so on): the range then also bounds every weighted mean over
 * neighbourhoods of radius a around those points (the Hanning filter of eq. 14-16). The sampler
 * reads NaN as 0: a NaN makes the block's minimum -inf, which normalises to 0, and is ignored by
 * the maximum. Raw values are stored, not normalised ones, so the grid survives a change of value
 * range or transfer function; it is rebuilt only when the volume changes. Memory: 2 floats per
 * channel per 512 voxels. VTK-free; the caller parallelises Build() over slabs of blocks.
 */
#ifndef confocalBlockGrid_h
#define confocalBlockGrid_h

#include "confocalVoxelTraversal.h" // for BlockLayout

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

namespace confocal::rendering
{

class BlockGrid
{
public:
  static constexpr int Shift = 3;
  static constexpr int Size = 1 << Shift;

  /// Sizes the grid for a volume of dims points and `channels` channels, blocks widened by
  /// `apron` points on every side.
  void Allocate(const int dims[3], int channels, int apron = 0)
  {
    this->Channels = channels;
    this->Apron = apron;
    this->Layout.Shift = Shift;
    for (int a = 0; a < 3; ++a)
    {
      this->VolumeDims[a] = dims[a];
      this->Layout.Dims[a] = (dims[a] + Size - 1) >> Shift;
    }
    const std::size_t n = static_cast<std::size_t>(this->GetNumberOfBlocks()) * channels;
    this->Min.assign(n, std::numeric_limits<float>::infinity());
    this->Max.assign(n, -std::numeric_limits<float>::infinity());
  }

  /**
   * Fills the blocks of the slab bz in [zBegin, zEnd). `data` has element strides inc (inc[0]
   * = number of channels), as VolumeView. Slabs are independent: any split gives the same grid.
   * Two passes: the range of every row segment [8 bx, 8 bx + 8] (streaming through the slab's
   * rows, comparing native values), then of each row of blocks from its rows of segments.
   */
  template <typename T>
  void Build(const T* data, const std::ptrdiff_t inc[3], int zBegin, int zEnd)
  {
    Workspace workspace;
    this->Build(data, inc, zBegin, zEnd, workspace);
  }

  /// The row segments' ranges of a slab, kept by a thread from slab to slab (fresh for every
  /// slab, their zero fill and page faults took 0.7 s of a 1600 x 1600 x 56 volume's grid).
  struct Workspace
  {
    std::vector<float> RowMin, RowMax;     // [z - z0][y][bx][c]
    std::vector<float> BlockMin, BlockMax; // one row of blocks: [bx][c]
  };

  template <typename T>
  void Build(const T* data, const std::ptrdiff_t inc[3], int zBegin, int zEnd, Workspace& ws)
  {
    const int nx = this->VolumeDims[0], ny = this->VolumeDims[1], nz = this->VolumeDims[2];
    const int nbx = this->Layout.Dims[0], nby = this->Layout.Dims[1], nc = this->Channels;
    const int apron = this->Apron;
    std::vector<float>& rowMin = ws.RowMin;
    std::vector<float>& rowMax = ws.RowMax;
    for (int bz = zBegin; bz < zEnd; ++bz)
    {
      const int z0 = std::max(bz * Size - apron, 0);
      const int z1 = std::min(bz * Size + Size + apron, nz - 1);
      const std::size_t rows = static_cast<std::size_t>(z1 - z0 + 1) * ny;
      rowMin.resize(rows * nbx * nc);
      rowMax.resize(rows * nbx * nc);
      std::size_t r = 0;
      for (int z = z0; z <= z1; ++z)
      {
        for (int y = 0; y < ny; ++y)
        {
          const T* row = data + y * inc[1] + z * inc[2];
          for (int bx = 0; bx < nbx; ++bx)
          {
            const int x0 = std::max(bx * Size - apron, 0);
            const int x1 = std::min(bx * Size + Size + apron, nx - 1);
            for (int c = 0; c < nc; ++c, ++r)
            {
              SegmentRange(row + x0 * inc[0] + c, x1 - x0 + 1, inc[0], rowMin[r], rowMax[r]);
            }
          }
        }
      }
      // Each row of blocks from its rows of segments, read in memory order (a block's 9 x 9
      // segments read one by one, 1600 floats apart, missed the cache at every read).
      const std::size_t rowLength = static_cast<std::size_t>(nbx) * nc;
      ws.BlockMin.resize(rowLength);
      ws.BlockMax.resize(rowLength);
      for (int by = 0; by < nby; ++by)
      {
        const int y0 = std::max(by * Size - apron, 0);
        const int y1 = std::min(by * Size + Size + apron, ny - 1);
        std::fill(ws.BlockMin.begin(), ws.BlockMin.end(), std::numeric_limits<float>::infinity());
        std::fill(ws.BlockMax.begin(), ws.BlockMax.end(), -std::numeric_limits<float>::infinity());
        for (int z = 0; z <= z1 - z0; ++z)
        {
          for (int y = y0; y <= y1; ++y)
          {
            const std::size_t first = (static_cast<std::size_t>(z) * ny + y) * rowLength;
            const float* segmentMin = rowMin.data() + first;
            const float* segmentMax = rowMax.data() + first;
            for (std::size_t i = 0; i < rowLength; ++i)
            {
              ws.BlockMin[i] = std::min(ws.BlockMin[i], segmentMin[i]);
              ws.BlockMax[i] = std::max(ws.BlockMax[i], segmentMax[i]);
            }
          }
        }
        const int b[3] = { 0, by, bz };
        const std::size_t base = static_cast<std::size_t>(this->Layout.Index(b)) * nc;
        std::copy(ws.BlockMin.begin(), ws.BlockMin.end(), this->Min.begin() + base);
        std::copy(ws.BlockMax.begin(), ws.BlockMax.end(), this->Max.begin() + base);
      }
    }
  }

  int GetNumberOfBlocks() const
  {
    return this->Layout.Dims[0] * this->Layout.Dims[1] * this->Layout.Dims[2];
  }
  int GetNumberOfChannels() const { return this->Channels; }
  int GetApron() const { return this->Apron; }
  const BlockLayout& GetLayout() const { return this->Layout; }
  float GetMin(int block, int c) const
  {
    return this->Min[static_cast<std::size_t>(block) * this->Channels + c];
  }
  float GetMax(int block, int c) const
  {
    return this->Max[static_cast<std::size_t>(block) * this->Channels + c];
  }

private:
  /// The range of n values `stride` apart, as float. Integers compare natively (float
  /// conversion is monotone, so the range converts exactly); for floating-point values a NaN
  /// (read as 0 by the sampler) makes the minimum -inf, which normalises to 0, and is ignored
  /// by the maximum.
  template <typename T>
  static void SegmentRange(const T* p, int n, std::ptrdiff_t stride, float& lo, float& hi)
  {
    if constexpr (std::is_floating_point<T>::value)
    {
      float l = std::numeric_limits<float>::infinity();
      float h = -std::numeric_limits<float>::infinity();
      bool nan = false;
      for (int i = 0; i < n; ++i)
      {
        const float v = static_cast<float>(p[i * stride]);
        l = v < l ? v : l;
        h = v > h ? v : h;
        nan = nan || std::isnan(v);
      }
      lo = nan ? -std::numeric_limits<float>::infinity() : l;
      hi = h;
    }
    else
    {
      T l = p[0], h = p[0];
      for (int i = 1; i < n; ++i)
      {
        const T v = p[i * stride];
        l = v < l ? v : l;
        h = v > h ? v : h;
      }
      lo = static_cast<float>(l);
      hi = static_cast<float>(h);
    }
  }

  BlockLayout Layout;
  int VolumeDims[3] = { 0, 0, 0 };
  int Channels = 0;
  int Apron = 0;
  std::vector<float> Min, Max;
};

} // namespace confocal::rendering

#endif
