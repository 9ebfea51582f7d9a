#include "confocalRayCamera.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace confocal::rendering
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// tan of half the vertical and horizontal view angles of a central projection.
void HalfAngleTangents(const ViewParameters& view, int width, int height, double& w, double& h)
{
  const double aspect = static_cast<double>(width) / height;
  const double t = std::tan(view.ViewAngle * Pi / 360.0);
  w = view.HorizontalViewAngle ? t : t * aspect;
  h = view.HorizontalViewAngle ? t / aspect : t;
}
}

std::string RayCamera::Validate(const ViewParameters& view, int width, int height)
{
  std::ostringstream error;
  if (width < 1 || height < 1)
  {
    error << "the output size " << width << " x " << height << " is empty";
  }
  else if (!IsFinite(view.Position) || !IsFinite(view.FocalPoint) || !IsFinite(view.ViewUp))
  {
    error << "the camera position, focal point or view-up is not finite";
  }
  else
  {
    const Vec3 forward = view.FocalPoint - view.Position;
    const double scale = std::max({ 1.0, Norm(view.Position), Norm(view.FocalPoint) });
    if (!(Norm(forward) > 1e-12 * scale))
    {
      error << "the camera position and focal point coincide: no view direction";
    }
    else if (!(Norm(view.ViewUp) > 0.0) ||
      !(Norm(Cross(Normalized(forward), Normalized(view.ViewUp))) > 1e-9))
    {
      error << "the view-up (" << view.ViewUp[0] << ", " << view.ViewUp[1] << ", " << view.ViewUp[2]
            << ") is zero or parallel to the view direction";
    }
    else if (view.ParallelProjection &&
      !(std::isfinite(view.ParallelScale) && view.ParallelScale > 0.0))
    {
      error << "the parallel scale " << view.ParallelScale << " is not a positive number";
    }
    else if (!view.ParallelProjection &&
      !(std::isfinite(view.ViewAngle) && view.ViewAngle > 0.0 && view.ViewAngle < 180.0))
    {
      error << "the view angle " << view.ViewAngle << " is not in (0, 180) degrees";
    }
  }
  return error.str();
}

RayCamera::RayCamera(const ViewParameters& view, int width, int height)
  : Eye(view.Position)
  , Width(width)
  , Height(height)
  , Parallel(view.ParallelProjection)
{
  this->Forward = Normalized(view.FocalPoint - view.Position);
  this->Right = Normalized(Cross(this->Forward, view.ViewUp));
  this->Up = Cross(this->Right, this->Forward);
  if (this->Parallel)
  {
    this->HalfHeight = view.ParallelScale;
    this->HalfWidth = view.ParallelScale * width / height;
  }
  else
  {
    HalfAngleTangents(view, width, height, this->HalfWidth, this->HalfHeight);
  }
}

ViewParameters FrameBox(const double bounds[6], const ViewParameters& view, int width, int height)
{
  ViewParameters framed = view;
  Vec3 centre, half;
  for (int a = 0; a < 3; ++a)
  {
    centre[a] = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
    half[a] = 0.5 * (bounds[2 * a + 1] - bounds[2 * a]);
  }
  double radius = Norm(half);
  if (!(radius > 0.0))
  {
    radius = 1.0;
  }
  width = std::max(width, 1);
  height = std::max(height, 1);
  double distance = 2.0 * radius;
  if (std::isfinite(view.ViewAngle) && view.ViewAngle > 0.0 && view.ViewAngle < 180.0)
  {
    double tanW = 1.0, tanH = 1.0;
    HalfAngleTangents(view, width, height, tanW, tanH);
    const double halfAngle = std::atan(std::min(tanW, tanH));
    distance = radius / std::sin(halfAngle);
  }
  framed.FocalPoint = centre;
  framed.Position = centre + Vec3(0.0, 0.0, distance);
  framed.ViewUp = Vec3(0.0, 1.0, 0.0);
  framed.ParallelScale = width >= height ? radius : radius * height / width;
  return framed;
}

} // namespace confocal::rendering
