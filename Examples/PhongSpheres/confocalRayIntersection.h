/**
 * @file confocalRayIntersection.h
 * @brief Where a ray meets a sphere or a plane: the two primitives of the Phong ray tracer.
 *
 * A ray is p(t) = Origin + t * Direction with a unit Direction, so t is a distance. The sphere
 * roots are those of |p(t) - C|^2 = r^2, t^2 - 2 beta t + c = 0 with beta = -(O - C) . D and
 * c = |O - C|^2 - r^2, in the numerically stable form of Haines et al. ("Precision Improvements
 * for Ray/Sphere Intersection", Ray Tracing Gems, ch. 7):
 * - the discriminant beta^2 - c is computed as r^2 - |f - (f . D) D|^2 (f = O - C), the squared
 *   distance of the centre from the ray's line subtracted from r^2: no cancellation of two large
 *   numbers when the sphere is small and far away;
 * - the root of larger magnitude is q = beta + sign(beta) sqrt(disc), the other c / q (Vieta):
 *   no cancellation of beta and sqrt(disc).
 * A grazing ray has a discriminant of either sign near 0: it misses or touches, never NaN.
 * VTK-free.
 */
#ifndef confocalRayIntersection_h
#define confocalRayIntersection_h

#include "confocalVec3.h" // Vec3 (Rendering/, header-only)

#include <cmath>
#include <limits>
#include <utility>

namespace confocal
{

struct Ray
{
  Vec3 Origin;
  Vec3 Direction; ///< unit length
};

/// The point at distance t along the ray.
inline Vec3 PointAt(const Ray& ray, double t)
{
  return ray.Origin + t * ray.Direction;
}

/**
 * The two parameters t0 <= t1 where the ray's line meets the sphere (centre, radius), t0 = t1
 * for a tangent line. Returns false when the line misses the sphere. Both roots may be negative
 * (the sphere is behind the origin) or t0 < 0 <= t1 (the origin is inside).
 */
inline bool SphereRoots(const Ray& ray, const Vec3& centre, double radius, double& t0, double& t1)
{
  const Vec3 f = ray.Origin - centre;
  const double beta = -Dot(f, ray.Direction);
  const Vec3 offAxis = f + beta * ray.Direction; // the centre's perpendicular from the line
  const double discriminant = radius * radius - Dot(offAxis, offAxis);
  if (!(discriminant >= 0.0))
  {
    return false;
  }
  const double c = Dot(f, f) - radius * radius;
  const double q = beta + std::copysign(std::sqrt(discriminant), beta);
  if (q == 0.0) // beta = 0 and a tangent line: the origin is the point of contact
  {
    t0 = t1 = 0.0;
    return true;
  }
  t0 = c / q;
  t1 = q;
  if (t0 > t1)
  {
    std::swap(t0, t1);
  }
  return true;
}

/// The nearest t > 0 where the ray meets the sphere, +infinity when it does not.
inline double NearestSphereHit(const Ray& ray, const Vec3& centre, double radius)
{
  double t0, t1;
  if (!SphereRoots(ray, centre, radius, t0, t1))
  {
    return std::numeric_limits<double>::infinity();
  }
  if (t0 > 0.0)
  {
    return t0;
  }
  return t1 > 0.0 ? t1 : std::numeric_limits<double>::infinity();
}

/// The t > 0 where the ray meets the plane {x : n . x = offset} (any non-zero n), +infinity when
/// the ray runs parallel to it or moves away from it.
inline double NearestPlaneHit(const Ray& ray, const Vec3& normal, double offset)
{
  const double approach = Dot(normal, ray.Direction);
  if (approach == 0.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  const double t = (offset - Dot(normal, ray.Origin)) / approach;
  return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}

/// The mirror direction of d about the unit normal n: d - 2 (d . n) n.
inline Vec3 Reflect(const Vec3& d, const Vec3& n)
{
  return d - (2.0 * Dot(d, n)) * n;
}

} // namespace confocal

#endif
