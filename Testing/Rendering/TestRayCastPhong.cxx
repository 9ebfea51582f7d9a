// Tests of the Phong kernel (confocalPhong.h, the paper's eq. 1) against values computed by hand.
#include "confocalPhong.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace confocal;
using namespace confocal::rendering;

TEST(RayCastPhong, OneLightByHand)
{
  // N = z, L at 60 degrees from N in the xz plane, V at 30 degrees on the other side:
  // N.L = cos 60 = 1/2; R = 2 (N.L) N - L = (-sin 60, 0, cos 60); V = (-sin 30, 0, cos 30);
  // V.R = sin 60 sin 30 + cos 60 cos 30 = cos 30 = sqrt(3)/2.
  PhongMaterial m;
  m.AmbientIntensity = 0.3;
  m.Ambient = 0.1;
  m.Diffuse = 0.2;
  m.Specular = 0.7;
  m.Shininess = 4.0;
  const double pi = 3.14159265358979323846;
  PhongLight light;
  light.Vector = Vec3(std::sin(pi / 3), 0.0, std::cos(pi / 3));
  light.Intensity = 0.25;
  const Vec3 n(0.0, 0.0, 1.0), v(-std::sin(pi / 6), 0.0, std::cos(pi / 6));
  const double expected =
    0.1 * 0.3 + 0.5 * 0.25 * 0.2 + std::pow(std::sqrt(3.0) / 2.0, 4) * 0.25 * 0.7;
  EXPECT_NEAR(PhongIntensity(n, v, Vec3(), &light, 1, m, false), expected, 1e-15);
  // A positional light in the same direction gives the same.
  PhongLight positional = light;
  positional.Positional = true;
  positional.Vector = Vec3(1.0, 2.0, 3.0) + 7.0 * light.Vector;
  EXPECT_NEAR(PhongIntensity(n, v, Vec3(1.0, 2.0, 3.0), &positional, 1, m, false), expected, 1e-14);
}

TEST(RayCastPhong, SeveralLightsAddUp)
{
  // The paper's Fig. 5: I1 = I2 = 0.25, I3 = 0.2, Ia = 0.3; s = 0.7, d = 0.2, a = 0.1.
  PhongMaterial m{ 0.3, 0.1, 0.2, 0.7, 10.0 };
  PhongLight lights[3];
  lights[0].Vector = Vec3(0.0, 0.0, 1.0);
  lights[0].Intensity = 0.25;
  lights[1].Vector = Vec3(1.0, 0.0, 1.0);
  lights[1].Intensity = 0.25;
  lights[2].Vector = Vec3(0.0, -1.0, 0.0); // behind the surface: nothing
  lights[2].Intensity = 0.2;
  const Vec3 n(0.0, 0.0, 1.0), v(0.0, 0.0, 1.0);
  // Light 0: N.L = 1, R = N, V.R = 1. Light 1: N.L = 1/sqrt 2, R = (-1, 0, 1)/sqrt 2, V.R =
  // 1/sqrt 2.
  const double r2 = 1.0 / std::sqrt(2.0);
  const double expected =
    0.03 + (0.25 * 0.2 + 0.25 * 0.7) + (r2 * 0.25 * 0.2 + std::pow(r2, 10) * 0.25 * 0.7);
  EXPECT_NEAR(PhongIntensity(n, v, Vec3(), lights, 3, m, false), expected, 1e-15);
  EXPECT_GE(PhongMaximum(lights, 3, m), expected);
}

TEST(RayCastPhong, ZeroNormalTwoSidedAndBackLight)
{
  const PhongMaterial m;
  PhongLight light;
  light.Vector = Vec3(0.0, 0.0, 1.0);
  const Vec3 v(0.0, 0.0, 1.0);
  const double ambient = m.Ambient * m.AmbientIntensity;
  EXPECT_DOUBLE_EQ(PhongIntensity(Vec3(), v, Vec3(), &light, 1, m, true), ambient);
  // A normal facing away from the viewer and the light: only ambient, unless two-sided.
  EXPECT_DOUBLE_EQ(PhongIntensity(Vec3(0.0, 0.0, -1.0), v, Vec3(), &light, 1, m, false), ambient);
  EXPECT_DOUBLE_EQ(PhongIntensity(Vec3(0.0, 0.0, -1.0), v, Vec3(), &light, 1, m, true),
    ambient + m.Diffuse + m.Specular);
  // Specular only where V . R > 0.
  PhongLight grazing;
  grazing.Vector = Normalized(Vec3(1.0, 0.0, 0.01));
  const Vec3 away = Normalized(Vec3(1.0, 0.0, 0.2));
  const double nl = grazing.Vector[2];
  EXPECT_NEAR(PhongIntensity(Vec3(0.0, 0.0, 1.0), away, Vec3(), &grazing, 1, m, false),
    ambient + nl * m.Diffuse, 1e-15);
}

TEST(RayCastPhong, ShininessPowerAndTheBound)
{
  for (const double h : { 0.0, 1.0, 2.0, 7.0, 10.0, 64.0, 2.5, 1000.0 })
  {
    for (const double x : { 0.1, 0.5, 0.99, 1.0 })
    {
      EXPECT_NEAR(ShininessPower(x, h), std::pow(x, h), 1e-13 * std::pow(x, h) + 1e-300);
    }
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PhongLight lights[2];
  lights[0].Vector = Vec3(0.3, 0.2, 1.0);
  lights[1].Vector = Vec3(-1.0, 0.5, 0.2);
  lights[1].Intensity = 0.5;
  const PhongMaterial m{ 0.2, 0.2, 0.4, 0.4, 3.0 };
  const double bound = PhongMaximum(lights, 2, m);
  for (int n = 0; n < 1000; ++n)
  {
    const Vec3 normal = Normalized(Vec3(u(rng), u(rng), u(rng)));
    const Vec3 view = Normalized(Vec3(u(rng), u(rng), u(rng)));
    EXPECT_LE(PhongIntensity(normal, view, Vec3(), lights, 2, m, true), bound);
  }
}
