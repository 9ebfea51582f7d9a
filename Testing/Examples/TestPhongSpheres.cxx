// Tests of the Phong ray tracer of Fig. 5 (Examples/PhongSpheres): ray/sphere roots against the
// closed form, pixels against eq. 1 evaluated here from the geometry (own vectors, own eq. 1, own
// shadow test: nothing of the tracer's code path), reflections on configurations where the
// reflected rays' hit points are known by hand, the depth model, grazing rays, determinism, bad
// parameters, and the phong-spheres program.
#include "confocalPhongScene.h"
#include "confocalPhongTracer.h"
#include "confocalRayIntersection.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using confocal::PhongScene;
using confocal::PhongTracer;
using confocal::Ray;
using confocal::Vec3;
using confocal::rendering::PhongLight;
using confocal::rendering::PhongMaterial;
using confocal::rendering::ViewParameters;

namespace
{
constexpr double Pi = 3.14159265358979323846;

// The oracle's own 3-vectors, so that no arithmetic of the tracer's is reused.
struct H3
{
  double x, y, z;
};
H3 operator+(H3 a, H3 b)
{
  return { a.x + b.x, a.y + b.y, a.z + b.z };
}
H3 operator-(H3 a, H3 b)
{
  return { a.x - b.x, a.y - b.y, a.z - b.z };
}
H3 operator*(double s, H3 a)
{
  return { s * a.x, s * a.y, s * a.z };
}
double dot(H3 a, H3 b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
double length(H3 a)
{
  return std::sqrt(dot(a, a));
}
H3 unit(H3 a)
{
  return (1.0 / length(a)) * a;
}
Vec3 ToVec3(H3 a)
{
  return Vec3(a.x, a.y, a.z);
}

struct HandLight
{
  H3 Position;
  double Intensity;
};
struct HandMaterial
{
  double a, d, s, h, Ia;
};
struct HandBall
{
  H3 Centre;
  double Radius;
};

// Eq. 1 as printed in the paper, for the lights flagged visible:
// I = a Ia + sum (L.N) I_m d + sum (V.(2 (N.L) N - L))^h I_m s, the cosines clamped at 0.
double Eq1(H3 p, H3 n, H3 v, const std::vector<HandLight>& lights, const std::vector<bool>& visible,
  const HandMaterial& m)
{
  double intensity = m.a * m.Ia;
  for (std::size_t k = 0; k < lights.size(); ++k)
  {
    if (!visible[k])
    {
      continue;
    }
    const H3 l = unit(lights[k].Position - p);
    const double nl = dot(n, l);
    if (nl <= 0.0)
    {
      continue;
    }
    intensity += nl * lights[k].Intensity * m.d;
    const double vr = dot(v, 2.0 * nl * n - l);
    if (vr > 0.0)
    {
      intensity += std::pow(vr, m.h) * lights[k].Intensity * m.s;
    }
  }
  return intensity;
}

// The distance from c to the segment [p, q].
double SegmentDistance(H3 p, H3 q, H3 c)
{
  const H3 pq = q - p;
  const double u = std::clamp(dot(c - p, pq) / dot(pq, pq), 0.0, 1.0);
  return length(p + u * pq - c);
}

// Which lights reach p on ball `self`: no other ball meets the segment to the light. `margin`
// receives the smallest |distance - radius| seen (how clear-cut the decision is).
std::vector<bool> Visibility(H3 p, const std::vector<HandLight>& lights,
  const std::vector<HandBall>& balls, std::size_t self, double& margin)
{
  std::vector<bool> visible(lights.size(), true);
  for (std::size_t k = 0; k < lights.size(); ++k)
  {
    for (std::size_t b = 0; b < balls.size(); ++b)
    {
      if (b == self)
      {
        continue; // a convex ball cannot shadow its own lit side; its dark side gets L.N <= 0
      }
      const double distance = SegmentDistance(p, lights[k].Position, balls[b].Centre);
      margin = std::min(margin, std::abs(distance - balls[b].Radius));
      if (distance < balls[b].Radius)
      {
        visible[k] = false;
      }
    }
  }
  return visible;
}

PhongMaterial Material(const HandMaterial& m)
{
  PhongMaterial material;
  material.Ambient = m.a;
  material.Diffuse = m.d;
  material.Specular = m.s;
  material.Shininess = m.h;
  material.AmbientIntensity = m.Ia;
  return material;
}

// The caption's big ball, with h = 10 and Ia = 0.3.
const HandMaterial BigBall{ 0.1, 0.2, 0.7, 10.0, 0.3 };
const HandMaterial SecondBall{ 0.1, 0.3, 0.6, 10.0, 0.3 };

PhongScene MakeScene(const std::vector<HandBall>& balls, const std::vector<HandMaterial>& materials,
  const std::vector<HandLight>& lights, double background)
{
  PhongScene scene;
  for (std::size_t b = 0; b < balls.size(); ++b)
  {
    scene.Spheres.push_back({ ToVec3(balls[b].Centre), balls[b].Radius, Material(materials[b]) });
  }
  for (const HandLight& light : lights)
  {
    scene.Lights.push_back({ ToVec3(light.Position), light.Intensity, true });
  }
  scene.Background = background;
  return scene;
}

// Looking down -z from (0, 0, 10) at the origin, view-up +y.
ViewParameters FrontView(double angle = 30.0)
{
  ViewParameters view;
  view.Position = Vec3(0.0, 0.0, 10.0);
  view.FocalPoint = Vec3(0.0, 0.0, 0.0);
  view.ViewUp = Vec3(0.0, 1.0, 0.0);
  view.ViewAngle = angle;
  return view;
}

// The pinhole model of FrontView written out: the unit direction through the centre of column
// i, row r (row 0 at the top) of a w x h picture.
H3 FrontViewDirection(int i, int r, int w, int h, double angle)
{
  const double t = std::tan(angle * Pi / 360.0);
  const double x = (2.0 * (i + 0.5) / w - 1.0) * t * w / h;
  const double y = (1.0 - 2.0 * (r + 0.5) / h) * t;
  return unit({ x, y, -1.0 });
}

double At(const std::vector<float>& picture, int w, int i, int r)
{
  return static_cast<double>(picture[static_cast<std::size_t>(r) * w + i]);
}
} // namespace

// ---------------------------------------------------------------------------------------------
// Ray/sphere and ray/plane intersection.

TEST(PhongSpheresIntersection, RootsOfAnAxisRay)
{
  // From (0, 0, -5) along +z through the unit sphere at the origin: t = 4 and 6.
  double t0 = 0.0, t1 = 0.0;
  const Ray ray{ Vec3(0.0, 0.0, -5.0), Vec3(0.0, 0.0, 1.0) };
  ASSERT_TRUE(confocal::SphereRoots(ray, Vec3(), 1.0, t0, t1));
  EXPECT_EQ(t0, 4.0);
  EXPECT_EQ(t1, 6.0);
  EXPECT_EQ(confocal::NearestSphereHit(ray, Vec3(), 1.0), 4.0);
  // From the inside the exit is the nearest hit; a sphere behind the origin is not hit.
  const Ray inside{ Vec3(0.0, 0.0, 0.5), Vec3(0.0, 0.0, 1.0) };
  EXPECT_EQ(confocal::NearestSphereHit(inside, Vec3(), 1.0), 0.5);
  const Ray away{ Vec3(0.0, 0.0, 5.0), Vec3(0.0, 0.0, 1.0) };
  ASSERT_TRUE(confocal::SphereRoots(away, Vec3(), 1.0, t0, t1));
  EXPECT_EQ(t0, -6.0);
  EXPECT_EQ(t1, -4.0);
  EXPECT_TRUE(std::isinf(confocal::NearestSphereHit(away, Vec3(), 1.0)));
  // A line passing at distance 1.5 misses.
  const Ray miss{ Vec3(1.5, 0.0, -5.0), Vec3(0.0, 0.0, 1.0) };
  EXPECT_FALSE(confocal::SphereRoots(miss, Vec3(), 1.0, t0, t1));
  EXPECT_TRUE(std::isinf(confocal::NearestSphereHit(miss, Vec3(), 1.0)));
}

TEST(PhongSpheresIntersection, RootsMatchTheClosedFormForRandomRays)
{
  // t = -b -+ sqrt(b^2 - c), b = (O - C).D, c = |O - C|^2 - r^2, in long double.
  std::mt19937_64 random(20240601);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0), radius(0.05, 4.0);
  int hits = 0, misses = 0;
  for (int n = 0; n < 20000; ++n)
  {
    const Vec3 o(coordinate(random), coordinate(random), coordinate(random));
    const Vec3 c(coordinate(random), coordinate(random), coordinate(random));
    const double r = radius(random);
    // Aim near the centre, so that about half the rays hit.
    const Vec3 target =
      c + Vec3(coordinate(random), coordinate(random), coordinate(random)) * (1.5 * r / 10.0);
    const Vec3 d = confocal::Normalized(target - o);
    const long double fx = o[0] - c[0], fy = o[1] - c[1], fz = o[2] - c[2];
    const long double b = fx * d[0] + fy * d[1] + fz * d[2];
    const long double cc = fx * fx + fy * fy + fz * fz - static_cast<long double>(r) * r;
    const long double disc = b * b - cc;
    double t0 = 0.0, t1 = 0.0;
    const bool hit = confocal::SphereRoots(Ray{ o, d }, c, r, t0, t1);
    const long double scale = 1.0L + std::abs(b);
    if (disc > 1e-9L * scale * scale)
    {
      ASSERT_TRUE(hit) << n;
      const long double root = std::sqrt(disc);
      EXPECT_NEAR(t0, static_cast<double>(-b - root), 1e-12 * static_cast<double>(scale)) << n;
      EXPECT_NEAR(t1, static_cast<double>(-b + root), 1e-12 * static_cast<double>(scale)) << n;
      ++hits;
    }
    else if (disc < -1e-9L * scale * scale)
    {
      EXPECT_FALSE(hit) << n;
      ++misses;
    }
  }
  EXPECT_GT(hits, 5000);
  EXPECT_GT(misses, 5000);
}

TEST(PhongSpheresIntersection, SmallFarSphereKeepsItsChord)
{
  // A ball of radius 1e-3 at distance 1e4, a ray 0.6e-3 off its centre: t = 1e4 -+ 0.8e-3.
  // b^2 - c would subtract two numbers near 1e8 (ulp 1.5e-8) to get 6.4e-7; the perpendicular
  // form keeps the chord 1.6e-3 to a few ulps.
  const Ray ray{ Vec3(0.6e-3, 0.0, 0.0), Vec3(0.0, 0.0, 1.0) };
  double t0 = 0.0, t1 = 0.0;
  ASSERT_TRUE(confocal::SphereRoots(ray, Vec3(0.0, 0.0, 1e4), 1e-3, t0, t1));
  EXPECT_NEAR(t0, 1e4 - 0.8e-3, 1e-11);
  EXPECT_NEAR(t1, 1e4 + 0.8e-3, 1e-11);
  EXPECT_NEAR(t1 - t0, 1.6e-3, 1e-11);
}

TEST(PhongSpheresIntersection, TangentAndGrazingRaysGiveNoNaN)
{
  // Exactly tangent: one double root at t = 5.
  double t0 = 0.0, t1 = 0.0;
  ASSERT_TRUE(
    confocal::SphereRoots(Ray{ Vec3(1.0, 0.0, -5.0), Vec3(0.0, 0.0, 1.0) }, Vec3(), 1.0, t0, t1));
  EXPECT_EQ(t0, 5.0);
  EXPECT_EQ(t1, 5.0);
  // Tangent at the origin of the ray: t = 0, not a hit at t > 0.
  ASSERT_TRUE(
    confocal::SphereRoots(Ray{ Vec3(1.0, 0.0, 0.0), Vec3(0.0, 0.0, 1.0) }, Vec3(), 1.0, t0, t1));
  EXPECT_EQ(t0, 0.0);
  EXPECT_EQ(t1, 0.0);
  EXPECT_TRUE(std::isinf(
    confocal::NearestSphereHit(Ray{ Vec3(1.0, 0.0, 0.0), Vec3(0.0, 0.0, 1.0) }, Vec3(), 1.0)));
  // Lines a few ulps inside and outside the tangent, in many directions: a hit is finite and
  // on the sphere, a miss is a miss; never NaN.
  for (int k = 0; k < 360; ++k)
  {
    const double phi = k * Pi / 180.0;
    const Vec3 d = confocal::Normalized(Vec3(std::cos(phi), std::sin(phi), 0.3));
    const Vec3 side = confocal::Normalized(confocal::Cross(d, Vec3(0.2, -0.5, 1.0)));
    for (double offset = -1e-12; offset <= 1e-12; offset += 2.5e-13)
    {
      const Vec3 o = (1.0 + offset) * side - 7.0 * d;
      const double t = confocal::NearestSphereHit(Ray{ o, d }, Vec3(), 1.0);
      ASSERT_FALSE(std::isnan(t));
      if (std::isfinite(t))
      {
        EXPECT_NEAR(confocal::Norm(o + t * d), 1.0, 1e-9);
      }
    }
  }
}

TEST(PhongSpheresIntersection, PlaneAndMirror)
{
  const Vec3 d = confocal::Normalized(Vec3(1.0, -2.0, 0.5));
  const Ray ray{ Vec3(1.0, 3.0, 2.0), d };
  const double t = confocal::NearestPlaneHit(ray, Vec3(0.0, 1.0, 0.0), 0.0);
  EXPECT_NEAR(t, 3.0 * std::sqrt(1.0 + 4.0 + 0.25) / 2.0, 1e-14);
  EXPECT_TRUE(std::isinf(confocal::NearestPlaneHit(ray, Vec3(0.0, 1.0, 0.0), 5.0))); // behind
  EXPECT_TRUE(std::isinf(confocal::NearestPlaneHit(
    Ray{ Vec3(0.0, 1.0, 0.0), Vec3(1.0, 0.0, 0.0) }, Vec3(0.0, 1.0, 0.0), 0.0))); // parallel
  const Vec3 r = confocal::Reflect(Vec3(0.6, -0.8, 0.0), Vec3(0.0, 1.0, 0.0));
  EXPECT_EQ(r[0], 0.6);
  EXPECT_EQ(r[1], 0.8);
  EXPECT_EQ(r[2], 0.0);
}

// ---------------------------------------------------------------------------------------------
// Depth 1: eq. 1 with shadows, no reflection.

namespace
{
// One big ball at the origin, three lights, and an occluder between the centre pixel's point
// (0, 0, 1) and light 2.
const std::vector<HandLight> ThreeLights{ { { 0.0, 0.0, 20.0 }, 0.25 }, { { 4.0, 0.0, 4.0 }, 0.25 },
  { { 0.0, -3.0, 5.0 }, 0.2 } };
const HandBall Ball{ { 0.0, 0.0, 0.0 }, 1.0 };
const HandBall Occluder{ { 2.0, 0.0, 2.5 }, 0.5 };
}

TEST(PhongSpheresPixels, CentrePixelByHand)
{
  // 101 x 101 pixels: the centre of pixel (50, 50) is on the axis, the ray is (0, 0, -1) and
  // meets the ball at P = (0, 0, 1) with N = V = (0, 0, 1). For each light, L.N = V.R:
  //   light 1 at (0, 0, 20):  L = (0, 0, 1),          L.N = 1:   0.25 (0.2 + 0.7)
  //   light 2 at (4, 0, 4):   L = (4, 0, 3) / 5,      L.N = 0.6: 0.25 (0.6 * 0.2 + 0.6^10 * 0.7)
  //   light 3 at (0, -3, 5):  L = (0, -3, 4) / 5,     L.N = 0.8: 0.2 (0.8 * 0.2 + 0.8^10 * 0.7)
  // plus a Ia = 0.1 * 0.3.
  const double ambient = 0.03;
  const double light1 = 0.225;
  const double light2 = 0.03 + 0.0060466176 * 0.175;
  const double light3 = 0.032 + 0.1073741824 * 0.14;
  for (const bool occluded : { false, true })
  {
    std::vector<HandBall> balls{ Ball };
    std::vector<HandMaterial> materials{ BigBall };
    if (occluded)
    {
      balls.push_back(Occluder);
      materials.push_back(SecondBall);
    }
    const PhongTracer tracer(MakeScene(balls, materials, ThreeLights, 0.125));
    const std::vector<float> picture =
      confocal::RenderPicture(tracer, FrontView(), 101, 101, /*depth=*/1);
    const double expected = ambient + light1 + (occluded ? 0.0 : light2) + light3;
    EXPECT_NEAR(At(picture, 101, 50, 50), expected, 2e-8) << "occluded " << occluded;
    EXPECT_NEAR(
      tracer.Trace(Ray{ Vec3(0.0, 0.0, 10.0), Vec3(0.0, 0.0, -1.0) }, 1), expected, 1e-15);
    // The corner pixels see past the ball (tan 15 deg * 10 = 2.7 > 1): the background.
    EXPECT_EQ(At(picture, 101, 0, 0), 0.125);
    EXPECT_EQ(At(picture, 101, 100, 100), 0.125);
  }
}

TEST(PhongSpheresPixels, EveryPixelOfTwoBallsByHand)
{
  // Every pixel of a 61 x 45 depth-1 picture: the primary ray by the pinhole model, its nearest
  // root by the quadratic formula, N = (P - C) / r, V = -D, shadows by segment-ball distance,
  // eq. 1 by Eq1(). Pixels whose ray or shadow ray grazes a ball within 1e-9 are skipped.
  const std::vector<HandBall> balls{ Ball, Occluder };
  const std::vector<HandMaterial> materials{ BigBall, SecondBall };
  const PhongTracer tracer(MakeScene(balls, materials, ThreeLights, 0.125));
  const int w = 61, h = 45;
  const double angle = 30.0;
  const std::vector<float> picture = confocal::RenderPicture(tracer, FrontView(angle), w, h, 1);
  const H3 eye{ 0.0, 0.0, 10.0 };
  int checked = 0, shadowed = 0, background = 0;
  for (int r = 0; r < h; ++r)
  {
    for (int i = 0; i < w; ++i)
    {
      const H3 d = FrontViewDirection(i, r, w, h, angle);
      double nearest = std::numeric_limits<double>::infinity(), margin = 1.0;
      std::size_t which = 0;
      for (std::size_t b = 0; b < balls.size(); ++b)
      {
        const H3 f = eye - balls[b].Centre;
        const double bb = dot(f, d),
                     disc = bb * bb - (dot(f, f) - balls[b].Radius * balls[b].Radius);
        margin = std::min(margin, std::abs(disc));
        if (disc > 0.0 && -bb - std::sqrt(disc) > 0.0 && -bb - std::sqrt(disc) < nearest)
        {
          nearest = -bb - std::sqrt(disc);
          which = b;
        }
      }
      double expected = 0.125;
      if (std::isfinite(nearest))
      {
        const H3 p = eye + nearest * d;
        const H3 n = (1.0 / balls[which].Radius) * (p - balls[which].Centre);
        const std::vector<bool> visible = Visibility(p, ThreeLights, balls, which, margin);
        shadowed += std::count(visible.begin(), visible.end(), false) > 0;
        expected = Eq1(p, n, -1.0 * d, ThreeLights, visible, materials[which]);
      }
      else
      {
        ++background;
      }
      if (margin < 1e-9)
      {
        continue;
      }
      ASSERT_NEAR(At(picture, w, i, r), expected, 1e-7) << "pixel " << i << ", " << r;
      ++checked;
    }
  }
  EXPECT_GT(checked, w * h - 10);
  EXPECT_GT(shadowed, 20); // the occluder's shadow falls on the big ball
  EXPECT_GT(background, 100);
}

TEST(PhongSpheresPixels, FloorSquaresByHand)
{
  // The floor y = 0 in unit squares; a ray straight down at (x, 2, z) meets it at (x, 0, z) with
  // N = V = (0, 1, 0). A light at (x, 5, z + 4): L = (0, 5, 4) / sqrt(41), L.N = V.R = 5/sqrt(41).
  PhongScene scene;
  scene.HasFloor = true;
  scene.Floor.Light = Material({ 0.6, 0.5, 0.15, 10.0, 0.3 });
  scene.Floor.Dark = Material({ 0.25, 0.25, 0.15, 10.0, 0.3 });
  scene.Background = 0.5;
  const double g = 5.0 / std::sqrt(41.0);
  const auto eq1 = [g](double a, double d, double s)
  { return a * 0.3 + g * 0.25 * d + std::pow(g, 10.0) * 0.25 * s; };
  const struct
  {
    double x, z;
    bool light;
  } cases[] = { { 0.25, 0.25, true }, { 1.25, 0.25, false }, { -0.25, 0.25, false },
    { -0.25, -0.75, true }, { 3.5, 8.5, false } };
  for (const auto& c : cases)
  {
    scene.Lights = { { Vec3(c.x, 5.0, c.z + 4.0), 0.25, true } };
    const PhongTracer tracer(scene);
    const double expected = c.light ? eq1(0.6, 0.5, 0.15) : eq1(0.25, 0.25, 0.15);
    EXPECT_NEAR(tracer.Trace(Ray{ Vec3(c.x, 2.0, c.z), Vec3(0.0, -1.0, 0.0) }, 1), expected, 1e-15)
      << c.x << ", " << c.z;
    // From below, lit from below: the floor has two sides.
    scene.Lights = { { Vec3(c.x, -5.0, c.z + 4.0), 0.25, true } };
    const PhongTracer below(scene);
    EXPECT_NEAR(below.Trace(Ray{ Vec3(c.x, -2.0, c.z), Vec3(0.0, 1.0, 0.0) }, 1), expected, 1e-15);
    // Seen from above, lit from below: ambient only.
    EXPECT_NEAR(below.Trace(Ray{ Vec3(c.x, 2.0, c.z), Vec3(0.0, -1.0, 0.0) }, 1),
      (c.light ? 0.6 : 0.25) * 0.3, 1e-15);
  }
}

// ---------------------------------------------------------------------------------------------
// Reflection: depth 2 and beyond.

TEST(PhongSpheresReflection, TwoFacingBallsDepthZeroToSix)
{
  // Ball A at the origin, ball B at (0, 0, 20), the eye at (0, 0, 10) between them looking at A.
  // The centre pixel meets A at P = (0, 0, 1) (N = V = +z), the mirror ray goes back through the
  // eye to Q = (0, 0, 19) on B (N = V = -z), and from there back to P: the path alternates
  // P, Q, P, ... with the weights 1, sA, sA sB, sA^2 sB, ... Lights at (0, 6, 10) and (5, 0, 10)
  // see P and Q at the same angles: L.N = V.R = 9 / sqrt(117) and 9 / sqrt(106).
  const std::vector<HandLight> lights{ { { 0.0, 6.0, 10.0 }, 0.25 }, { { 5.0, 0.0, 10.0 }, 0.2 } };
  const std::vector<HandBall> balls{ { { 0.0, 0.0, 0.0 }, 1.0 }, { { 0.0, 0.0, 20.0 }, 1.0 } };
  const HandMaterial a = BigBall, b = SecondBall;
  const double g1 = 9.0 / std::sqrt(117.0), g2 = 9.0 / std::sqrt(106.0);
  const auto eq1 = [&](const HandMaterial& m)
  {
    return m.a * m.Ia + 0.25 * (g1 * m.d + std::pow(g1, m.h) * m.s) +
      0.2 * (g2 * m.d + std::pow(g2, m.h) * m.s);
  };
  const double ea = eq1(a), eb = eq1(b);
  // The same through Eq1() from the vectors, as a check of the hand algebra.
  const std::vector<bool> all{ true, true };
  ASSERT_NEAR(ea, Eq1({ 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, 1 }, lights, all, a), 1e-15);
  ASSERT_NEAR(eb, Eq1({ 0, 0, 19 }, { 0, 0, -1 }, { 0, 0, -1 }, lights, all, b), 1e-15);

  const PhongTracer tracer(MakeScene(balls, { a, b }, lights, 0.125));
  double expected = 0.0, weight = 1.0;
  for (int depth = 0; depth <= 6; ++depth)
  {
    const std::vector<float> picture =
      confocal::RenderPicture(tracer, FrontView(), 101, 101, depth);
    EXPECT_NEAR(At(picture, 101, 50, 50), expected, 2e-8) << "depth " << depth;
    const bool onA = depth % 2 == 0; // the surface met by the next interaction
    expected += weight * (onA ? ea : eb);
    weight *= onA ? a.s : b.s;
  }
  // Depth 2 in words: E_A + sA E_B.
  EXPECT_NEAR(
    tracer.Trace(Ray{ Vec3(0.0, 0.0, 10.0), Vec3(0.0, 0.0, -1.0) }, 2), ea + a.s * eb, 1e-15);
  EXPECT_NEAR(tracer.Trace(Ray{ Vec3(0.0, 0.0, 10.0), Vec3(0.0, 0.0, -1.0) }, 5),
    ea * (1.0 + a.s * b.s + a.s * a.s * b.s * b.s) + a.s * eb * (1.0 + a.s * b.s), 1e-15);
}

TEST(PhongSpheresReflection, MirrorRayThatLeavesTheSceneBringsTheBackground)
{
  // One ball: at depth 2 the centre pixel's mirror ray (0, 0, 1) meets nothing: E + s B.
  const PhongTracer tracer(MakeScene({ Ball }, { BigBall }, ThreeLights, 0.125));
  const std::vector<bool> all{ true, true, true };
  const double e = Eq1({ 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, 1 }, ThreeLights, all, BigBall);
  for (const int depth : { 2, 3, 5 })
  {
    const std::vector<float> picture =
      confocal::RenderPicture(tracer, FrontView(), 101, 101, depth);
    EXPECT_NEAR(At(picture, 101, 50, 50), e + 0.7 * 0.125, 2e-8) << depth;
  }
}

TEST(PhongSpheresReflection, ObliqueMirrorRay)
{
  // A ray down -z at x = sin 22.5 deg meets the unit ball at P = (sin t, 0, cos t), t = 22.5 deg;
  // N = P and the mirror direction is D' = (sin 2t, 0, cos 2t) = (1, 0, 1) / sqrt 2. Ball B of
  // radius 1 centred at P + 5 D' is met at Q = P + 4 D' head-on (N = V = -D'), and its mirror
  // ray -D' goes back to P, now seen from V = D'.
  const double t = Pi / 8.0;
  const H3 p{ std::sin(t), 0.0, std::cos(t) };
  const H3 dr = unit({ 1.0, 0.0, 1.0 });
  const H3 q = p + 4.0 * dr;
  const std::vector<HandBall> balls{ { { 0.0, 0.0, 0.0 }, 1.0 }, { p + 5.0 * dr, 1.0 } };
  const std::vector<HandLight> lights{ { { 0.0, 8.0, 8.0 }, 0.25 }, { { 0.0, 6.0, 0.0 }, 0.25 },
    { { 3.0, -4.0, 9.0 }, 0.2 } };
  const std::vector<HandMaterial> materials{ BigBall, SecondBall };
  double margin = 1.0;
  const std::vector<bool> atP = Visibility(p, lights, balls, 0, margin);
  const std::vector<bool> atQ = Visibility(q, lights, balls, 1, margin);
  ASSERT_GT(margin, 1e-3);
  const double eP = Eq1(p, p, { 0.0, 0.0, 1.0 }, lights, atP, BigBall);
  const double eQ = Eq1(q, -1.0 * dr, -1.0 * dr, lights, atQ, SecondBall);
  const double eP2 = Eq1(p, p, dr, lights, atP, BigBall);
  // Each surface has at least one light in front of it, so the test sees diffuse light there.
  ASSERT_GT(eP, BigBall.a * BigBall.Ia + 0.01);
  ASSERT_GT(eQ, SecondBall.a * SecondBall.Ia + 0.01);

  const PhongTracer tracer(MakeScene(balls, materials, lights, 0.125));
  const Ray primary{ Vec3(std::sin(t), 0.0, 10.0), Vec3(0.0, 0.0, -1.0) };
  EXPECT_NEAR(tracer.Trace(primary, 1), eP, 1e-14);
  EXPECT_NEAR(tracer.Trace(primary, 2), eP + 0.7 * eQ, 1e-14);
  EXPECT_NEAR(tracer.Trace(primary, 3), eP + 0.7 * eQ + 0.7 * 0.6 * eP2, 1e-13);
}

// ---------------------------------------------------------------------------------------------
// The Fig. 5 scene: the depth model, grazing rays, determinism.

TEST(PhongSpheresFigure5, TheCaptionsNumbers)
{
  const PhongScene scene = confocal::Figure5Scene();
  ASSERT_EQ(scene.Spheres.size(), 5u);
  ASSERT_EQ(scene.Lights.size(), 3u);
  EXPECT_EQ(scene.Lights[0].Intensity, 0.25);
  EXPECT_EQ(scene.Lights[1].Intensity, 0.25);
  EXPECT_EQ(scene.Lights[2].Intensity, 0.2);
  const double sda[5][3] = { { 0.7, 0.2, 0.1 }, { 0.8, 0.15, 0.05 }, { 0.6, 0.3, 0.1 },
    { 0.4, 0.4, 0.2 }, { 0.1, 0.4, 0.5 } };
  for (int k = 0; k < 5; ++k)
  {
    const PhongMaterial& m = scene.Spheres[k].Material;
    EXPECT_EQ(m.Specular, sda[k][0]) << k;
    EXPECT_EQ(m.Diffuse, sda[k][1]) << k;
    EXPECT_EQ(m.Ambient, sda[k][2]) << k;
    EXPECT_EQ(m.AmbientIntensity, 0.3) << k;
  }
  // The big one first, the smaller ones from the left.
  for (int k = 1; k < 5; ++k)
  {
    EXPECT_LT(scene.Spheres[k].Radius, scene.Spheres[0].Radius);
    if (k > 1)
    {
      EXPECT_LT(scene.Spheres[k - 1].Centre[0], scene.Spheres[k].Centre[0]);
    }
  }
}

TEST(PhongSpheresFigure5, DepthZeroIsBlackAndDeeperOnlyAdds)
{
  // T(., 0) = 0; every term of T is >= 0, so depth k + 1 >= depth k pixel by pixel; an extra
  // level adds at most the path weight (products of s <= 0.8) times the largest E + B.
  const PhongTracer tracer(confocal::Figure5Scene());
  const int w = 80, h = 60;
  std::vector<std::vector<float>> pictures;
  for (int depth = 0; depth <= 6; ++depth)
  {
    pictures.push_back(confocal::RenderPicture(tracer, confocal::Figure5View(), w, h, depth, 2));
  }
  EXPECT_TRUE(
    std::all_of(pictures[0].begin(), pictures[0].end(), [](float v) { return v == 0.0f; }));
  for (int depth = 1; depth <= 6; ++depth)
  {
    int changed = 0;
    for (std::size_t k = 0; k < pictures[0].size(); ++k)
    {
      const double step = static_cast<double>(pictures[depth][k] - pictures[depth - 1][k]);
      ASSERT_GE(step, 0.0) << "depth " << depth << ", pixel " << k;
      ASSERT_LE(step, std::pow(0.8, depth - 1) * 1.2) << "depth " << depth << ", pixel " << k;
      changed += step > 0.0;
    }
    // Every pixel meets a surface or the sky at depth 1; at depth 2 the floor and the balls
    // mirror; rays trapped between the balls and the floor still change at depth 6 (for 80 x 60:
    // 4800, 4010, 1362, 612, 256, 160 pixels).
    EXPECT_GT(changed, depth == 1 ? w * h - 1 : (depth == 2 ? w * h / 2 : w * h / 100))
      << "depth " << depth;
  }
  // Depth 1 needs no reflection: a scene without mirrors (s = 0) is the same at depth 1 and 5.
  PhongScene matte = confocal::Figure5Scene();
  for (confocal::Sphere& ball : matte.Spheres)
  {
    ball.Material.Specular = 0.0;
  }
  matte.Floor.Light.Specular = matte.Floor.Dark.Specular = 0.0;
  const PhongTracer matteTracer(matte);
  EXPECT_EQ(confocal::RenderPicture(matteTracer, confocal::Figure5View(), w, h, 1),
    confocal::RenderPicture(matteTracer, confocal::Figure5View(), w, h, 5));
}

TEST(PhongSpheresFigure5, GrazingRaysAreFinite)
{
  const PhongTracer tracer(confocal::Figure5Scene());
  // Rays tangent to each ball, a few ulps either side, in many directions; depth 5.
  for (const confocal::Sphere& ball : tracer.GetScene().Spheres)
  {
    for (int k = 0; k < 72; ++k)
    {
      const double phi = k * Pi / 36.0;
      const Vec3 d = confocal::Normalized(Vec3(std::cos(phi), -0.2, std::sin(phi)));
      const Vec3 side = confocal::Normalized(confocal::Cross(d, Vec3(0.3, 1.0, -0.1)));
      for (const double offset : { -1e-13, -1e-15, 0.0, 1e-15, 1e-13 })
      {
        const Ray ray{ ball.Centre + (ball.Radius * (1.0 + offset)) * side - 9.0 * d, d };
        const double value = tracer.Trace(ray, 5);
        ASSERT_TRUE(std::isfinite(value)) << phi << " " << offset;
        ASSERT_GE(value, 0.0);
      }
    }
  }
  // The whole picture, also at the balls' silhouettes.
  const std::vector<float> picture =
    confocal::RenderPicture(tracer, confocal::Figure5View(), 160, 120, 5, 2);
  EXPECT_TRUE(std::all_of(
    picture.begin(), picture.end(), [](float v) { return std::isfinite(v) && v >= 0.0f; }));
}

TEST(PhongSpheresFigure5, TheSamePictureForAnyThreadsAndRowRanges)
{
  const PhongTracer tracer(confocal::Figure5Scene());
  const ViewParameters view = confocal::Figure5View();
  const int w = 64, h = 48;
  const std::vector<float> one = confocal::RenderPicture(tracer, view, w, h, 5, 1);
  EXPECT_EQ(one, confocal::RenderPicture(tracer, view, w, h, 5, 1));
  EXPECT_EQ(one, confocal::RenderPicture(tracer, view, w, h, 5, 2));
  EXPECT_EQ(one, confocal::RenderPicture(tracer, view, w, h, 5, 3));
  // RenderRows over uneven ranges gives the same rows.
  const confocal::rendering::RayCamera camera(view, w, h);
  std::vector<float> pieces(one.size());
  for (const auto& range : { std::pair<int, int>(0, 7), { 7, 8 }, { 8, 40 }, { 40, 48 } })
  {
    tracer.RenderRows(camera, w, h, 5, range.first, range.second,
      pieces.data() + static_cast<std::size_t>(range.first) * w);
  }
  EXPECT_EQ(one, pieces);
}

TEST(PhongSpheresFigure5, SupersamplingAveragesTheFinerPicture)
{
  // samples = 3 is the 3 times finer picture averaged over 3 x 3 blocks.
  const PhongTracer tracer(confocal::Figure5Scene());
  const ViewParameters view = confocal::Figure5View();
  const int w = 40, h = 30, k = 3;
  const std::vector<float> coarse = confocal::RenderPicture(tracer, view, w, h, 5, 2, k);
  const std::vector<float> fine = confocal::RenderPicture(tracer, view, w * k, h * k, 5, 2, 1);
  for (int r = 0; r < h; ++r)
  {
    for (int i = 0; i < w; ++i)
    {
      double sum = 0.0;
      for (int b = 0; b < k; ++b)
      {
        for (int a = 0; a < k; ++a)
        {
          sum += At(fine, w * k, i * k + a, r * k + b);
        }
      }
      ASSERT_NEAR(At(coarse, w, i, r), sum / (k * k), 1e-7) << i << ", " << r;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Bad parameters.

TEST(PhongSpheresErrors, BadScenesAndViewsAreRefused)
{
  const auto refused = [](const PhongScene& scene, const std::string& words)
  {
    try
    {
      PhongTracer tracer(scene);
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted a scene that should say '" << words << "'";
  };
  const PhongScene good = confocal::Figure5Scene();
  EXPECT_TRUE(confocal::ValidateScene(good).empty());
  PhongScene bad = good;
  bad.Spheres[2].Radius = 0.0;
  refused(bad, "ball 2");
  bad = good;
  bad.Spheres[1].Centre[0] = std::numeric_limits<double>::quiet_NaN();
  refused(bad, "ball 1");
  bad = good;
  bad.Spheres[0].Material.Specular = 1.5;
  refused(bad, "[0, 1]");
  bad = good;
  bad.Spheres[0].Material.Shininess = -1.0;
  refused(bad, "shininess");
  bad = good;
  bad.Floor.Square = 0.0;
  refused(bad, "floor");
  bad = good;
  bad.Lights[1].Intensity = -0.25;
  refused(bad, "light 1");
  bad = good;
  bad.Lights[0].Positional = false;
  bad.Lights[0].Vector = Vec3();
  refused(bad, "direction");
  bad = good;
  bad.Lights.resize(confocal::MaximumNumberOfLights + 1, good.Lights[0]);
  refused(bad, "at most");
  bad = good;
  bad.Background = std::numeric_limits<double>::infinity();
  refused(bad, "background");

  const PhongTracer tracer(good);
  ViewParameters inside = confocal::Figure5View();
  inside.Position = good.Spheres[3].Centre;
  EXPECT_THROW(confocal::RenderPicture(tracer, inside, 8, 8, 5), std::invalid_argument);
  ViewParameters degenerate = confocal::Figure5View();
  degenerate.FocalPoint = degenerate.Position;
  EXPECT_THROW(confocal::RenderPicture(tracer, degenerate, 8, 8, 5), std::invalid_argument);
  EXPECT_THROW(
    confocal::RenderPicture(tracer, confocal::Figure5View(), 0, 8, 5), std::invalid_argument);
  EXPECT_THROW(
    confocal::RenderPicture(tracer, confocal::Figure5View(), 8, 8, 5, 1, 0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// The program.

namespace
{
int RunProgram(const std::string& arguments, std::string* output = nullptr)
{
  // One log per test: CTest runs the tests of this file in parallel processes.
  const std::string log = std::string(CONFOCAL_TEST_TEMP_DIR) + "/phong-spheres-" +
    ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".log";
  const std::string command =
    std::string("\"") + PHONG_SPHERES_EXECUTABLE + "\" " + arguments + " > \"" + log + "\" 2>&1";
  const int status = std::system(command.c_str());
  if (output)
  {
    std::ifstream in(log);
    std::ostringstream text;
    text << in.rdbuf();
    *output = text.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool Exists(const std::string& file)
{
  return std::ifstream(file).good();
}
}

TEST(PhongSpheresProgram, WritesThePictureTheKernelRenders)
{
  const std::string png = std::string(CONFOCAL_TEST_TEMP_DIR) + "/phong-spheres-test.png";
  const std::string tif = std::string(CONFOCAL_TEST_TEMP_DIR) + "/phong-spheres-test.tif";
  std::remove(png.c_str());
  std::remove(tif.c_str());
  std::string output;
  ASSERT_EQ(RunProgram("-o \"" + png + "\" --size 40x30 --depth 5 --threads 2", &output), 0)
    << output;
  ASSERT_EQ(RunProgram("--output=\"" + tif + "\" --size 40x30 --samples 2", &output), 0) << output;
  const PhongTracer tracer(confocal::Figure5Scene());
  const std::vector<float> expected[2] = { confocal::RenderPicture(
                                             tracer, confocal::Figure5View(), 40, 30, 5, 1, 1),
    confocal::RenderPicture(tracer, confocal::Figure5View(), 40, 30, 5, 1, 2) };
  const std::string files[2] = { png, tif };
  const double scales[2] = { 255.0, 65535.0 };
  for (int f = 0; f < 2; ++f)
  {
    auto in = OIIO::ImageInput::open(files[f]);
    ASSERT_TRUE(in) << files[f];
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.width, 40);
    EXPECT_EQ(spec.height, 30);
    EXPECT_EQ(spec.nchannels, 1);
    EXPECT_EQ(spec.format, f == 0 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16);
    std::vector<float> pixels(40 * 30);
    ASSERT_TRUE(in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, pixels.data()));
    for (std::size_t k = 0; k < pixels.size(); ++k)
    {
      const double level =
        std::round(std::clamp(static_cast<double>(expected[f][k]), 0.0, 1.0) * scales[f]);
      ASSERT_NEAR(static_cast<double>(pixels[k]) * scales[f], level, 1e-2) << files[f] << " " << k;
    }
  }
}

TEST(PhongSpheresProgram, ExitStatusesAndOneLineErrors)
{
  std::string output;
  EXPECT_EQ(RunProgram("--help", &output), 0);
  EXPECT_NE(output.find("usage: phong-spheres"), std::string::npos) << output;
  for (const char* usage :
    { "--size 0x30", "--size 40", "--size 40x30x2", "--size axb", "--depth -1", "--depth 65",
      "--depth x", "--samples 0", "--threads 0", "--bogus", "extra-argument", "-o" })
  {
    EXPECT_EQ(RunProgram(usage, &output), 2) << usage;
    EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << usage << ": " << output;
    EXPECT_EQ(output.rfind("phong-spheres: ", 0), 0u) << output;
  }
  const std::string missing = std::string(CONFOCAL_TEST_TEMP_DIR) + "/no-such-dir/x.png";
  EXPECT_EQ(RunProgram("--size 8x8 -o \"" + missing + "\"", &output), 1);
  EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
  EXPECT_NE(output.find(missing), std::string::npos) << output;
  const std::string unknown = std::string(CONFOCAL_TEST_TEMP_DIR) + "/phong-spheres.nosuchformat";
  EXPECT_EQ(RunProgram("--size 8x8 -o \"" + unknown + "\"", &output), 1) << output;
  EXPECT_FALSE(Exists(unknown));
}
