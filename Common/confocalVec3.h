/**
 * @file confocalVec3.h
 * @brief A three-component double vector for the kernels' geometry (rays, normals, lights,
 * the phantom's shapes).
 *
 * VTK-free; indexable (v[0], v[1], v[2]) so that loops over the three axes stay loops.
 */
#ifndef confocalVec3_h
#define confocalVec3_h

#include <cmath>

namespace confocal
{

struct Vec3
{
  double V[3] = { 0.0, 0.0, 0.0 };

  constexpr Vec3() = default;
  constexpr Vec3(double x, double y, double z)
    : V{ x, y, z }
  {
  }
  explicit Vec3(const double v[3])
    : V{ v[0], v[1], v[2] }
  {
  }

  constexpr double operator[](int i) const { return this->V[i]; }
  constexpr double& operator[](int i) { return this->V[i]; }
  const double* begin() const { return this->V; }
  const double* end() const { return this->V + 3; }
  double* begin() { return this->V; }
  double* end() { return this->V + 3; }

  Vec3& operator+=(const Vec3& o)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->V[a] += o.V[a];
    }
    return *this;
  }
  Vec3& operator-=(const Vec3& o)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->V[a] -= o.V[a];
    }
    return *this;
  }
  Vec3& operator*=(double s)
  {
    for (double& x : this->V)
    {
      x *= s;
    }
    return *this;
  }
};

inline bool operator==(const Vec3& a, const Vec3& b)
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}
inline bool operator!=(const Vec3& a, const Vec3& b)
{
  return !(a == b);
}
inline Vec3 operator+(Vec3 a, const Vec3& b)
{
  return a += b;
}
inline Vec3 operator-(Vec3 a, const Vec3& b)
{
  return a -= b;
}
inline Vec3 operator-(const Vec3& a)
{
  return Vec3(-a[0], -a[1], -a[2]);
}
inline Vec3 operator*(double s, Vec3 a)
{
  return a *= s;
}
inline Vec3 operator*(Vec3 a, double s)
{
  return a *= s;
}

inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return Vec3(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}

/// a / |a|; the zero vector stays zero.
inline Vec3 Normalized(const Vec3& a)
{
  const double n = Norm(a);
  return n > 0.0 ? a * (1.0 / n) : a;
}

inline bool IsFinite(const Vec3& a)
{
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

} // namespace confocal

#endif
