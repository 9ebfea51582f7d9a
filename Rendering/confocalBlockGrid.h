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
#include <array>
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
    this->Allocate(dims, channels, std::array<int, 3>{ apron, apron, apron });
  }
  /// The same with an apron of its own along each axis.
  void Allocate(const int dims[3], int channels, const std::array<int, 3>& apron)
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
   * One pass through the slab's rows: the range of every row segment [8 bx, 8 bx + 8] (native
   * values compared), merged at once into the blocks of the rows of blocks whose y range (with
   * the apron) holds the row. No more than a row of segments and a slab of blocks is held.
   */
  template <typename T>
  void Build(const T* data, const std::ptrdiff_t inc[3], int zBegin, int zEnd)
  {
    Workspace workspace;
    this->Build(data, inc, zBegin, zEnd, workspace);
  }

  /// A thread's buffers, kept from slab to slab (fresh ones for every slab were 0.7 s of zero
  /// fill and page faults on a 1600 x 1600 x 56 volume, when they held a slab of segments).
  struct Workspace
  {
    std::vector<float> SegmentMin, SegmentMax; // one row of segments: [bx][c]
    std::vector<float> BlockMin, BlockMax;     // one slab of blocks: [by][bx][c]
  };

  template <typename T>
  void Build(const T* data, const std::ptrdiff_t inc[3], int zBegin, int zEnd, Workspace& ws)
  {
    const int nx = this->VolumeDims[0], ny = this->VolumeDims[1], nz = this->VolumeDims[2];
    const int nbx = this->Layout.Dims[0], nby = this->Layout.Dims[1], nc = this->Channels;
    const std::array<int, 3> apron = this->Apron;
    const std::size_t rowLength = static_cast<std::size_t>(nbx) * nc;
    ws.SegmentMin.resize(rowLength);
    ws.SegmentMax.resize(rowLength);
    ws.BlockMin.resize(rowLength * nby);
    ws.BlockMax.resize(rowLength * nby);
    for (int bz = zBegin; bz < zEnd; ++bz)
    {
      const int z0 = std::max(bz * Size - apron[2], 0);
      const int z1 = std::min(bz * Size + Size + apron[2], nz - 1);
      std::fill(ws.BlockMin.begin(), ws.BlockMin.end(), std::numeric_limits<float>::infinity());
      std::fill(ws.BlockMax.begin(), ws.BlockMax.end(), -std::numeric_limits<float>::infinity());
      for (int z = z0; z <= z1; ++z)
      {
        for (int y = 0; y < ny; ++y)
        {
          const T* row = data + y * inc[1] + z * inc[2];
          std::size_t r = 0;
          for (int bx = 0; bx < nbx; ++bx)
          {
            const int x0 = std::max(bx * Size - apron[0], 0);
            const int x1 = std::min(bx * Size + Size + apron[0], nx - 1);
            for (int c = 0; c < nc; ++c, ++r)
            {
              SegmentRange(
                row + x0 * inc[0] + c, x1 - x0 + 1, inc[0], ws.SegmentMin[r], ws.SegmentMax[r]);
            }
          }
          // The rows of blocks by with by 8 - apron <= y <= by 8 + 8 + apron.
          const int low = y - Size - apron[1];
          const int byLow = low <= 0 ? 0 : (low + Size - 1) / Size;
          const int byHigh = std::min((y + apron[1]) / Size, nby - 1);
          for (int by = byLow; by <= byHigh; ++by)
          {
            float* blockMin = ws.BlockMin.data() + by * rowLength;
            float* blockMax = ws.BlockMax.data() + by * rowLength;
            for (std::size_t i = 0; i < rowLength; ++i)
            {
              blockMin[i] = std::min(blockMin[i], ws.SegmentMin[i]);
              blockMax[i] = std::max(blockMax[i], ws.SegmentMax[i]);
            }
          }
        }
      }
      const int b[3] = { 0, 0, bz };
      const std::size_t base = static_cast<std::size_t>(this->Layout.Index(b)) * nc;
      std::copy(ws.BlockMin.begin(), ws.BlockMin.end(), this->Min.begin() + base);
      std::copy(ws.BlockMax.begin(), ws.BlockMax.end(), this->Max.begin() + base);
    }
  }

  int GetNumberOfBlocks() const
  {
    return this->Layout.Dims[0] * this->Layout.Dims[1] * this->Layout.Dims[2];
  }
  int GetNumberOfChannels() const { return this->Channels; }
  const std::array<int, 3>& GetApron() const { return this->Apron; }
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
  std::array<int, 3> Apron = { 0, 0, 0 };
  std::vector<float> Min, Max;
};

} // namespace confocal::rendering

#endif
