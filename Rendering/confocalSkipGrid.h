/**
 * @file confocalSkipGrid.h
 * @brief Empty-space skipping: which blocks of the block grid can contribute to one rendering.
 *
 * SkipGrid classifies the cached min-max BlockGrid (confocalBlockGrid.h) by the settings of
 * one rendering (threshold, mode, transfer tables); the integrators ask it whether a block can
 * change their ray. VTK-free.
 */
#ifndef confocalSkipGrid_h
#define confocalSkipGrid_h

#include "confocalBlockGrid.h"
#include "confocalRenderSettings.h"
#include "confocalVolumeSampler.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace confocal::rendering
{

/**
 * Per block of a grid of dims blocks, the reach of the empty space around it: the largest r
 * such that every block within r blocks along each axis (the cube of (2r + 1)^3 blocks, clipped
 * to the grid) has occupancy 0; 0 for an occupied block and for an empty one beside one; at most
 * 254. It is the chessboard distance to the nearest occupied block less 1, by two raster passes
 * over the 26 neighbours, which are exact for this metric: a shortest path of steps to neighbours
 * can take all its steps forward in raster order first and then all those backward.
 */
inline void EmptyReach(
  const std::vector<std::uint8_t>& occupancy, const int dims[3], std::vector<std::uint8_t>& reach)
{
  // The distances on a grid padded by one block on every side (the padding far from anything).
  constexpr std::uint8_t Far = 255;
  const int px = dims[0] + 2, py = dims[1] + 2, pz = dims[2] + 2;
  const std::ptrdiff_t sy = px, sz = static_cast<std::ptrdiff_t>(px) * py;
  std::vector<std::uint8_t> d(static_cast<std::size_t>(sz) * pz, Far);
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const std::size_t b = static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k));
        d[static_cast<std::size_t>((k + 1) * sz + (j + 1) * sy + i + 1)] = occupancy[b] ? 0 : Far;
      }
    }
  }
  // The 13 neighbours before a block in raster order (z, then y, then x).
  std::ptrdiff_t before[13];
  int n = 0;
  for (int dz = -1; dz <= 0; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        if (dz < 0 || (dz == 0 && (dy < 0 || (dy == 0 && dx < 0))))
        {
          before[n++] = dz * sz + dy * sy + dx;
        }
      }
    }
  }
  auto relax = [&d, &before](std::ptrdiff_t at, int sign)
  {
    int best = d[static_cast<std::size_t>(at)];
    for (const std::ptrdiff_t offset : before)
    {
      best = std::min(best, d[static_cast<std::size_t>(at + sign * offset)] + 1);
    }
    d[static_cast<std::size_t>(at)] = static_cast<std::uint8_t>(std::min<int>(best, Far));
  };
  for (int k = 1; k <= dims[2]; ++k)
  {
    for (int j = 1; j <= dims[1]; ++j)
    {
      for (int i = 1; i <= dims[0]; ++i)
      {
        relax(k * sz + j * sy + i, 1);
      }
    }
  }
  for (int k = dims[2]; k >= 1; --k)
  {
    for (int j = dims[1]; j >= 1; --j)
    {
      for (int i = dims[0]; i >= 1; --i)
      {
        relax(k * sz + j * sy + i, -1);
      }
    }
  }
  reach.resize(occupancy.size());
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const std::uint8_t distance =
          d[static_cast<std::size_t>((k + 1) * sz + (j + 1) * sy + i + 1)];
        reach[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))] =
          static_cast<std::uint8_t>(distance > 0 ? std::min(distance - 1, 254) : 0);
      }
    }
  }
}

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
    const BlockLayout previousLayout = this->Layout;
    this->Layout = grid.GetLayout();
    const int nb = grid.GetNumberOfBlocks(), nc = grid.GetNumberOfChannels();
    this->Channels = nc;
    const bool trilinear = settings.Traversal == TraversalMethod::Trilinear;
    this->NormalisedMax.resize(static_cast<std::size_t>(nb) * nc);
    // The reach of empty space depends on the occupancy alone: kept while it is the same (a
    // new camera), as computing it took 5-7 ms on 280 000 blocks.
    std::vector<std::uint8_t> previous;
    previous.swap(this->Occupancy);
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
    this->BuildRegions();
    const bool sameBlocks =
      std::equal(previousLayout.Dims, previousLayout.Dims + 3, this->Layout.Dims) &&
      previous == this->Occupancy && this->Reach.size() == previous.size();
    if (!sameBlocks)
    {
      EmptyReach(this->Occupancy, this->Layout.Dims, this->Reach);
    }
    this->BuildBoxes();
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
  /// How many blocks around the block along each axis are empty as well (EmptyReach()): when a
  /// ray may skip every empty block, it jumps past that cube.
  int GetEmptyReach(int block) const { return this->Reach[static_cast<std::size_t>(block)]; }
  /// The box of the blocks with some occupancy bit (voxels, block-aligned; empty if none): a ray
  /// that cannot meet it skips all its blocks whatever its channels.
  const SkipBox& GetOccupiedBox() const { return this->Occupied; }
  /// The box of the blocks with a normalised maximum above 0 in some channel (MIP's: no other
  /// block can raise a maximum from 0).
  const SkipBox& GetPositiveBox() const { return this->Positive; }
  /// The union of the occupancy bits of a region's blocks (BlockLayout::RegionShift).
  std::uint8_t GetRegionOccupancy(int region) const
  {
    return this->RegionOccupancy[static_cast<std::size_t>(region)];
  }
  /// The largest normalised maximum of channel c among a region's blocks.
  float GetRegionMaximum(int region, int c) const
  {
    return this->RegionMax[static_cast<std::size_t>(region) * this->Channels + c];
  }

  /// Regions of 4 x 4 x 4 blocks (32^3 voxels): a ray through empty space jumps a region at a
  /// time (the jumps past single blocks were 40 % of a trilinear rendering of cell-256).
  static constexpr int RegionShift = 2;

private:
  /// The regions' occupancy and maxima, from the blocks' (the bounds of the blocks they hold,
  /// so that a region that can be skipped holds only blocks that can).
  void BuildRegions()
  {
    this->Layout.SetRegions(RegionShift);
    const BlockLayout& l = this->Layout;
    const int nc = this->Channels;
    const std::size_t regions =
      static_cast<std::size_t>(l.RegionDims[0]) * l.RegionDims[1] * l.RegionDims[2];
    this->RegionOccupancy.assign(regions, 0);
    this->RegionMax.assign(regions * nc, -std::numeric_limits<float>::infinity());
    int b[3], r[3];
    for (b[2] = 0; b[2] < l.Dims[2]; ++b[2])
    {
      r[2] = b[2] >> RegionShift;
      for (b[1] = 0; b[1] < l.Dims[1]; ++b[1])
      {
        r[1] = b[1] >> RegionShift;
        for (b[0] = 0; b[0] < l.Dims[0]; ++b[0])
        {
          r[0] = b[0] >> RegionShift;
          const std::size_t block = static_cast<std::size_t>(l.Index(b));
          const std::size_t region = static_cast<std::size_t>(l.RegionIndex(r));
          this->RegionOccupancy[region] |= this->Occupancy[block];
          for (int c = 0; c < nc; ++c)
          {
            float& m = this->RegionMax[region * nc + c];
            m = std::max(m, this->NormalisedMax[block * nc + c]);
          }
        }
      }
    }
  }

  void BuildBoxes()
  {
    const BlockLayout& l = this->Layout;
    const int nc = this->Channels;
    int first[2][3], last[2][3];
    for (int box = 0; box < 2; ++box)
    {
      for (int a = 0; a < 3; ++a)
      {
        first[box][a] = l.Dims[a];
        last[box][a] = -1;
      }
    }
    int b[3];
    for (b[2] = 0; b[2] < l.Dims[2]; ++b[2])
    {
      for (b[1] = 0; b[1] < l.Dims[1]; ++b[1])
      {
        for (b[0] = 0; b[0] < l.Dims[0]; ++b[0])
        {
          const std::size_t block = static_cast<std::size_t>(l.Index(b));
          bool positive = false;
          for (int c = 0; c < nc; ++c)
          {
            positive = positive || this->NormalisedMax[block * nc + c] > 0.0f;
          }
          const bool in[2] = { this->Occupancy[block] != 0, positive };
          for (int box = 0; box < 2; ++box)
          {
            for (int a = 0; a < 3 && in[box]; ++a)
            {
              first[box][a] = std::min(first[box][a], b[a]);
              last[box][a] = std::max(last[box][a], b[a]);
            }
          }
        }
      }
    }
    SkipBox* boxes[2] = { &this->Occupied, &this->Positive };
    for (int box = 0; box < 2; ++box)
    {
      for (int a = 0; a < 3; ++a)
      {
        boxes[box]->Lo[a] = last[box][a] < 0 ? 0 : first[box][a] << l.Shift;
        boxes[box]->End[a] = last[box][a] < 0 ? 0 : (last[box][a] + 1) << l.Shift;
      }
    }
  }

  BlockLayout Layout;
  SkipBox Occupied{}, Positive{};
  int Channels = 0;
  std::vector<float> NormalisedMax;
  std::vector<std::uint8_t> Occupancy;
  std::vector<float> RegionMax;
  std::vector<std::uint8_t> RegionOccupancy;
  std::vector<std::uint8_t> Reach;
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

} // namespace confocal::rendering

#endif
