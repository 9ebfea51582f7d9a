// Tests of the empty-space skipping structures: confocal::rendering::BlockGrid against brute-force
// minima and maxima, confocal::rendering::TransferTable against its definition, the sampler's
// normalisation, trilinear interpolation and gradients (eq. 13) against closed forms.
#include "confocalBlockGrid.h"
#include "confocalFilterChoice.h"
#include "confocalRayBox.h"
#include "confocalRayCamera.h"
#include "confocalSkipGrid.h"
#include "confocalTransferTable.h"
#include "confocalVolumeGeometry.h"
#include "confocalVolumeSampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace confocal;
using namespace confocal::rendering;

TEST(RayCastBlockGrid, MinMaxOverEachBlockAndItsApron)
{
  std::mt19937 rng(8);
  const int dims[3] = { 21, 9, 17 }, nc = 2;
  std::vector<short> data(static_cast<std::size_t>(dims[0] * dims[1] * dims[2] * nc));
  for (short& v : data)
  {
    v = static_cast<short>(static_cast<int>(rng() % 2000) - 1000);
  }
  const std::ptrdiff_t inc[3] = { nc, nc * dims[0], nc * dims[0] * dims[1] };
  // Without an apron, and with the aprons of the Hanning filter (n, n + 1 voxels, and n + 1
  // along the axis voxel samples interpolate along only).
  const std::array<int, 3> aprons[] = { { 0, 0, 0 }, { 1, 1, 1 }, { 4, 4, 4 }, { 3, 3, 4 },
    { 2, 3, 2 } };
  for (const std::array<int, 3>& apron : aprons)
  {
    SCOPED_TRACE(
      "apron " + std::to_string(apron[0]) + std::to_string(apron[1]) + std::to_string(apron[2]));
    BlockGrid grid, split;
    grid.Allocate(dims, nc, apron);
    grid.Build(data.data(), inc, 0, grid.GetLayout().Dims[2]);
    split.Allocate(dims, nc, apron);
    split.Build(data.data(), inc, 1, split.GetLayout().Dims[2]); // any order of slabs
    split.Build(data.data(), inc, 0, 1);
    // One workspace from slab to slab, the last (smaller) slab first, as a thread keeps it.
    BlockGrid reused;
    reused.Allocate(dims, nc, apron);
    BlockGrid::Workspace workspace;
    for (int bz = reused.GetLayout().Dims[2] - 1; bz >= 0; --bz)
    {
      reused.Build(data.data(), inc, bz, bz + 1, workspace);
    }
    const BlockLayout& layout = grid.GetLayout();
    EXPECT_EQ(layout.Dims[0], 3);
    EXPECT_EQ(layout.Dims[1], 2);
    EXPECT_EQ(layout.Dims[2], 3);
    auto first = [&apron](int b, int a) { return std::max(8 * b - apron[a], 0); };
    auto last = [&apron](int b, int a, int n) { return std::min(8 * b + 8 + apron[a], n - 1); };
    for (int bz = 0; bz < layout.Dims[2]; ++bz)
    {
      for (int by = 0; by < layout.Dims[1]; ++by)
      {
        for (int bx = 0; bx < layout.Dims[0]; ++bx)
        {
          const int b[3] = { bx, by, bz };
          const int block = layout.Index(b);
          for (int c = 0; c < nc; ++c)
          {
            float lo = 1e9f, hi = -1e9f;
            for (int z = first(bz, 2); z <= last(bz, 2, dims[2]); ++z)
            {
              for (int y = first(by, 1); y <= last(by, 1, dims[1]); ++y)
              {
                for (int x = first(bx, 0); x <= last(bx, 0, dims[0]); ++x)
                {
                  const float v =
                    data[static_cast<std::size_t>(x * inc[0] + y * inc[1] + z * inc[2] + c)];
                  lo = std::min(lo, v);
                  hi = std::max(hi, v);
                }
              }
            }
            EXPECT_EQ(grid.GetMin(block, c), lo);
            EXPECT_EQ(grid.GetMax(block, c), hi);
            EXPECT_EQ(split.GetMin(block, c), lo);
            EXPECT_EQ(split.GetMax(block, c), hi);
            EXPECT_EQ(reused.GetMin(block, c), lo);
            EXPECT_EQ(reused.GetMax(block, c), hi);
          }
        }
      }
    }
  }
}

// The reach of empty space: the largest cube of empty blocks around a block, against a brute
// force that looks at every block, on random grids from nearly full to nearly empty.
TEST(RayCastBlockGrid, EmptyReachIsTheLargestEmptyCube)
{
  std::mt19937 rng(11);
  int large = 0;
  for (int n = 0; n < 60; ++n)
  {
    const int dims[3] = { 1 + static_cast<int>(rng() % 17), 1 + static_cast<int>(rng() % 13),
      1 + static_cast<int>(rng() % 9) };
    const std::size_t count = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
    const double fill = n % 3 == 0 ? 0.3 : n % 3 == 1 ? 0.01 : 0.0005;
    std::bernoulli_distribution occupied(fill);
    std::vector<std::uint8_t> occupancy(count);
    for (std::uint8_t& o : occupancy)
    {
      o = occupied(rng) ? static_cast<std::uint8_t>(1 + rng() % 3) : 0;
    }
    std::vector<std::uint8_t> reach;
    EmptyReach(occupancy, dims, reach);
    ASSERT_EQ(reach.size(), count);
    for (int k = 0; k < dims[2]; ++k)
    {
      for (int j = 0; j < dims[1]; ++j)
      {
        for (int i = 0; i < dims[0]; ++i)
        {
          // Brute force: the nearest occupied block's chessboard distance, less 1.
          int nearest = 255;
          for (int z = 0; z < dims[2]; ++z)
          {
            for (int y = 0; y < dims[1]; ++y)
            {
              for (int x = 0; x < dims[0]; ++x)
              {
                if (occupancy[static_cast<std::size_t>(x + dims[0] * (y + dims[1] * z))])
                {
                  nearest = std::min(
                    nearest, std::max({ std::abs(x - i), std::abs(y - j), std::abs(z - k) }));
                }
              }
            }
          }
          const int expected = nearest == 0 ? 0 : std::min(nearest - 1, 254);
          const int got = reach[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))];
          ASSERT_EQ(got, expected) << "block " << i << ", " << j << ", " << k << " of " << dims[0]
                                   << " x " << dims[1] << " x " << dims[2];
          large += got >= 3;
        }
      }
    }
  }
  EXPECT_GT(large, 100);
}

namespace
{
/// The block grid of one 8-bit channel.
void BuildGrid(const std::vector<unsigned char>& data, const int dims[3], BlockGrid& grid)
{
  const std::ptrdiff_t inc[3] = { 1, dims[0], dims[0] * dims[1] };
  grid.Allocate(dims, 1);
  grid.Build(data.data(), inc, 0, grid.GetLayout().Dims[2]);
}
} // namespace

// A skip grid built again for another rendering (the engine keeps one) has the reach and the
// boxes of its new occupancy, as a new one does: the same settings again, then thresholds that
// change the occupancy, then the first again; and the regions' bounds are their blocks'.
TEST(RayCastBlockGrid, SkipGridBuiltAgainEqualsANewOne)
{
  std::mt19937 rng(12);
  const int dims[3] = { 70, 45, 30 };
  std::vector<unsigned char> data(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        // Two bright blobs of different brightness in faint noise.
        const double a = ((i - 15) * (i - 15) + (j - 12) * (j - 12) + (k - 8) * (k - 8)) / 40.0;
        const double b = ((i - 55) * (i - 55) + (j - 30) * (j - 30) + (k - 22) * (k - 22)) / 60.0;
        const double v = (a < 1.0 ? 250.0 * (1.0 - a) : 0.0) + (b < 1.0 ? 120.0 * (1.0 - b) : 0.0);
        data[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))] =
          static_cast<unsigned char>(std::min(255.0, v + static_cast<double>(rng() % 20)));
      }
    }
  }
  BlockGrid grid;
  BuildGrid(data, dims, grid);
  const ValueScale scales[1] = { ValueScale::FromRange(0.0, 255.0) };
  RenderSettings settings;
  settings.Channels = 1;
  SkipGrid kept;
  int distinct = 0;
  std::vector<std::uint8_t> lastReach;
  for (const float threshold : { 0.1f, 0.1f, 0.3f, 0.6f, 0.95f, 0.1f })
  {
    settings.Threshold = threshold;
    kept.Build(grid, scales, settings);
    SkipGrid fresh;
    fresh.Build(grid, scales, settings);
    const BlockLayout& l = fresh.GetLayout();
    std::vector<std::uint8_t> reach;
    for (int b = 0; b < l.Dims[0] * l.Dims[1] * l.Dims[2]; ++b)
    {
      ASSERT_EQ(kept.GetOccupancy(b), fresh.GetOccupancy(b));
      ASSERT_EQ(kept.GetEmptyReach(b), fresh.GetEmptyReach(b)) << "threshold " << threshold;
      reach.push_back(static_cast<std::uint8_t>(fresh.GetEmptyReach(b)));
    }
    distinct += reach != lastReach;
    lastReach = reach;
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(kept.GetOccupiedBox().Lo[a], fresh.GetOccupiedBox().Lo[a]);
      EXPECT_EQ(kept.GetOccupiedBox().End[a], fresh.GetOccupiedBox().End[a]);
    }
    // The regions bound their blocks.
    int b[3];
    for (b[2] = 0; b[2] < l.Dims[2]; ++b[2])
    {
      for (b[1] = 0; b[1] < l.Dims[1]; ++b[1])
      {
        for (b[0] = 0; b[0] < l.Dims[0]; ++b[0])
        {
          const int r[3] = { b[0] >> l.RegionShift, b[1] >> l.RegionShift, b[2] >> l.RegionShift };
          const int block = l.Index(b), region = l.RegionIndex(r);
          EXPECT_EQ(kept.GetOccupancy(block) & ~kept.GetRegionOccupancy(region), 0);
          EXPECT_LE(kept.GetMaximum(block, 0), kept.GetRegionMaximum(region, 0));
        }
      }
    }
  }
  EXPECT_GE(distinct, 4); // the thresholds changed the reach
}

TEST(RayCastBlockGrid, NaNReadsAsZero)
{
  const int dims[3] = { 4, 4, 4 };
  std::vector<float> data(64, 5.0f);
  data[10] = std::numeric_limits<float>::quiet_NaN();
  const std::ptrdiff_t inc[3] = { 1, 4, 16 };
  BlockGrid grid;
  grid.Allocate(dims, 1);
  grid.Build(data.data(), inc, 0, 1);
  const ValueScale scale = ValueScale::FromRange(0.0, 10.0);
  EXPECT_EQ(scale(grid.GetMin(0, 0)), 0.0f); // the NaN voxel, read as 0, is in the range
  EXPECT_EQ(grid.GetMax(0, 0), 5.0f);
  EXPECT_EQ(scale(std::numeric_limits<float>::quiet_NaN()), 0.0f);
}

TEST(RayCastBlockGrid, TransferTableFollowsItsDefinition)
{
  const int n = TransferTable::Size;
  std::vector<float> alpha(n);
  for (int i = 0; i < n; ++i)
  {
    const double v = static_cast<double>(i) / (n - 1);
    alpha[static_cast<std::size_t>(i)] =
      v < 0.25 ? 0.0f : (v > 0.75 ? 1.0f : static_cast<float>(v - 0.25));
  }
  TransferTable table;
  table.SetOpacity(alpha.data());
  // κ = -ln(1 - α) between nodes, interpolated.
  for (const float v : { 0.3f, 0.5f, 0.7f })
  {
    const double alphaV = static_cast<double>(v) - 0.25;
    EXPECT_NEAR(table.GetExtinction(v), -std::log(1.0 - alphaV), 1e-4);
    EXPECT_NEAR(table.GetTransparency(v, 2.5), std::pow(1.0 - alphaV, 2.5), 1e-4);
  }
  EXPECT_EQ(table.GetExtinction(0.1f), 0.0f);
  EXPECT_EQ(table.GetTransparency(0.9f, 1e-3), 0.0f); // α = 1: opaque in any length
  EXPECT_EQ(table.GetTransparency(0.9f, 0.0), 1.0f);  // ... but not in none (no NaN)
  table.SetFixedLength(0.5);
  EXPECT_NEAR(table.GetFixedTransparency(0.5f), std::pow(0.75, 0.5), 1e-4);
  // AnyOpacity against brute force over fine value intervals.
  for (int a = 0; a < 100; ++a)
  {
    for (int b = a; b < 100; b += 7)
    {
      const float lo = a / 100.0f, hi = b / 100.0f;
      bool any = false;
      for (float v = lo; v <= hi; v += 1e-4f)
      {
        any = any || table.GetExtinction(v) > 0.0f;
      }
      any = any || table.GetExtinction(hi) > 0.0f;
      if (any)
      {
        EXPECT_TRUE(table.AnyOpacity(lo, hi)) << lo << " " << hi;
      }
      if (hi < 0.24f)
      {
        EXPECT_FALSE(table.AnyOpacity(lo, hi)) << lo << " " << hi;
      }
    }
  }
}

TEST(RayCastSampler, NormalisationTrilinearAndGradients)
{
  // G(i, j, k) = 10 + 2 i + 3 j - k: trilinear interpolation is exact, central differences are
  // the gradient, also one-sided on the border.
  const int dims[3] = { 5, 4, 3 };
  std::vector<double> data(60);
  for (int k = 0; k < 3; ++k)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int i = 0; i < 5; ++i)
      {
        data[static_cast<std::size_t>(i + 5 * (j + 4 * k))] = 10.0 + 2 * i + 3 * j - k;
      }
    }
  }
  VolumeView<double> view;
  view.Data = data.data();
  view.Dims[0] = 5;
  view.Dims[1] = 4;
  view.Dims[2] = 3;
  view.Inc[0] = 1;
  view.Inc[1] = 5;
  view.Inc[2] = 20;
  view.Scales[0] = ValueScale::FromRange(0.0, 40.0);
  const double p[3] = { 1.25, 2.5, 0.75 };
  float v;
  const TrilinearCell cell = LocateCell(dims, p);
  TrilinearValues(view, cell, &v);
  EXPECT_NEAR(v, (10.0 + 2 * 1.25 + 3 * 2.5 - 0.75) / 40.0, 1e-6);
  for (int i = 0; i < 5; ++i)
  {
    const Vec3 g = VoxelGradient(view, i, 3, 2, 0);
    EXPECT_NEAR(g[0], 2.0 / 40.0, 1e-7);
    EXPECT_NEAR(g[1], 3.0 / 40.0, 1e-7);
    EXPECT_NEAR(g[2], -1.0 / 40.0, 1e-7);
  }
  const Vec3 g = TrilinearGradient(view, cell, 0);
  EXPECT_NEAR(g[0], 2.0 / 40.0, 1e-7);
  EXPECT_NEAR(g[2], -1.0 / 40.0, 1e-7);
  // Outside the outermost points the cell clamps: the half-voxel border repeats the face.
  const double outside[3] = { -0.4, 3.4, 2.3 };
  TrilinearValues(view, LocateCell(dims, outside), &v);
  EXPECT_NEAR(v, (10.0 + 0 + 9 - 2) / 40.0, 1e-6);
  // Values beyond the range clamp to [0, 1]; an empty range is a step.
  EXPECT_EQ(ValueScale::FromRange(0.0, 40.0)(100.0f), 1.0f);
  EXPECT_EQ(ValueScale::FromRange(0.0, 40.0)(-3.0f), 0.0f);
  EXPECT_EQ(ValueScale::FromRange(5.0, 5.0)(5.0f), 0.0f);
  EXPECT_EQ(ValueScale::FromRange(5.0, 5.0)(5.5f), 1.0f);
}

// The trilinear gradient is its definition: the trilinear blend of the eq. 13 gradients
// (VoxelGradient, one-sided on the border) at the cell's corners, for random cells of a random
// volume, on and off the voxel planes (zero weights), in the border half-voxel and along an
// axis of one voxel.
TEST(RayCastSampler, TrilinearGradientBlendsTheCornersGradients)
{
  std::mt19937 rng(7);
  for (const int nz : { 4, 1 })
  {
    const int dims[3] = { 7, 5, nz };
    std::vector<unsigned short> data(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
    for (unsigned short& v : data)
    {
      v = static_cast<unsigned short>(rng() % 4096);
    }
    VolumeView<unsigned short> view;
    view.Data = data.data();
    for (int a = 0; a < 3; ++a)
    {
      view.Dims[a] = dims[a];
    }
    view.Inc[0] = 1;
    view.Inc[1] = dims[0];
    view.Inc[2] = dims[0] * dims[1];
    view.Scales[0] = ValueScale::FromRange(0.0, 4095.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 2000; ++n)
    {
      double p[3];
      for (int a = 0; a < 3; ++a)
      {
        p[a] = -0.5 + dims[a] * u(rng);
        if (rng() % 4 == 0)
        {
          p[a] = static_cast<double>(rng() % dims[a]); // on a voxel plane: weights 0 and 1
        }
      }
      const TrilinearCell cell = LocateCell(dims, p);
      double expected[3] = { 0.0, 0.0, 0.0 };
      for (int corner = 0; corner < 8; ++corner)
      {
        int ijk[3];
        double weight = 1.0;
        for (int a = 0; a < 3; ++a)
        {
          const bool high = (corner >> a) & 1;
          ijk[a] = high ? cell.I1[a] : cell.I0[a];
          const double w = static_cast<double>(cell.W[a]);
          weight *= high ? w : 1.0 - w;
        }
        const Vec3 g = VoxelGradient(view, ijk[0], ijk[1], ijk[2], 0);
        for (int a = 0; a < 3; ++a)
        {
          expected[a] += weight * g[a];
        }
      }
      const Vec3 g = TrilinearGradient(view, cell, 0);
      for (int a = 0; a < 3; ++a)
      {
        EXPECT_NEAR(g[a], expected[a], 1e-6)
          << "axis " << a << " at " << p[0] << ", " << p[1] << ", " << p[2] << " (nz " << nz << ")";
      }
    }
  }
}

TEST(RayCastGeometry, WorldAndIndexSpace)
{
  const int dims[3] = { 10, 20, 5 };
  const double first[3] = { 1.0, -2.0, 3.0 }, spacing[3] = { 0.5, 0.25, 2.0 };
  const double rotation[9] = { 0, -1, 0, 1, 0, 0, 0, 0, 1 }; // 90 degrees about z
  VolumeGeometry g;
  ASSERT_TRUE(VolumeGeometry::Make(dims, first, spacing, rotation, g).empty());
  const Vec3 index(3.0, 4.0, 1.5);
  const Vec3 world = g.IndexToPoint(index);
  EXPECT_NEAR(world[0], 1.0 - 4.0 * 0.25, 1e-15);
  EXPECT_NEAR(world[1], -2.0 + 3.0 * 0.5, 1e-15);
  EXPECT_NEAR(world[2], 3.0 + 1.5 * 2.0, 1e-15);
  const Vec3 back = g.PointToIndex(world);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(back[a], index[a], 1e-13);
  }
  EXPECT_DOUBLE_EQ(g.VoxelUnit, 0.25);
  // A gradient of one value per index step along i is 1 / 0.5 per world unit, along world y.
  const Vec3 gw = g.GradientToWorld(Vec3(1.0, 0.0, 0.0));
  EXPECT_NEAR(gw[0], 0.0, 1e-15);
  EXPECT_NEAR(gw[1], 2.0, 1e-15);
  double bounds[6];
  g.Bounds(bounds);
  EXPECT_NEAR(bounds[4], 3.0 - 1.0, 1e-15);
  EXPECT_NEAR(bounds[5], 3.0 + 4.5 * 2.0, 1e-15);
  EXPECT_NEAR(bounds[2], -2.0 - 0.25, 1e-15);
  const double zero[3] = { 1.0, 0.0, 1.0 };
  EXPECT_FALSE(VolumeGeometry::Make(dims, first, zero, nullptr, g).empty());
  const int none[3] = { 0, 1, 1 };
  EXPECT_FALSE(VolumeGeometry::Make(none, first, spacing, nullptr, g).empty());
}

// The work the automatic filter choice weighs (confocalFilterChoice.h) against a brute-force
// count: every pixel's ray marched in steps of 1/50 voxel through the volume, its length in
// occupied blocks divided by the traversal's step (the samples), and the blocks some ray
// touched (the voxels the fast path filters). Parallel and central cameras, the eye far, near
// and inside the volume, images from sparse (fewer rays than blocks) to dense.
TEST(RayCastBlockGrid, FilterWorkEstimateFollowsTheRays)
{
  const int dims[3] = { 60, 44, 24 };
  const double spacing[3] = { 1.0, 1.0, 2.5 };
  std::vector<unsigned char> data(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]), 0);
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        // An ellipsoidal shell (world units): occupied blocks around an empty middle.
        const double x = (i - 30) / 26.0, y = (j - 22) / 19.0, z = (k - 12) * 2.5 / 28.0;
        const double r = std::sqrt(x * x + y * y + z * z);
        data[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))] =
          r > 0.7 && r < 1.0 ? 200 : 0;
      }
    }
  }
  BlockGrid grid;
  BuildGrid(data, dims, grid);
  const ValueScale scales[1] = { ValueScale::FromRange(0.0, 255.0) };
  RenderSettings settings;
  settings.Channels = 1;
  settings.Threshold = 0.1f;
  SkipGrid skip;
  skip.Build(grid, scales, settings);
  VolumeGeometry g;
  const double origin[3] = { 0.0, 0.0, 0.0 };
  ASSERT_EQ(VolumeGeometry::Make(dims, origin, spacing, nullptr, g), "");
  const BlockLayout& layout = skip.GetLayout();
  int occupied = 0;
  for (int b = 0; b < layout.Dims[0] * layout.Dims[1] * layout.Dims[2]; ++b)
  {
    occupied += skip.GetOccupancy(b) ? 1 : 0;
  }
  ASSERT_GT(occupied, 10);
  ASSERT_LT(occupied, layout.Dims[0] * layout.Dims[1] * layout.Dims[2]);

  const double centre[3] = { 29.5, 21.5, 28.75 };
  struct Case
  {
    const char* Name;
    double Eye[3];
    bool Parallel;
    int Size;
    TraversalMethod Traversal;
  };
  const Case cases[] = {
    { "parallel oblique, dense", { 110, 70, 140 }, true, 160, TraversalMethod::Bresenham },
    { "parallel oblique, sparse", { 110, 70, 140 }, true, 12, TraversalMethod::Bresenham },
    { "parallel along z, exact traversal", { 29.5, 21.5, 200 }, true, 96, TraversalMethod::Exact },
    { "central far", { -60, 150, 120 }, false, 120, TraversalMethod::Bresenham },
    { "central far, trilinear", { -60, 150, 120 }, false, 64, TraversalMethod::Trilinear },
    { "central far, rays fewer than blocks", { -60, 150, 120 }, false, 8,
      TraversalMethod::Bresenham },
    { "central near", { 29.5, -30, 40 }, false, 140, TraversalMethod::Bresenham },
    { "central, the eye inside", { 20, 21.5, 30 }, false, 140, TraversalMethod::Exact },
  };
  for (const Case& k : cases)
  {
    ViewParameters view;
    view.Position = Vec3(k.Eye);
    view.FocalPoint = Vec3(centre);
    view.ViewUp = k.Eye[0] == centre[0] ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
    view.ViewAngle = 50.0;
    view.ParallelProjection = k.Parallel;
    view.ParallelScale = 45.0;
    const int w = k.Size, h = k.Size * 3 / 4;
    const RayCamera camera(view, w, h);
    const double sampleDistance = 0.7;
    const FilterWork estimate = EstimateFilterWork(skip, g, camera, k.Traversal, sampleDistance);

    double samples = 0.0;
    std::vector<char> reached(
      static_cast<std::size_t>(layout.Dims[0] * layout.Dims[1] * layout.Dims[2]), 0);
    const double lo[3] = { -0.5, -0.5, -1.25 };
    const double hi[3] = { dims[0] - 0.5, dims[1] - 0.5, (dims[2] - 0.5) * 2.5 };
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        Vec3 o, d;
        camera.PixelRay(i, j, o, d);
        double t0 = 0.0, t1 = HUGE_VAL;
        if (!ClipRayToBox(o.V, d.V, lo, hi, t0, t1) || !(t1 > t0))
        {
          continue;
        }
        double most = 0.0, sum = 0.0;
        for (int a = 0; a < 3; ++a)
        {
          most = std::max(most, std::abs(d[a]) / spacing[a]);
          sum += std::abs(d[a]) / spacing[a];
        }
        const double step = k.Traversal == TraversalMethod::Trilinear ? sampleDistance
          : k.Traversal == TraversalMethod::Exact                     ? 1.0 / sum
                                                                      : 1.0 / most;
        const double dt = 0.02;
        double inside = 0.0;
        for (double t = t0 + 0.5 * dt; t < t1; t += dt)
        {
          int b[3];
          for (int a = 0; a < 3; ++a)
          {
            const double index = (o[a] + t * d[a]) / spacing[a] + 0.5;
            b[a] =
              std::min(std::max(static_cast<int>(std::floor(index / 8.0)), 0), layout.Dims[a] - 1);
          }
          const int block = layout.Index(b);
          if (skip.GetOccupancy(block))
          {
            inside += dt;
            reached[static_cast<std::size_t>(block)] = 1;
          }
        }
        samples += inside / step;
      }
    }
    double voxels = 0.0;
    int b[3];
    for (b[2] = 0; b[2] < layout.Dims[2]; ++b[2])
    {
      for (b[1] = 0; b[1] < layout.Dims[1]; ++b[1])
      {
        for (b[0] = 0; b[0] < layout.Dims[0]; ++b[0])
        {
          if (reached[static_cast<std::size_t>(layout.Index(b))])
          {
            double n = 1.0;
            for (int a = 0; a < 3; ++a)
            {
              n *= std::min(8, dims[a] - 8 * b[a]);
            }
            voxels += n;
          }
        }
      }
    }
    ASSERT_GT(samples, 0.0) << k.Name;
    ASSERT_GT(voxels, 0.0) << k.Name;
    std::cout << k.Name << ": samples " << estimate.Samples << " (rays: " << samples << "), voxels "
              << estimate.Voxels << " (rays: " << voxels << ")\n";
    EXPECT_NEAR(estimate.Samples / samples, 1.0, 0.25) << k.Name;
    EXPECT_NEAR(estimate.Voxels / voxels, 1.0, 0.35) << k.Name;
  }
}
