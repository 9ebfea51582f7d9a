/**
 * @file confocalFilterChoice.h
 * @brief The Hanning filter's two paths priced for one rendering, to take the cheaper one.
 *
 * The exact path sums the window at every sample the rays take in occupied blocks; the fast path
 * filters every voxel of the occupied blocks the rays reach, then reads the filtered field at the
 * samples. With few rays for the blocks they cross (a small image, blocks far from a central
 * camera's eye) the fast path filters voxels no sample reads, and the exact path is cheaper.
 * The estimate is geometric (block sizes, distances, the image's pixel size), from the camera
 * and the occupied blocks alone, so the choice is the same on any number of threads.
 */
#ifndef confocalFilterChoice_h
#define confocalFilterChoice_h

#include "confocalRayCamera.h"      // for RayCamera
#include "confocalRenderSettings.h" // for TraversalMethod
#include "confocalSkipGrid.h"       // for SkipGrid
#include "confocalVolumeGeometry.h" // for VolumeGeometry

#include <algorithm>
#include <cmath>

namespace confocal::rendering
{
/// Counts of the work of the two paths (docs/hanning.md, "The automatic choice").
struct FilterWork
{
  double Samples = 0.0; ///< samples the rays take in occupied blocks (the exact path's sums)
  double Voxels = 0.0;  ///< voxels of the occupied blocks some ray reaches (the fast path's)
};

/// The exact path is taken when its samples are fewer than this many times the voxels the fast
/// path would filter: between the break-evens measured with the eye far (fig15, fig17: 0.35-0.4)
/// and inside the cell (fig18: about 4, where the fast path also takes exact normals near the
/// eye and filters its bricks with more kernels; docs/hanning.md, "The automatic choice").
constexpr double FastBreakEven = 1.5;

/// Whether the exact path costs less than the fast one for `work`.
inline bool ExactCostsLess(const FilterWork& work)
{
  return work.Samples < FastBreakEven * work.Voxels;
}

/**
 * The work of a rendering with `camera` through the occupied blocks of `skip` (any channel).
 * Samples are `sampleDistance` world units apart along the rays (trilinear), one per voxel
 * step of the driving axis (Bresenham) or one per voxel crossed (exact). A block of volume V_b
 * (world units) at depth z in front of the eye is crossed by rays whose pixels cover it: p = 2 z
 * tan(angle / 2) / H world units per pixel (2 ParallelScale / H in parallel projection), a·p⁻² rays
 * for the block's projected area a, each taking (V_b / a) / step samples in it: V_b / (p² step)
 * samples whatever the direction. It is reached (filtered by the fast path) with probability
 * min(1, a / p²). Both are scaled by the share of the block's projected square inside the
 * picture; blocks behind the eye count nothing, a block around the eye W H r / step samples
 * (every ray starts in it, for about its radius r). A block that looks large (near the eye) is
 * counted in eighths, down to 1/4096, each at its own depth. Tested against rays marched through
 * the blocks
 * (TestRayCastBlockGrid: within 10 % in every case).
 */
inline FilterWork EstimateFilterWork(const SkipGrid& skip, const VolumeGeometry& g,
  const RayCamera& camera, TraversalMethod traversal, double sampleDistance)
{
  FilterWork work;
  const BlockLayout& layout = skip.GetLayout();
  const int side = 1 << layout.Shift;
  Vec3 axis[3]; // world vectors of one index step
  for (int a = 0; a < 3; ++a)
  {
    axis[a] = Vec3(g.IndexToWorld[0][a], g.IndexToWorld[1][a], g.IndexToWorld[2][a]);
  }
  const Vec3 forward = camera.GetForward(), right = camera.GetRight(), up = camera.GetUp();
  const Vec3 eye = camera.GetEye();
  const bool parallel = camera.IsParallel();
  // The picture's rectangle in the camera's right/up coordinates, at unit depth (central) or
  // from the eye (parallel), from its corner pixels' rays (projections with off-centre windows
  // too), and the size of a pixel in the same units.
  const int width = camera.GetWidth(), height = camera.GetHeight();
  double rect[4] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  for (const int i : { 0, width - 1 })
  {
    for (const int j : { 0, height - 1 })
    {
      Vec3 origin, direction;
      camera.PixelRay(i, j, origin, direction);
      const Vec3 at = parallel ? origin - eye : direction * (1.0 / Dot(direction, forward));
      const double x = Dot(at, right), y = Dot(at, up);
      rect[0] = std::min(rect[0], x);
      rect[1] = std::max(rect[1], x);
      rect[2] = std::min(rect[2], y);
      rect[3] = std::max(rect[3], y);
    }
  }
  const double pixel = std::max(width > 1 ? (rect[1] - rect[0]) / (width - 1) : 0.0,
    height > 1 ? (rect[3] - rect[2]) / (height - 1) : 0.0);
  if (!(pixel > 0.0))
  {
    return work; // (a one-pixel picture: nothing to weigh)
  }
  rect[0] -= 0.5 * pixel;
  rect[1] += 0.5 * pixel;
  rect[2] -= 0.5 * pixel;
  rect[3] += 0.5 * pixel;
  // A box's samples, and the rays through it (both scaled by its share of the picture). A box
  // whose projection is large (near the eye) is split into 8, down to 4 levels, so that the
  // depth (the pixel's size) of each part is its own.
  struct Count
  {
    double Samples = 0.0, Rays = 0.0;
  };
  auto count = [&](auto& self, const Vec3& centre, const Vec3* edge, int level) -> Count
  {
    Count c;
    const Vec3 rel = centre - eye;
    const double radius = 0.5 * Norm(edge[0] + edge[1] + edge[2]);
    // World length per sample along the rays through the box.
    const Vec3 dir = parallel ? forward : rel * (1.0 / std::max(Norm(rel), 1e-300));
    double sum = 0.0, most = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      const double di = std::abs(g.WorldToIndex[a][0] * dir[0] + g.WorldToIndex[a][1] * dir[1] +
        g.WorldToIndex[a][2] * dir[2]);
      sum += di;
      most = std::max(most, di);
    }
    const double step = traversal == TraversalMethod::Trilinear ? sampleDistance
      : traversal == TraversalMethod::Exact                     ? 1.0 / sum
                                                                : 1.0 / most;
    const double depth = parallel ? 1.0 : Dot(rel, forward);
    if (!parallel && depth + radius <= 0.0)
    {
      return c; // (wholly behind the eye: no part of it is split)
    }
    const bool near = !parallel && (Norm(rel) <= radius || radius > 0.2 * depth);
    if (near && level < 4)
    {
      const Vec3 half[3] = { edge[0] * 0.5, edge[1] * 0.5, edge[2] * 0.5 };
      for (int k = 0; k < 8; ++k)
      {
        Vec3 sub = centre;
        for (int a = 0; a < 3; ++a)
        {
          sub = sub + half[a] * ((k >> a & 1) ? 0.5 : -0.5);
        }
        const Count part = self(self, sub, half, level + 1);
        c.Samples += part.Samples;
        c.Rays = std::max(c.Rays, part.Rays);
      }
      return c;
    }
    if (!parallel && Norm(rel) <= radius)
    {
      // Around the eye: every ray starts in it, for about its radius.
      c.Samples = static_cast<double>(width) * height * radius / step;
      c.Rays = static_cast<double>(width) * height;
      return c;
    }
    if (depth <= 0.0)
    {
      return c;
    }
    // The share of the box's projected square (half side radius / depth) in the picture.
    const double x = Dot(rel, right) / depth, y = Dot(rel, up) / depth, r = radius / depth;
    const double overlapX = std::min(x + r, rect[1]) - std::max(x - r, rect[0]);
    const double overlapY = std::min(y + r, rect[3]) - std::max(y - r, rect[2]);
    if (!(overlapX > 0.0 && overlapY > 0.0))
    {
      return c;
    }
    const double share = std::min(1.0, overlapX * overlapY / (4.0 * r * r));
    // Its projected area along the rays: the sum of |face area x cosine| over the three face
    // pairs (a parallelepiped's shadow), at a pixel size p.
    const double area = std::abs(Dot(Cross(edge[0], edge[1]), dir)) +
      std::abs(Dot(Cross(edge[1], edge[2]), dir)) + std::abs(Dot(Cross(edge[2], edge[0]), dir));
    const double volume = std::abs(Dot(Cross(edge[0], edge[1]), edge[2]));
    const double p = pixel * depth;
    c.Rays = share * area / (p * p);
    c.Samples = share * volume / (p * p * step);
    return c;
  };

  int b[3];
  for (b[2] = 0; b[2] < layout.Dims[2]; ++b[2])
  {
    for (b[1] = 0; b[1] < layout.Dims[1]; ++b[1])
    {
      for (b[0] = 0; b[0] < layout.Dims[0]; ++b[0])
      {
        if (!skip.GetOccupancy(layout.Index(b)))
        {
          continue;
        }
        double voxels = 1.0;
        Vec3 centre = g.Origin;
        Vec3 edge[3];
        for (int a = 0; a < 3; ++a)
        {
          const double lo = b[a] * side;
          const double extent = std::min<double>((b[a] + 1) * side, g.Dims[a]) - lo;
          voxels *= extent;
          centre = centre + axis[a] * (lo + 0.5 * extent - 0.5);
          edge[a] = axis[a] * extent;
        }
        const Count c = count(count, centre, edge, 0);
        work.Samples += c.Samples;
        work.Voxels += voxels * std::min(1.0, c.Rays);
      }
    }
  }
  return work;
}
} // namespace confocal::rendering

#endif
