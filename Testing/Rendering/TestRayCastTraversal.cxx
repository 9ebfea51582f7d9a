// Tests of the traversal kernels (confocalVoxelTraversal.h) and of ray-box clipping
// (confocalRayBox.h) against brute force: per-voxel slab intersections, dense point sampling,
// the continuous line; and of block skipping against the unskipped walks.
#include "confocalRayBox.h"
#include "confocalVoxelTraversal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <tuple>
#include <vector>

using namespace confocal;
using namespace confocal::rendering;

namespace
{
using Key = std::tuple<int, int, int>;

struct Visited
{
  Key Voxel;
  double Length;
  double Distance;
};

/// Records every sample; skips the blocks of a mask.
struct Recorder
{
  std::vector<Visited> Samples;
  std::vector<std::vector<double>> Points;
  const std::vector<bool>* SkipMask = nullptr;
  /// With regions: the mask of regions whose blocks are all in SkipMask (brute force), or a
  /// mask that never skips a region.
  const std::vector<bool>* RegionMask = nullptr;
  /// With cubes: the layout whose SkipMask gives the reach of a block (brute force), or none.
  const BlockLayout* CubesOf = nullptr;
  int Asked = 0;
  int RegionsSkipped = 0;
  int CubesSkipped = 0;

  bool CanSkipBlock(int block)
  {
    ++this->Asked;
    return this->SkipMask && (*this->SkipMask)[static_cast<std::size_t>(block)];
  }
  /// The largest r (up to 5) such that every block within r blocks of `block` along each axis
  /// is in SkipMask, by looking at them.
  int SkipReach(int block)
  {
    if (!this->CubesOf)
    {
      return 0;
    }
    const BlockLayout& l = *this->CubesOf;
    const int b[3] = { block % l.Dims[0], (block / l.Dims[0]) % l.Dims[1],
      block / (l.Dims[0] * l.Dims[1]) };
    int r = 0;
    for (; r < 5; ++r)
    {
      const int next = r + 1;
      bool empty = true;
      int q[3];
      for (q[2] = std::max(b[2] - next, 0); q[2] <= std::min(b[2] + next, l.Dims[2] - 1); ++q[2])
      {
        for (q[1] = std::max(b[1] - next, 0); q[1] <= std::min(b[1] + next, l.Dims[1] - 1); ++q[1])
        {
          for (q[0] = std::max(b[0] - next, 0); q[0] <= std::min(b[0] + next, l.Dims[0] - 1);
               ++q[0])
          {
            empty = empty && (*this->SkipMask)[static_cast<std::size_t>(l.Index(q))];
          }
        }
      }
      if (!empty)
      {
        break;
      }
    }
    this->CubesSkipped += r > 0;
    return r;
  }
  bool CanSkipRegion(int region)
  {
    const bool skip = this->RegionMask && (*this->RegionMask)[static_cast<std::size_t>(region)];
    this->RegionsSkipped += skip;
    return skip;
  }
  bool Visit(const VoxelSample& s)
  {
    this->Samples.push_back({ Key(s.Index[0], s.Index[1], s.Index[2]), s.Length, s.Distance });
    return true;
  }
  bool Visit(const PointSample& s)
  {
    this->Points.push_back({ s.Position[0], s.Position[1], s.Position[2], s.Length, s.Distance });
    return true;
  }
};

/// A random ray through (or near) a box of dims voxels, clipped; false if it misses.
bool RandomRay(std::mt19937& rng, const int dims[3], IndexRay& ray, bool inside = false)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec3 origin, direction;
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = inside ? -0.5 + dims[a] * u(rng) : -0.5 + dims[a] * (3.0 * u(rng) - 1.0);
    direction[a] = 2.0 * u(rng) - 1.0;
  }
  // Sometimes exactly axis-parallel or diagonal components, the hard cases of the walks.
  if (u(rng) < 0.2)
  {
    direction[static_cast<int>(3 * u(rng)) % 3] = 0.0;
  }
  if (u(rng) < 0.1)
  {
    direction = Vec3(1.0, u(rng) < 0.5 ? 1.0 : -1.0, 1.0);
  }
  direction = Normalized(direction);
  if (!(Norm(direction) > 0.0))
  {
    return false;
  }
  // Index space with a random anisotropy: index change per world unit.
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = -0.5;
    hi[a] = dims[a] - 0.5;
  }
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  if (!ClipRayToBox(origin.V, direction.V, lo, hi, t0, t1))
  {
    return false;
  }
  ray.Entry = origin + t0 * direction;
  ray.Direction = direction;
  ray.T0 = t0;
  ray.T1 = t1;
  return true;
}

/// Brute force: the chord of the ray inside every voxel, by clipping it to each voxel's box.
std::map<Key, double> Chords(const IndexRay& ray, const int dims[3])
{
  std::map<Key, double> chords;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double lo[3] = { i - 0.5, j - 0.5, k - 0.5 }, hi[3] = { i + 0.5, j + 0.5, k + 0.5 };
        double t0 = ray.T0, t1 = ray.T1;
        const Vec3 origin = ray.Entry - ray.T0 * ray.Direction;
        if (ClipRayToBox(origin.V, ray.Direction.V, lo, hi, t0, t1))
        {
          chords[Key(i, j, k)] = t1 - t0;
        }
      }
    }
  }
  return chords;
}

std::vector<bool> RandomMask(std::mt19937& rng, const BlockLayout& layout, double fraction)
{
  std::bernoulli_distribution skip(fraction);
  std::vector<bool> mask(
    static_cast<std::size_t>(layout.Dims[0] * layout.Dims[1] * layout.Dims[2]));
  for (std::size_t b = 0; b < mask.size(); ++b)
  {
    mask[b] = skip(rng);
  }
  return mask;
}

BlockLayout Layout(const int dims[3], int shift)
{
  BlockLayout layout;
  layout.Shift = shift;
  for (int a = 0; a < 3; ++a)
  {
    layout.Dims[a] = ((dims[a] - 1) >> shift) + 1;
  }
  return layout;
}

int BlockOf(const Key& v, const BlockLayout& layout)
{
  const int b[3] = { std::get<0>(v) >> layout.Shift, std::get<1>(v) >> layout.Shift,
    std::get<2>(v) >> layout.Shift };
  return layout.Index(b);
}

/// `tries` random volumes of at most `largest` voxels per axis, block shifts and rays (a third
/// of them from inside): visit(dims, shift, ray) for those whose ray meets the volume, whose
/// number it returns.
template <class Visit>
int ForRandomRays(std::mt19937& rng, int tries, int largest, Visit visit)
{
  int rays = 0;
  for (int n = 0; n < tries; ++n)
  {
    const int dims[3] = { 1 + static_cast<int>(rng() % largest),
      1 + static_cast<int>(rng() % largest), 1 + static_cast<int>(rng() % largest) };
    const int shift = 1 + static_cast<int>(rng() % 3);
    IndexRay ray;
    if (!RandomRay(rng, dims, ray, n % 3 == 0))
    {
      continue;
    }
    ++rays;
    visit(dims, shift, ray);
  }
  return rays;
}

/// The three walks of the ray, each handed to check (the uniform one with a random step).
template <class Check>
void ForEachWalk(std::mt19937& rng, const IndexRay& ray, const int dims[3], Check check)
{
  BresenhamTraversal bresenham;
  bresenham.Setup(ray, dims);
  check(bresenham);
  ExactTraversal exact;
  exact.Setup(ray, dims);
  check(exact);
  UniformTraversal uniform;
  uniform.Setup(ray, 0.1 + (rng() % 100) / 50.0, dims);
  check(uniform);
}
} // namespace

TEST(RayCastBox, ClipsLikeDensePointSampling)
{
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 1.5, 0.5, 2.5 };
  int hits = 0;
  for (int n = 0; n < 300; ++n)
  {
    const Vec3 o(u(rng), u(rng), u(rng));
    const Vec3 d = Normalized(Vec3(u(rng), u(rng), u(rng)));
    double t0 = 0.0, t1 = 1e300;
    const bool hit = ClipRayToBox(o.V, d.V, lo, hi, t0, t1);
    // Dense sampling of t in [0, 10] (the box is within reach).
    double first = -1.0, last = -1.0;
    for (int s = 0; s <= 200000; ++s)
    {
      const double t = s * 5e-5;
      const Vec3 p = o + t * d;
      const bool in = p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1] &&
        p[2] >= lo[2] && p[2] <= hi[2];
      if (in)
      {
        first = first < 0.0 ? t : first;
        last = t;
      }
    }
    if (first >= 0.0 && last - first > 1e-3)
    {
      ++hits;
      ASSERT_TRUE(hit);
      EXPECT_NEAR(t0, first, 6e-5);
      EXPECT_NEAR(t1, last, 6e-5);
    }
    else if (first < 0.0)
    {
      EXPECT_FALSE(hit);
    }
  }
  EXPECT_GT(hits, 30);
}

TEST(RayCastBox, FacesEdgesAndRaysBehind)
{
  const double lo[3] = { -0.5, -0.5, -0.5 }, hi[3] = { 3.5, 3.5, 3.5 };
  // Along a face (direction 0 on that axis, origin on the face): inside.
  {
    const double o[3] = { -0.5, 1.0, -3.0 }, d[3] = { 0.0, 0.0, 1.0 };
    double t0 = 0.0, t1 = 1e300;
    ASSERT_TRUE(ClipRayToBox(o, d, lo, hi, t0, t1));
    EXPECT_DOUBLE_EQ(t0, 2.5);
    EXPECT_DOUBLE_EQ(t1, 6.5);
  }
  // Just outside a face: misses.
  {
    const double o[3] = { -0.5000001, 1.0, -3.0 }, d[3] = { 0.0, 0.0, 1.0 };
    double t0 = 0.0, t1 = 1e300;
    EXPECT_FALSE(ClipRayToBox(o, d, lo, hi, t0, t1));
  }
  // Through an edge only: a single point, no length.
  {
    const double s = std::sqrt(0.5);
    const double o[3] = { -1.5, 0.5, -0.5 }, d[3] = { s, -s, 0.0 };
    double t0 = 0.0, t1 = 1e300;
    EXPECT_FALSE(ClipRayToBox(o, d, lo, hi, t0, t1));
  }
  // Behind the ray's start: nothing.
  {
    const double o[3] = { 1.0, 1.0, 10.0 }, d[3] = { 0.0, 0.0, 1.0 };
    double t0 = 0.0, t1 = 1e300;
    EXPECT_FALSE(ClipRayToBox(o, d, lo, hi, t0, t1));
  }
  // Starting inside: from 0.
  {
    const double o[3] = { 1.0, 1.0, 1.0 }, d[3] = { 0.0, -1.0, 0.0 };
    double t0 = 0.0, t1 = 1e300;
    ASSERT_TRUE(ClipRayToBox(o, d, lo, hi, t0, t1));
    EXPECT_DOUBLE_EQ(t0, 0.0);
    EXPECT_DOUBLE_EQ(t1, 1.5);
  }
}

TEST(RayCastTraversal, BresenhamIsAValid3DLine)
{
  std::mt19937 rng(2);
  int rays = 0;
  for (int n = 0; n < 3000; ++n)
  {
    const int dims[3] = { 1 + static_cast<int>(rng() % 40), 1 + static_cast<int>(rng() % 40),
      1 + static_cast<int>(rng() % 40) };
    IndexRay ray;
    if (!RandomRay(rng, dims, ray, n % 3 == 0))
    {
      continue;
    }
    ++rays;
    BresenhamTraversal walk;
    walk.Setup(ray, dims);
    Recorder r;
    walk.Walk(r, nullptr);
    const int a = walk.GetDrivingAxis();
    ASSERT_EQ(static_cast<std::int64_t>(r.Samples.size()), walk.GetSteps());
    double total = 0.0;
    for (std::size_t k = 0; k < r.Samples.size(); ++k)
    {
      const int v[3] = { std::get<0>(r.Samples[k].Voxel), std::get<1>(r.Samples[k].Voxel),
        std::get<2>(r.Samples[k].Voxel) };
      total += r.Samples[k].Length;
      for (int axis = 0; axis < 3; ++axis)
      {
        ASSERT_GE(v[axis], 0);
        ASSERT_LT(v[axis], dims[axis]);
      }
      // One voxel per driving step, 26-connected.
      if (k > 0)
      {
        const int p[3] = { std::get<0>(r.Samples[k - 1].Voxel), std::get<1>(r.Samples[k - 1].Voxel),
          std::get<2>(r.Samples[k - 1].Voxel) };
        EXPECT_EQ(std::abs(v[a] - p[a]), 1);
        for (int axis = 0; axis < 3; ++axis)
        {
          EXPECT_LE(std::abs(v[axis] - p[axis]), 1);
        }
      }
      // Minor coordinates within 1/2 of the true line on the voxel's centre plane (the line
      // clamped to the volume where it has left it, at the first and last step).
      const double s = (v[a] - ray.Entry[a]) / ray.Direction[a];
      for (int axis = 0; axis < 3; ++axis)
      {
        if (axis == a)
        {
          continue;
        }
        const double y = ray.Entry[axis] + s * ray.Direction[axis];
        const double clamped = std::min(std::max(y, 0.0), dims[axis] - 1.0);
        EXPECT_LE(std::abs(v[axis] - clamped), 0.5 + 1e-9)
          << "step " << k << " axis " << axis << " of " << r.Samples.size();
      }
      // The voxel's distance is where the ray crosses its centre plane (clamped).
      const double t = std::min(std::max(ray.T0 + s, ray.T0), ray.T1);
      EXPECT_NEAR(r.Samples[k].Distance, t, 1e-9);
    }
    EXPECT_NEAR(total, ray.T1 - ray.T0, 1e-9 * (1.0 + ray.T1));
    // The walk starts in the voxel where the ray enters and ends where it leaves (driving axis).
    const double exitA = ray.Entry[a] + (ray.T1 - ray.T0) * ray.Direction[a];
    EXPECT_LE(std::abs(std::get<0>(r.Samples.front().Voxel) * (a == 0) +
                std::get<1>(r.Samples.front().Voxel) * (a == 1) +
                std::get<2>(r.Samples.front().Voxel) * (a == 2) - ray.Entry[a]),
      0.5 + 1e-9);
    EXPECT_LE(std::abs(std::get<0>(r.Samples.back().Voxel) * (a == 0) +
                std::get<1>(r.Samples.back().Voxel) * (a == 1) +
                std::get<2>(r.Samples.back().Voxel) * (a == 2) - exitA),
      0.5 + 1e-9);
    // The closed form Voxel(k) is the walk.
    for (std::size_t k = 0; k < r.Samples.size(); ++k)
    {
      int v[3];
      walk.Voxel(static_cast<std::int64_t>(k), v);
      EXPECT_EQ(Key(v[0], v[1], v[2]), r.Samples[k].Voxel);
    }
  }
  EXPECT_GT(rays, 1000);
}

TEST(RayCastTraversal, BresenhamAlongAnAxisVisitsTheColumn)
{
  const int dims[3] = { 4, 5, 6 };
  IndexRay ray;
  ray.Entry = Vec3(2.0, 3.0, 5.5);
  ray.Direction = Vec3(0.0, 0.0, -1.0 / 3.0); // spacing 3 along z
  ray.T0 = 2.0;
  ray.T1 = 2.0 + 18.0;
  BresenhamTraversal walk;
  walk.Setup(ray, dims);
  Recorder r;
  walk.Walk(r, nullptr);
  ASSERT_EQ(r.Samples.size(), 6u);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_EQ(r.Samples[static_cast<std::size_t>(k)].Voxel, Key(2, 3, 5 - k));
    EXPECT_DOUBLE_EQ(r.Samples[static_cast<std::size_t>(k)].Length, 3.0);
    EXPECT_DOUBLE_EQ(r.Samples[static_cast<std::size_t>(k)].Distance, 2.0 + 1.5 + 3.0 * k);
  }
}

TEST(RayCastTraversal, ExactChordsMatchPerVoxelClipping)
{
  std::mt19937 rng(3);
  int rays = 0;
  for (int n = 0; n < 600; ++n)
  {
    const int dims[3] = { 1 + static_cast<int>(rng() % 12), 1 + static_cast<int>(rng() % 12),
      1 + static_cast<int>(rng() % 12) };
    IndexRay ray;
    if (!RandomRay(rng, dims, ray, n % 4 == 0))
    {
      continue;
    }
    ++rays;
    ExactTraversal walk;
    walk.Setup(ray, dims);
    Recorder r;
    walk.Walk(r, nullptr);
    const std::map<Key, double> chords = Chords(ray, dims);
    std::map<Key, double> walked;
    double total = 0.0, previous = ray.T0;
    for (const Visited& v : r.Samples)
    {
      EXPECT_EQ(walked.count(v.Voxel), 0u) << "voxel visited twice";
      walked[v.Voxel] = v.Length;
      total += v.Length;
      EXPECT_NEAR(v.Distance, previous, 1e-9); // voxels in order, end to end
      previous = v.Distance + v.Length;
    }
    EXPECT_NEAR(total, ray.T1 - ray.T0, 1e-9 * (1.0 + ray.T1));
    for (const auto& chord : chords)
    {
      if (chord.second > 1e-7)
      {
        ASSERT_EQ(walked.count(chord.first), 1u) << "a crossed voxel was missed";
        EXPECT_NEAR(walked[chord.first], chord.second, 1e-9);
      }
    }
    for (const auto& w : walked)
    {
      ASSERT_EQ(chords.count(w.first), 1u) << "a voxel not on the ray was visited";
    }
  }
  EXPECT_GT(rays, 150);
}

TEST(RayCastTraversal, ExactNominalLengthIsTheLongestChord)
{
  const int dims[3] = { 10, 10, 10 };
  IndexRay ray;
  ray.Entry = Vec3(-0.5, 2.0, 3.0);
  ray.Direction = Normalized(Vec3(2.0, 1.0, 0.5));
  ray.T0 = 0.0;
  ray.T1 = 10.0 / ray.Direction[0];
  ExactTraversal walk;
  walk.Setup(ray, dims);
  EXPECT_DOUBLE_EQ(walk.GetNominalLength(), 1.0 / ray.Direction[0]);
}

TEST(RayCastTraversal, UniformSamplesAreMidpointsOfEqualSteps)
{
  const int dims[3] = { 8, 8, 8 };
  IndexRay ray;
  ray.Entry = Vec3(-0.5, 3.0, 3.0);
  ray.Direction = Vec3(1.0, 0.0, 0.0);
  ray.T0 = 1.0;
  ray.T1 = 9.0;
  UniformTraversal walk;
  walk.Setup(ray, 0.3, dims);
  ASSERT_EQ(walk.GetCount(), 27); // ceil(8 / 0.3)
  Recorder r;
  walk.Walk(r, nullptr);
  ASSERT_EQ(r.Points.size(), 27u);
  double total = 0.0;
  for (std::size_t k = 0; k < 26; ++k)
  {
    EXPECT_EQ(r.Points[k][3], 0.3); // exactly the step
    EXPECT_NEAR(r.Points[k][0], -0.5 + 0.3 * (static_cast<double>(k) + 0.5), 1e-12);
    EXPECT_NEAR(r.Points[k][4], 1.0 + 0.3 * (static_cast<double>(k) + 0.5), 1e-12);
    total += r.Points[k][3];
  }
  EXPECT_NEAR(r.Points[26][3], 8.0 - 26 * 0.3, 1e-12); // the short last step
  EXPECT_NEAR(r.Points[26][0], -0.5 + 0.5 * (26 * 0.3 + 8.0), 1e-12);
  EXPECT_NEAR(total + r.Points[26][3], 8.0, 1e-12);
  // An exact multiple has no sliver at the end.
  walk.Setup(ray, 0.5, dims);
  EXPECT_EQ(walk.GetCount(), 16);
}

// Skipping: the samples outside the skipped blocks are exactly those of the unskipped walk.
TEST(RayCastTraversal, BlockSkippingVisitsExactlyTheUnskippedSamples)
{
  std::mt19937 rng(4);
  int skippedSomething = 0;
  const int rays = ForRandomRays(rng, 4000, 50,
    [&](const int dims[3], int shift, const IndexRay& ray)
    {
      const BlockLayout layout = Layout(dims, shift);
      const std::vector<bool> mask = RandomMask(rng, layout, 0.6);
      auto check = [&](auto& walk)
      {
        Recorder all, some;
        some.SkipMask = &mask;
        walk.Walk(all, nullptr);
        walk.Walk(some, &layout);
        std::vector<Visited> expected;
        std::vector<std::vector<double>> expectedPoints;
        for (const Visited& v : all.Samples)
        {
          if (!mask[static_cast<std::size_t>(BlockOf(v.Voxel, layout))])
          {
            expected.push_back(v);
          }
        }
        for (const auto& p : all.Points)
        {
          const Key cell(
            CellIndex(p[0], dims[0]), CellIndex(p[1], dims[1]), CellIndex(p[2], dims[2]));
          if (!mask[static_cast<std::size_t>(BlockOf(cell, layout))])
          {
            expectedPoints.push_back(p);
          }
        }
        skippedSomething +=
          (expected.size() < all.Samples.size() || expectedPoints.size() < all.Points.size());
        ASSERT_EQ(some.Samples.size(), expected.size());
        for (std::size_t k = 0; k < expected.size(); ++k)
        {
          EXPECT_EQ(some.Samples[k].Voxel, expected[k].Voxel);
          EXPECT_EQ(some.Samples[k].Length, expected[k].Length); // bit for bit
          EXPECT_EQ(some.Samples[k].Distance, expected[k].Distance);
        }
        ASSERT_EQ(some.Points, expectedPoints);
      };
      ForEachWalk(rng, ray, dims, check);
    });
  EXPECT_GT(rays, 1500);
  EXPECT_GT(skippedSomething, 1000);
}

// Regions and cubes: jumping past a region whose blocks can all be skipped, or past the cube of
// skippable blocks around a block, visits exactly the samples of the walk that skips block by
// block (and so of the unskipped walk, by the test above).
TEST(RayCastTraversal, RegionAndCubeSkippingVisitExactlyTheBlockSkippedSamples)
{
  std::mt19937 rng(5);
  int regionSkips = 0, cubeSkips = 0;
  const int rays = ForRandomRays(rng, 3000, 90,
    [&](const int dims[3], int shift, const IndexRay& ray)
    {
      const BlockLayout blocks = Layout(dims, shift);
      BlockLayout regions = blocks;
      regions.SetRegions(1 + static_cast<int>(rng() % 2));
      // Half of the regions empty, the others' blocks skippable at random.
      const std::size_t regionCount = static_cast<std::size_t>(
        regions.RegionDims[0] * regions.RegionDims[1] * regions.RegionDims[2]);
      std::vector<bool> emptyRegion(regionCount);
      for (std::size_t r = 0; r < regionCount; ++r)
      {
        emptyRegion[r] = rng() % 2 == 0;
      }
      std::vector<bool> mask = RandomMask(rng, blocks, 0.6);
      std::vector<bool> regionMask(regionCount, true);
      int b[3];
      for (b[2] = 0; b[2] < blocks.Dims[2]; ++b[2])
      {
        for (b[1] = 0; b[1] < blocks.Dims[1]; ++b[1])
        {
          for (b[0] = 0; b[0] < blocks.Dims[0]; ++b[0])
          {
            const int r[3] = { b[0] >> regions.RegionShift, b[1] >> regions.RegionShift,
              b[2] >> regions.RegionShift };
            const std::size_t region = static_cast<std::size_t>(regions.RegionIndex(r));
            const std::size_t block = static_cast<std::size_t>(blocks.Index(b));
            if (emptyRegion[region])
            {
              mask[block] = true;
            }
            if (!mask[block])
            {
              regionMask[region] = false; // brute force: skippable when all its blocks are
            }
          }
        }
      }
      auto check = [&](auto& walk)
      {
        Recorder byBlock, byRegion, byCube;
        byBlock.SkipMask = byRegion.SkipMask = byCube.SkipMask = &mask;
        byRegion.RegionMask = byCube.RegionMask = &regionMask;
        byCube.CubesOf = &blocks;
        walk.Walk(byBlock, &blocks);
        walk.Walk(byRegion, &regions);
        walk.Walk(byCube, &regions);
        regionSkips += byRegion.RegionsSkipped;
        cubeSkips += byCube.CubesSkipped;
        for (const Recorder* jumps : { &byRegion, &byCube })
        {
          ASSERT_EQ(jumps->Samples.size(), byBlock.Samples.size());
          for (std::size_t k = 0; k < byBlock.Samples.size(); ++k)
          {
            EXPECT_EQ(jumps->Samples[k].Voxel, byBlock.Samples[k].Voxel);
            EXPECT_EQ(jumps->Samples[k].Length, byBlock.Samples[k].Length); // bit for bit
            EXPECT_EQ(jumps->Samples[k].Distance, byBlock.Samples[k].Distance);
          }
          ASSERT_EQ(jumps->Points, byBlock.Points);
          EXPECT_LE(jumps->Asked, byBlock.Asked);
        }
      };
      ForEachWalk(rng, ray, dims, check);
    });
  EXPECT_GT(rays, 1000);
  EXPECT_GT(regionSkips, 2000);
  EXPECT_GT(cubeSkips, 800);
}

TEST(RayCastTraversal, LongRaysAndSlivers)
{
  // 10^4 uniform samples on a ray; rays through voxel corners (exact ties) and along faces.
  const int dims[3] = { 100, 100, 100 };
  IndexRay ray;
  ray.Entry = Vec3(-0.5, -0.5, -0.5);
  ray.Direction = Normalized(Vec3(1.0, 1.0, 1.0));
  ray.T0 = 0.0;
  ray.T1 = 100.0 * std::sqrt(3.0);
  UniformTraversal uniform;
  uniform.Setup(ray, ray.T1 / 10000.0, dims);
  Recorder r;
  uniform.Walk(r, nullptr);
  EXPECT_EQ(r.Points.size(), 10000u);
  ExactTraversal exact;
  exact.Setup(ray, dims);
  Recorder e;
  exact.Walk(e, nullptr);
  ASSERT_EQ(e.Samples.size(), 100u); // the diagonal: only the 100 diagonal voxels have length
  for (std::size_t k = 0; k < 100; ++k)
  {
    const int i = static_cast<int>(k);
    EXPECT_EQ(e.Samples[k].Voxel, Key(i, i, i));
    EXPECT_NEAR(e.Samples[k].Length, std::sqrt(3.0), 1e-9);
  }
  // Along the face x = -1/2, z = -1/2 (an edge of the box), moving in y.
  ray.Entry = Vec3(-0.5, -0.5, -0.5);
  ray.Direction = Vec3(0.0, 1.0, 0.0);
  ray.T1 = 100.0;
  exact.Setup(ray, dims);
  Recorder f;
  exact.Walk(f, nullptr);
  ASSERT_EQ(f.Samples.size(), 100u);
  EXPECT_EQ(f.Samples.back().Voxel, Key(0, 99, 0));
  BresenhamTraversal bresenham;
  bresenham.Setup(ray, dims);
  Recorder b;
  bresenham.Walk(b, nullptr);
  ASSERT_EQ(b.Samples.size(), 100u);
  EXPECT_EQ(b.Samples.back().Voxel, Key(0, 99, 0));
}
