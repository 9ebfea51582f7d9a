#include "confocalPhantomGeometry.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace confocal::filters
{

namespace
{

// Bisection for the root s of sum_i (r_i z_i / (s + r_i))^2 = 1 (Eberly's GetRoot), r_last = 1.
// Stops when the midpoint no longer moves: about 1100 halvings at most for doubles.
template <int N>
double GetRoot(const double (&r)[N], const double (&z)[N], double g)
{
  double n[N];
  double length = 0;
  for (int i = 0; i < N; ++i)
  {
    n[i] = r[i] * z[i];
    length = std::hypot(length, n[i]);
  }
  double s0 = z[N - 1] - 1.0;
  double s1 = g < 0 ? 0.0 : length - 1.0;
  double s = 0;
  for (int iteration = 0; iteration < 1200; ++iteration)
  {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1)
    {
      break;
    }
    double f = -1.0;
    for (int i = 0; i < N; ++i)
    {
      const double ratio = n[i] / (s + r[i]);
      f += ratio * ratio;
    }
    if (f > 0)
    {
      s0 = s;
    }
    else if (f < 0)
    {
      s1 = s;
    }
    else
    {
      break;
    }
  }
  return s;
}

// Distance from (y0, y1), y >= 0, to the ellipse with semi-axes e0 >= e1 > 0.
double DistanceToEllipse(double e0, double e1, double y0, double y1)
{
  if (y1 > 0)
  {
    if (y0 > 0)
    {
      const double z0 = y0 / e0;
      const double z1 = y1 / e1;
      const double g = z0 * z0 + z1 * z1 - 1.0;
      if (g == 0)
      {
        return 0;
      }
      const double r0 = (e0 / e1) * (e0 / e1);
      const double s = GetRoot<2>({ r0, 1.0 }, { z0, z1 }, g);
      const double x0 = r0 * y0 / (s + r0);
      const double x1 = y1 / (s + 1.0);
      return std::hypot(x0 - y0, x1 - y1);
    }
    return std::fabs(y1 - e1);
  }
  const double numer0 = e0 * y0;
  const double denom0 = e0 * e0 - e1 * e1;
  if (numer0 < denom0)
  {
    const double xde0 = numer0 / denom0;
    const double x0 = e0 * xde0;
    const double x1 = e1 * std::sqrt(std::max(0.0, 1.0 - xde0 * xde0));
    return std::hypot(x0 - y0, x1);
  }
  return std::fabs(y0 - e0);
}

// Distance from y >= 0 to the ellipsoid with semi-axes e0 >= e1 >= e2 > 0.
double DistanceToSortedEllipsoid(double e0, double e1, double e2, double y0, double y1, double y2)
{
  if (y2 > 0)
  {
    if (y1 > 0)
    {
      if (y0 > 0)
      {
        const double z0 = y0 / e0;
        const double z1 = y1 / e1;
        const double z2 = y2 / e2;
        const double g = z0 * z0 + z1 * z1 + z2 * z2 - 1.0;
        if (g == 0)
        {
          return 0;
        }
        const double r0 = (e0 / e2) * (e0 / e2);
        const double r1 = (e1 / e2) * (e1 / e2);
        const double s = GetRoot<3>({ r0, r1, 1.0 }, { z0, z1, z2 }, g);
        const double x0 = r0 * y0 / (s + r0);
        const double x1 = r1 * y1 / (s + r1);
        const double x2 = y2 / (s + 1.0);
        const double d0 = x0 - y0;
        const double d1 = x1 - y1;
        const double d2 = x2 - y2;
        return std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
      }
      return DistanceToEllipse(e1, e2, y1, y2);
    }
    if (y0 > 0)
    {
      return DistanceToEllipse(e0, e2, y0, y2);
    }
    return std::fabs(y2 - e2);
  }
  const double denom0 = e0 * e0 - e2 * e2;
  const double denom1 = e1 * e1 - e2 * e2;
  const double numer0 = e0 * y0;
  const double numer1 = e1 * y1;
  if (numer0 < denom0 && numer1 < denom1)
  {
    const double xde0 = numer0 / denom0;
    const double xde1 = numer1 / denom1;
    const double discr = 1.0 - xde0 * xde0 - xde1 * xde1;
    if (discr > 0)
    {
      const double d0 = e0 * xde0 - y0;
      const double d1 = e1 * xde1 - y1;
      const double d2 = e2 * std::sqrt(discr);
      return std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    }
  }
  return DistanceToEllipse(e0, e1, y0, y1);
}

// Intersects [lo, hi] with the solutions of a t^2 + 2 b t + c <= 0, a >= 0.
bool ClipQuadratic(double a, double b, double c, double& lo, double& hi)
{
  if (a <= 0)
  {
    if (b == 0)
    {
      return c <= 0;
    }
    const double t = -c / (2.0 * b);
    if (b > 0)
    {
      hi = std::min(hi, t);
    }
    else
    {
      lo = std::max(lo, t);
    }
    return lo <= hi;
  }
  const double discriminant = b * b - a * c;
  if (discriminant < 0)
  {
    return false;
  }
  const double root = std::sqrt(discriminant);
  lo = std::max(lo, (-b - root) / a);
  hi = std::min(hi, (-b + root) / a);
  return lo <= hi;
}

} // namespace

Mat3 Multiply(const Mat3& a, const Mat3& b)
{
  Mat3 m{};
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double sum = 0;
      for (int k = 0; k < 3; ++k)
      {
        sum += a[static_cast<size_t>(3 * i + k)] * b[static_cast<size_t>(3 * k + j)];
      }
      m[static_cast<size_t>(3 * i + j)] = sum;
    }
  }
  return m;
}

Mat3 RotationFromAngles(double yaw, double pitch, double roll)
{
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cr = std::cos(roll), sr = std::sin(roll);
  const Mat3 rz = { cy, -sy, 0, sy, cy, 0, 0, 0, 1 };
  const Mat3 ry = { cp, 0, sp, 0, 1, 0, -sp, 0, cp };
  const Mat3 rx = { 1, 0, 0, 0, cr, -sr, 0, sr, cr };
  return Multiply(rz, Multiply(ry, rx));
}

double DistanceToEllipsoidSurface(const Vec3& semiAxes, const Vec3& y)
{
  // Sort the axes in decreasing order and fold the point into the first octant.
  std::array<std::pair<double, double>, 3> axes = { { { semiAxes[0], std::fabs(y[0]) },
    { semiAxes[1], std::fabs(y[1]) }, { semiAxes[2], std::fabs(y[2]) } } };
  std::sort(axes.begin(), axes.end(),
    [](const std::pair<double, double>& a, const std::pair<double, double>& b)
    { return a.first > b.first; });
  return DistanceToSortedEllipsoid(
    axes[0].first, axes[1].first, axes[2].first, axes[0].second, axes[1].second, axes[2].second);
}

Shape Shape::MakeEllipsoid(const Vec3& center, const Vec3& semiAxes, const Mat3& rotation)
{
  Shape shape;
  shape.ShapeKind = Ellipsoid;
  shape.Center = center;
  shape.HalfSize = semiAxes;
  shape.Rotation = rotation;
  shape.Finish();
  return shape;
}

Shape Shape::MakeSphere(const Vec3& center, double radius)
{
  Shape shape = MakeEllipsoid(center, { radius, radius, radius }, IdentityMatrix);
  shape.Radius = radius;
  return shape;
}

Shape Shape::MakeBox(const Vec3& center, const Vec3& halfSize, const Mat3& rotation)
{
  Shape shape;
  shape.ShapeKind = Box;
  shape.Center = center;
  shape.HalfSize = halfSize;
  shape.Rotation = rotation;
  shape.Finish();
  return shape;
}

Shape Shape::MakeCapsule(const Vec3& a, const Vec3& b, double radius)
{
  Shape shape;
  shape.ShapeKind = Capsule;
  shape.Center = a;
  shape.End = b;
  shape.Radius = radius;
  shape.HalfSize = { radius, radius, radius };
  shape.Finish();
  return shape;
}

void Shape::Finish()
{
  const Mat3& r = this->Rotation;
  const Vec3& h = this->HalfSize;
  switch (this->ShapeKind)
  {
    case Ellipsoid:
    {
      const double inv[3] = { 1.0 / (h[0] * h[0]), 1.0 / (h[1] * h[1]), 1.0 / (h[2] * h[2]) };
      auto q = [&](int i, int j)
      {
        double sum = 0;
        for (int k = 0; k < 3; ++k)
        {
          sum += r[static_cast<size_t>(3 * i + k)] * inv[k] * r[static_cast<size_t>(3 * j + k)];
        }
        return sum;
      };
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          this->Quadric[static_cast<size_t>(3 * i + j)] = q(i, j);
        }
      }
      for (int i = 0; i < 3; ++i)
      {
        double extent2 = 0;
        for (int j = 0; j < 3; ++j)
        {
          const double rij = r[static_cast<size_t>(3 * i + j)];
          extent2 += rij * rij * h[static_cast<size_t>(j)] * h[static_cast<size_t>(j)];
        }
        const double extent = std::sqrt(extent2);
        this->Lower[static_cast<size_t>(i)] = this->Center[static_cast<size_t>(i)] - extent;
        this->Upper[static_cast<size_t>(i)] = this->Center[static_cast<size_t>(i)] + extent;
      }
      break;
    }
    case Box:
      for (int i = 0; i < 3; ++i)
      {
        double extent = 0;
        for (int j = 0; j < 3; ++j)
        {
          extent += std::fabs(r[static_cast<size_t>(3 * i + j)]) * h[static_cast<size_t>(j)];
        }
        this->Lower[static_cast<size_t>(i)] = this->Center[static_cast<size_t>(i)] - extent;
        this->Upper[static_cast<size_t>(i)] = this->Center[static_cast<size_t>(i)] + extent;
      }
      break;
    case Capsule:
      for (size_t i = 0; i < 3; ++i)
      {
        this->Lower[i] = std::min(this->Center[i], this->End[i]) - this->Radius;
        this->Upper[i] = std::max(this->Center[i], this->End[i]) + this->Radius;
      }
      break;
  }
}

Vec3 Shape::ToLocal(const Vec3& p) const
{
  const Vec3 d = { p[0] - this->Center[0], p[1] - this->Center[1], p[2] - this->Center[2] };
  const Mat3& r = this->Rotation;
  return { r[0] * d[0] + r[3] * d[1] + r[6] * d[2], r[1] * d[0] + r[4] * d[1] + r[7] * d[2],
    r[2] * d[0] + r[5] * d[1] + r[8] * d[2] };
}

bool Shape::Contains(const Vec3& p) const
{
  switch (this->ShapeKind)
  {
    case Ellipsoid:
    {
      const Vec3 d = { p[0] - this->Center[0], p[1] - this->Center[1], p[2] - this->Center[2] };
      const Mat3& q = this->Quadric;
      double level = 0;
      for (size_t i = 0; i < 3; ++i)
      {
        level += d[i] * (q[3 * i] * d[0] + q[3 * i + 1] * d[1] + q[3 * i + 2] * d[2]);
      }
      return level <= 1.0;
    }
    case Box:
    {
      const Vec3 local = this->ToLocal(p);
      return std::fabs(local[0]) <= this->HalfSize[0] && std::fabs(local[1]) <= this->HalfSize[1] &&
        std::fabs(local[2]) <= this->HalfSize[2];
    }
    case Capsule:
      return this->SignedDistance(p) <= 0;
  }
  return false;
}

double Shape::SignedDistance(const Vec3& p) const
{
  switch (this->ShapeKind)
  {
    case Ellipsoid:
    {
      const double distance = DistanceToEllipsoidSurface(this->HalfSize, this->ToLocal(p));
      return this->Contains(p) ? -distance : distance;
    }
    case Box:
    {
      const Vec3 local = this->ToLocal(p);
      double outside2 = 0;
      double inside = -1e300;
      for (size_t i = 0; i < 3; ++i)
      {
        const double q = std::fabs(local[i]) - this->HalfSize[i];
        outside2 += q > 0 ? q * q : 0.0;
        inside = std::max(inside, q);
      }
      return std::sqrt(outside2) + std::min(inside, 0.0);
    }
    case Capsule:
    {
      const Vec3 d = { this->End[0] - this->Center[0], this->End[1] - this->Center[1],
        this->End[2] - this->Center[2] };
      const Vec3 w = { p[0] - this->Center[0], p[1] - this->Center[1], p[2] - this->Center[2] };
      const double length2 = Dot(d, d);
      const double s = length2 > 0 ? std::clamp(Dot(w, d) / length2, 0.0, 1.0) : 0.0;
      const Vec3 e = { w[0] - s * d[0], w[1] - s * d[1], w[2] - s * d[2] };
      return std::sqrt(Dot(e, e)) - this->Radius;
    }
  }
  return 0;
}

bool Shape::IntersectLine(int axis, const Vec3& point, double& t0, double& t1) const
{
  const size_t ax = static_cast<size_t>(axis);
  switch (this->ShapeKind)
  {
    case Ellipsoid:
    {
      // (d + t e)^T Q (d + t e) <= 1 with d = point - Center, d[axis] = 0.
      Vec3 d = { point[0] - this->Center[0], point[1] - this->Center[1],
        point[2] - this->Center[2] };
      d[ax] = 0;
      const Mat3& q = this->Quadric;
      double c = -1.0;
      for (size_t i = 0; i < 3; ++i)
      {
        c += d[i] * (q[3 * i] * d[0] + q[3 * i + 1] * d[1] + q[3 * i + 2] * d[2]);
      }
      const double b = q[3 * ax] * d[0] + q[3 * ax + 1] * d[1] + q[3 * ax + 2] * d[2];
      double lo = -1e300, hi = 1e300;
      if (!ClipQuadratic(q[4 * ax], b, c, lo, hi))
      {
        return false;
      }
      t0 = this->Center[ax] + lo;
      t1 = this->Center[ax] + hi;
      return true;
    }
    case Box:
    {
      // local_i(t) = R_ai t + sum_j R_ji d_j with d = point - Center, d[axis] = 0.
      Vec3 d = { point[0] - this->Center[0], point[1] - this->Center[1],
        point[2] - this->Center[2] };
      d[ax] = 0;
      const Mat3& r = this->Rotation;
      double lo = -1e300, hi = 1e300;
      for (size_t i = 0; i < 3; ++i)
      {
        const double v = r[3 * ax + i];
        const double u = r[i] * d[0] + r[3 + i] * d[1] + r[6 + i] * d[2];
        const double h = this->HalfSize[i];
        if (v == 0)
        {
          if (std::fabs(u) > h)
          {
            return false;
          }
          continue;
        }
        double s0 = (-h - u) / v;
        double s1 = (h - u) / v;
        if (s0 > s1)
        {
          std::swap(s0, s1);
        }
        lo = std::max(lo, s0);
        hi = std::min(hi, s1);
      }
      if (lo > hi)
      {
        return false;
      }
      t0 = this->Center[ax] + lo;
      t1 = this->Center[ax] + hi;
      return true;
    }
    case Capsule:
    {
      // Convex: the union of the end balls and the cylinder part is one interval.
      const Vec3& a = this->Center;
      const Vec3& b = this->End;
      const double r = this->Radius;
      bool any = false;
      double lo = 1e300, hi = -1e300;
      auto add = [&](double s0, double s1)
      {
        any = true;
        lo = std::min(lo, s0);
        hi = std::max(hi, s1);
      };
      for (const Vec3* end : { &a, &b })
      {
        double rest = r * r;
        for (size_t i = 0; i < 3; ++i)
        {
          if (i != ax)
          {
            rest -= (point[i] - (*end)[i]) * (point[i] - (*end)[i]);
          }
        }
        if (rest >= 0)
        {
          add((*end)[ax] - std::sqrt(rest), (*end)[ax] + std::sqrt(rest));
        }
      }
      const Vec3 d = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double length2 = Dot(d, d);
      if (length2 > 0)
      {
        // w(t) = w0 + t e with t = coordinate - a[axis]; axial s(t) = (w0.d + t d_axis) / |d|^2
        // in [0, 1]; the perpendicular part P + t E must have |P + t E| <= r.
        Vec3 w0 = { point[0] - a[0], point[1] - a[1], point[2] - a[2] };
        w0[ax] = 0;
        const double w0d = Dot(w0, d);
        Vec3 e = { 0, 0, 0 };
        e[ax] = 1;
        Vec3 p, q;
        for (size_t i = 0; i < 3; ++i)
        {
          p[i] = w0[i] - w0d / length2 * d[i];
          q[i] = e[i] - d[ax] / length2 * d[i];
        }
        double tlo = -1e300, thi = 1e300;
        bool ok = true;
        if (d[ax] == 0)
        {
          ok = w0d >= 0 && w0d <= length2;
        }
        else
        {
          double s0 = -w0d / d[ax];
          double s1 = (length2 - w0d) / d[ax];
          if (s0 > s1)
          {
            std::swap(s0, s1);
          }
          tlo = s0;
          thi = s1;
        }
        if (ok && ClipQuadratic(Dot(q, q), Dot(p, q), Dot(p, p) - r * r, tlo, thi))
        {
          add(a[ax] + tlo, a[ax] + thi);
        }
      }
      if (!any)
      {
        return false;
      }
      t0 = lo;
      t1 = hi;
      return true;
    }
  }
  return false;
}

} // namespace confocal::filters
