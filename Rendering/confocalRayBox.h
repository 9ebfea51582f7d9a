/**
 * @file confocalRayBox.h
 * @brief Clipping a ray to an axis-aligned box (the slab method of Kay and Kajiya).
 *
 * The ray is p(t) = origin + t * direction; the box [lo, hi] is closed, so a ray running along
 * a face (a component of the direction exactly 0 and the origin on the face) is inside. A
 * direction component of 0 never divides: that axis only tests the origin. VTK-free.
 */
#ifndef confocalRayBox_h
#define confocalRayBox_h

#include "confocalVec3.h"

#include <algorithm>
#include <cmath>

namespace confocal::rendering
{

/**
 * An index-space ray made exact where rounding would decide: a direction component that is 0 up
 * to rounding becomes 0, and the ray, then parallel to that axis, is put on the plane of voxel
 * faces it lies on up to rounding (an axis-aligned view whose pixel centres fall on the faces).
 * Else the rounding of the camera's matrices, which differs with the clipping range (e.g.
 * between 1 and N MPI ranks), would choose the voxels on one side or the other, and whether the
 * ray meets the volume's box at all. Every consumer of a pixel's ray (the caster, the
 * composition of pieces) must see the same ray.
 */
inline void SnapAxisParallelRay(Vec3& p, Vec3& d)
{
  const double largest = std::max({ std::abs(d[0]), std::abs(d[1]), std::abs(d[2]) });
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(d[a]) < 1e-12 * largest)
    {
      d[a] = 0.0;
      const double face = std::floor(p[a]) + 0.5;
      p[a] = std::abs(p[a] - face) < 1e-9 ? face : p[a];
    }
  }
}

/**
 * Narrows [t0, t1] (on entry: the part of the ray wanted, e.g. [0, +inf)) to the part inside
 * the box. Returns false, leaving t0 and t1 unspecified, when that part is empty or a single
 * point (a ray grazing an edge or a corner carries no length).
 */
inline bool ClipRayToBox(const double origin[3], const double direction[3], const double lo[3],
  const double hi[3], double& t0, double& t1)
{
  for (int a = 0; a < 3; ++a)
  {
    if (direction[a] == 0.0)
    {
      if (!(origin[a] >= lo[a] && origin[a] <= hi[a]))
      {
        return false;
      }
      continue;
    }
    const double inverse = 1.0 / direction[a];
    double ta = (lo[a] - origin[a]) * inverse;
    double tb = (hi[a] - origin[a]) * inverse;
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

} // namespace confocal::rendering

#endif
