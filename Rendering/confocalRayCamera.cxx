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

std::string RayCamera::FromProjection(const double ndcToWorld[16], const Vec3& eye, bool parallel,
  const double window[4], int width, int height, RayCamera& camera)
{
  std::ostringstream error;
  bool finite = IsFinite(eye);
  for (int k = 0; k < 16; ++k)
  {
    finite = finite && std::isfinite(ndcToWorld[k]);
  }
  for (int k = 0; k < 4; ++k)
  {
    finite = finite && std::isfinite(window[k]);
  }
  if (width < 1 || height < 1)
  {
    error << "the image size " << width << " x " << height << " is empty";
    return error.str();
  }
  if (!finite)
  {
    return "the camera's projection, eye or window is not finite";
  }
  if (!(window[1] > window[0] && window[3] > window[2]))
  {
    return "the window of the image on the view is empty";
  }
  RayCamera c;
  std::copy(ndcToWorld, ndcToWorld + 16, c.NdcToWorld);
  std::copy(window, window + 4, c.Window);
  c.Projected = true;
  c.Parallel = parallel;
  c.Eye = eye;
  c.Width = width;
  c.Height = height;
  // The frame of the view: the axis through the centre of NDC, and its x and y directions.
  const Vec3 nearCentre = c.Unproject(0.0, 0.0, -1.0), farCentre = c.Unproject(0.0, 0.0, 1.0);
  c.Forward = Normalized(farCentre - nearCentre);
  c.Right = Normalized(c.Unproject(1.0, 0.0, -1.0) - c.Unproject(-1.0, 0.0, -1.0));
  c.Up = Normalized(Cross(c.Right, c.Forward));
  if (!IsFinite(c.Forward) || !(Norm(c.Forward) > 0.5) || !(Norm(c.Right) > 0.5))
  {
    return "the camera's projection is singular";
  }
  camera = c;
  return std::string();
}

Vec3 RayCamera::Unproject(double x, double y, double z) const
{
  const double* m = this->NdcToWorld;
  const double w = m[12] * x + m[13] * y + m[14] * z + m[15];
  const double s = 1.0 / w;
  return Vec3((m[0] * x + m[1] * y + m[2] * z + m[3]) * s,
    (m[4] * x + m[5] * y + m[6] * z + m[7]) * s, (m[8] * x + m[9] * y + m[10] * z + m[11]) * s);
}

void RayCamera::ProjectedRay(int i, int j, Vec3& origin, Vec3& direction) const
{
  const double x = this->Window[0] + (this->Window[1] - this->Window[0]) * (i + 0.5) / this->Width;
  const double y = this->Window[2] + (this->Window[3] - this->Window[2]) * (j + 0.5) / this->Height;
  const Vec3 nearPoint = this->Unproject(x, y, -1.0);
  if (this->Parallel)
  {
    direction = this->Forward;
    origin = nearPoint - Dot(nearPoint - this->Eye, this->Forward) * this->Forward;
  }
  else
  {
    direction = Normalized(this->Unproject(x, y, 1.0) - nearPoint);
    origin = this->Eye;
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
