/**
 * @file confocalBlockGrid.h
 * @brief A coarse min-max grid over a volume for empty-space skipping.
 *
 * Block (bx, by, bz) holds, per channel, the smallest and largest raw value (as float) of the
 * points [8 bx, 8 bx + 8] x [8 by, 8 by + 8] x [8 bz, 8 bz + 8] clipped to the volume: the
 * block's own 8^3 voxels plus the next point on each axis, so that the range also bounds every
 * trilinear sample whose cell starts in the block. The sampler reads NaN as 0: a NaN makes the
 * block's minimum -inf, which normalises to 0, and is ignored by the maximum. Raw values are
 * stored, not normalised ones, so the grid survives a change of value range or transfer function;
 * it is rebuilt only when the volume changes. Memory: 2 floats per channel per 512 voxels.
 * VTK-free; the caller parallelises Build() over slabs of blocks.
 */
#ifndef confocalBlockGrid_h
#define confocalBlockGrid_h

#include "confocalVoxelTraversal.h" // for BlockLayout

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace confocal
{

class BlockGrid
{
public:
  static constexpr int Shift = 3;
  static constexpr int Size = 1 << Shift;

  /// Sizes the grid for a volume of dims points and `channels` channels.
  void Allocate(const int dims[3], int channels)
  {
    this->Channels = channels;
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
   */
  template <typename T>
  void Build(const T* data, const std::ptrdiff_t inc[3], int zBegin, int zEnd)
  {
    const int* d = this->VolumeDims;
    const int nc = this->Channels;
    for (int bz = zBegin; bz < zEnd; ++bz)
    {
      for (int by = 0; by < this->Layout.Dims[1]; ++by)
      {
        for (int bx = 0; bx < this->Layout.Dims[0]; ++bx)
        {
          const int b[3] = { bx, by, bz };
          float lo[MaxChannels], hi[MaxChannels];
          bool nan[MaxChannels] = {};
          std::fill(lo, lo + nc, std::numeric_limits<float>::infinity());
          std::fill(hi, hi + nc, -std::numeric_limits<float>::infinity());
          const int x0 = bx * Size, x1 = std::min(x0 + Size, d[0] - 1);
          const int y0 = by * Size, y1 = std::min(y0 + Size, d[1] - 1);
          const int z0 = bz * Size, z1 = std::min(z0 + Size, d[2] - 1);
          for (int z = z0; z <= z1; ++z)
          {
            for (int y = y0; y <= y1; ++y)
            {
              const T* p = data + x0 * inc[0] + y * inc[1] + z * inc[2];
              for (int x = x0; x <= x1; ++x, p += inc[0])
              {
                for (int c = 0; c < nc; ++c)
                {
                  const float v = static_cast<float>(p[c]);
                  lo[c] = v < lo[c] ? v : lo[c]; // comparisons with NaN are false:
                  hi[c] = v > hi[c] ? v : hi[c]; // NaN is ignored here...
                  nan[c] = nan[c] || std::isnan(v);
                }
              }
            }
          }
          for (int c = 0; c < nc; ++c)
          {
            // ... and read as 0 by the sampler: -inf normalises to 0.
            lo[c] = nan[c] ? -std::numeric_limits<float>::infinity() : lo[c];
          }
          const std::size_t base = static_cast<std::size_t>(this->Layout.Index(b)) * nc;
          std::copy(lo, lo + nc, this->Min.begin() + static_cast<std::ptrdiff_t>(base));
          std::copy(hi, hi + nc, this->Max.begin() + static_cast<std::ptrdiff_t>(base));
        }
      }
    }
  }

  int GetNumberOfBlocks() const
  {
    return this->Layout.Dims[0] * this->Layout.Dims[1] * this->Layout.Dims[2];
  }
  int GetNumberOfChannels() const { return this->Channels; }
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
  BlockLayout Layout;
  int VolumeDims[3] = { 0, 0, 0 };
  int Channels = 0;
  std::vector<float> Min, Max;
};

} // namespace confocal

#endif
