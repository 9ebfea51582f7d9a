// Tests of confocal::rendering::RayCamera and confocal::rendering::FrameBox: pixel rays against the
// pinhole and orthographic models written out independently, parameter validation, default framing.
#include "confocalRayCamera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using confocal::Vec3;
using confocal::rendering::RayCamera;
using confocal::rendering::ViewParameters;

namespace
{
constexpr double Pi = 3.14159265358979323846;

ViewParameters LookDownZ(double angle)
{
  ViewParameters view;
  view.Position = Vec3(1.0, 2.0, 10.0);
  view.FocalPoint = Vec3(1.0, 2.0, 0.0);
  view.ViewUp = Vec3(0.0, 1.0, 0.0);
  view.ViewAngle = angle;
  return view;
}
}

TEST(RayCastCamera, CentralRaysFollowThePinholeModel)
{
  // Looking down -z with view-up +y: right is +x. A pixel centre (i + 1/2, j + 1/2) of a W x H
  // image sits on the image plane at distance 1 at x = (2 (i + 1/2) / W - 1) tan(a/2) W/H.
  const int w = 7, h = 5;
  const double angle = 40.0;
  const RayCamera camera(LookDownZ(angle), w, h);
  const double t = std::tan(angle * Pi / 360.0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      Vec3 o, d;
      camera.PixelRay(i, j, o, d);
      const double x = (2.0 * (i + 0.5) / w - 1.0) * t * w / h;
      const double y = (2.0 * (j + 0.5) / h - 1.0) * t;
      const double n = std::sqrt(x * x + y * y + 1.0);
      EXPECT_DOUBLE_EQ(o[0], 1.0);
      EXPECT_DOUBLE_EQ(o[2], 10.0);
      EXPECT_NEAR(d[0], x / n, 1e-15);
      EXPECT_NEAR(d[1], y / n, 1e-15);
      EXPECT_NEAR(d[2], -1.0 / n, 1e-15);
    }
  }
  // The top edge of the image is at half the view angle above the axis.
  Vec3 o, d;
  const RayCamera tall(LookDownZ(angle), 1, 1000);
  tall.PixelRay(0, 999, o, d);
  EXPECT_NEAR(std::atan2(d[1], -d[2]) * 180.0 / Pi, angle / 2.0, 0.03);
}

TEST(RayCastCamera, HorizontalViewAngle)
{
  ViewParameters view = LookDownZ(60.0);
  view.HorizontalViewAngle = true;
  const RayCamera camera(view, 2000, 10);
  Vec3 o, d;
  camera.PixelRay(1999, 5, o, d);
  EXPECT_NEAR(std::atan2(d[0], -d[2]) * 180.0 / Pi, 30.0, 0.02);
}

TEST(RayCastCamera, ParallelRaysShareTheViewDirection)
{
  ViewParameters view = LookDownZ(30.0);
  view.ParallelProjection = true;
  view.ParallelScale = 2.5;
  const int w = 8, h = 4;
  const RayCamera camera(view, w, h);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      Vec3 o, d;
      camera.PixelRay(i, j, o, d);
      EXPECT_DOUBLE_EQ(d[0], 0.0);
      EXPECT_DOUBLE_EQ(d[1], 0.0);
      EXPECT_DOUBLE_EQ(d[2], -1.0);
      // Half-height 2.5: pixel rows 1.25 apart; the width follows the aspect ratio.
      EXPECT_NEAR(o[0], 1.0 + (2.0 * (i + 0.5) / w - 1.0) * 2.5 * w / h, 1e-14);
      EXPECT_NEAR(o[1], 2.0 + (2.0 * (j + 0.5) / h - 1.0) * 2.5, 1e-14);
      EXPECT_DOUBLE_EQ(o[2], 10.0);
    }
  }
}

TEST(RayCastCamera, ViewUpIsOrthogonalised)
{
  ViewParameters view = LookDownZ(30.0);
  view.ViewUp = Vec3(0.0, 1.0, 3.0); // not orthogonal to the view direction
  const RayCamera camera(view, 4, 4);
  EXPECT_NEAR(confocal::Dot(camera.GetUp(), camera.GetForward()), 0.0, 1e-15);
  EXPECT_NEAR(camera.GetUp()[1], 1.0, 1e-15);
  EXPECT_NEAR(camera.GetRight()[0], 1.0, 1e-15);
}

TEST(RayCastCamera, ValidationNamesTheProblem)
{
  EXPECT_TRUE(RayCamera::Validate(LookDownZ(30.0), 4, 4).empty());
  EXPECT_NE(RayCamera::Validate(LookDownZ(0.0), 4, 4).find("view angle"), std::string::npos);
  EXPECT_NE(RayCamera::Validate(LookDownZ(180.0), 4, 4).find("view angle"), std::string::npos);
  EXPECT_NE(
    RayCamera::Validate(LookDownZ(std::nan("")), 4, 4).find("view angle"), std::string::npos);
  EXPECT_NE(RayCamera::Validate(LookDownZ(30.0), 0, 4).find("output size"), std::string::npos);
  ViewParameters view = LookDownZ(30.0);
  view.ViewUp = Vec3(0.0, 0.0, 2.0);
  EXPECT_NE(
    RayCamera::Validate(view, 4, 4).find("parallel to the view direction"), std::string::npos);
  view = LookDownZ(30.0);
  view.Position[1] = std::numeric_limits<double>::infinity();
  EXPECT_NE(RayCamera::Validate(view, 4, 4).find("not finite"), std::string::npos);
  view = LookDownZ(30.0);
  view.FocalPoint = view.Position;
  EXPECT_NE(RayCamera::Validate(view, 4, 4).find("coincide"), std::string::npos);
  view = LookDownZ(0.0); // the angle does not matter in parallel projection...
  view.ParallelProjection = true;
  EXPECT_TRUE(RayCamera::Validate(view, 4, 4).empty());
  view.ParallelScale = 0.0; // ...the scale does
  EXPECT_NE(RayCamera::Validate(view, 4, 4).find("parallel scale"), std::string::npos);
}

TEST(RayCastCamera, FrameBoxSeesTheWholeBoxFromAbove)
{
  const double bounds[6] = { -3.0, 5.0, 0.0, 2.0, 10.0, 40.0 };
  for (const bool parallel : { false, true })
  {
    for (const int w : { 100, 40 })
    {
      ViewParameters view;
      view.ViewAngle = 25.0;
      view.ParallelProjection = parallel;
      const int h = 60;
      const ViewParameters framed = confocal::rendering::FrameBox(bounds, view, w, h);
      EXPECT_DOUBLE_EQ(framed.FocalPoint[0], 1.0);
      EXPECT_DOUBLE_EQ(framed.FocalPoint[1], 1.0);
      EXPECT_DOUBLE_EQ(framed.FocalPoint[2], 25.0);
      EXPECT_DOUBLE_EQ(framed.Position[0], 1.0);
      EXPECT_GT(framed.Position[2], 40.0); // above the stack, outside the box
      ASSERT_TRUE(RayCamera::Validate(framed, w, h).empty());
      const RayCamera camera(framed, w, h);
      EXPECT_NEAR(camera.GetForward()[2], -1.0, 1e-15);
      EXPECT_NEAR(camera.GetRight()[0], 1.0, 1e-15);
      // Every box corner projects inside the image.
      for (int corner = 0; corner < 8; ++corner)
      {
        const Vec3 p(
          bounds[corner & 1 ? 1 : 0], bounds[corner & 2 ? 3 : 2], bounds[corner & 4 ? 5 : 4]);
        const Vec3 r = p - framed.Position;
        const double depth = confocal::Dot(r, camera.GetForward());
        const double x = confocal::Dot(r, camera.GetRight()), y = confocal::Dot(r, camera.GetUp());
        double u, v;
        if (parallel)
        {
          u = x / (framed.ParallelScale * w / h);
          v = y / framed.ParallelScale;
        }
        else
        {
          const double t = std::tan(view.ViewAngle * Pi / 360.0);
          u = x / depth / (t * w / h);
          v = y / depth / t;
        }
        EXPECT_GT(depth, 0.0);
        EXPECT_LE(std::abs(u), 1.0);
        EXPECT_LE(std::abs(v), 1.0);
      }
    }
  }
}
