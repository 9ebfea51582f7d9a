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

#include <algorithm>

namespace confocal::rendering
{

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
