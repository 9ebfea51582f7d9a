/**
 * @file confocalPhong.h
 * @brief The Phong illumination model, the paper's eq. 1, for any number of lights.
 *
 *   I_P = a Ia + sum_m (L_m . N) I_m d + sum_m (V . R_m)^h I_m s,   R_m = 2 (N . L_m) N - L_m,
 *
 * N the unit normal at P, V the unit vector from P towards the viewer, L_m the unit vector from
 * P towards light m, I_m its intensity, Ia the ambient intensity; a, d, s the ambient, diffuse
 * and specular reflection coefficients, h the shininess. A light behind the surface
 * (L . N <= 0) adds nothing, and a specular term with V . R <= 0 adds nothing (the cosine
 * powers of eq. 1 are meant for the lit hemisphere). Two-sided lighting turns N towards the
 * viewer first (N . V < 0 -> -N). VTK-free: shared by the ray caster and the Phong ray tracer.
 */
#ifndef confocalPhong_h
#define confocalPhong_h

#include "confocalVec3.h"

#include <cmath>

namespace confocal::rendering
{

struct PhongMaterial
{
  double AmbientIntensity = 0.2; ///< Ia
  double Ambient = 0.2;          ///< a
  double Diffuse = 0.4;          ///< d
  double Specular = 0.4;         ///< s
  double Shininess = 10.0;       ///< h
};

/// A light: directional (Vector = the direction towards the light) or positional (Vector = the
/// light's position, world coordinates).
struct PhongLight
{
  Vec3 Vector{ 0.0, 0.0, 1.0 };
  double Intensity = 1.0;
  bool Positional = false;
};

/// The unit vector L from point P towards the light.
inline Vec3 DirectionToLight(const PhongLight& light, const Vec3& p)
{
  return Normalized(light.Positional ? light.Vector - p : light.Vector);
}

/// x^h for x > 0, with integer powers (the common case) by repeated squaring.
inline double ShininessPower(double x, double h)
{
  const double rounded = std::floor(h);
  if (rounded == h && h >= 0.0 && h <= 1024.0)
  {
    double result = 1.0;
    for (auto n = static_cast<unsigned>(h); n; n >>= 1, x *= x)
    {
      if (n & 1u)
      {
        result *= x;
      }
    }
    return result;
  }
  return std::pow(x, h);
}

/// The diffuse and specular terms of eq. 1 for one light: unit N, V, L.
inline double PhongLightTerm(
  const Vec3& n, const Vec3& v, const Vec3& l, double intensity, const PhongMaterial& m)
{
  const double nl = Dot(n, l);
  if (!(nl > 0.0))
  {
    return 0.0;
  }
  double term = nl * intensity * m.Diffuse;
  if (m.Specular != 0.0)
  {
    const Vec3 r = (2.0 * nl) * n - l;
    const double vr = Dot(v, r);
    if (vr > 0.0)
    {
      term += ShininessPower(vr, m.Shininess) * intensity * m.Specular;
    }
  }
  return term;
}

/**
 * Eq. 1 at point P with unit normal n and unit view vector v, lights in world coordinates.
 * A zero normal (the gradient vanishes: no surface) gives the ambient term a Ia alone.
 */
inline double PhongIntensity(Vec3 n, const Vec3& v, const Vec3& p, const PhongLight* lights,
  int numberOfLights, const PhongMaterial& m, bool twoSided)
{
  double intensity = m.Ambient * m.AmbientIntensity;
  if (!(Dot(n, n) > 0.0))
  {
    return intensity;
  }
  if (twoSided && Dot(n, v) < 0.0)
  {
    n = -n;
  }
  for (int i = 0; i < numberOfLights; ++i)
  {
    intensity += PhongLightTerm(n, v, DirectionToLight(lights[i], p), lights[i].Intensity, m);
  }
  return intensity;
}

/// The largest value eq. 1 can take: a Ia + sum_m I_m (d + s) (for the early-termination bound).
inline double PhongMaximum(const PhongLight* lights, int numberOfLights, const PhongMaterial& m)
{
  double maximum = m.Ambient * m.AmbientIntensity;
  for (int i = 0; i < numberOfLights; ++i)
  {
    maximum += std::abs(lights[i].Intensity) * (std::abs(m.Diffuse) + std::abs(m.Specular));
  }
  return maximum;
}

} // namespace confocal::rendering

#endif
