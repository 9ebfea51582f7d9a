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
    this->BuildRegions();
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

  BlockLayout Layout;
  int Channels = 0;
  std::vector<float> NormalisedMax;
  std::vector<std::uint8_t> Occupancy;
  std::vector<float> RegionMax;
  std::vector<std::uint8_t> RegionOccupancy;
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
