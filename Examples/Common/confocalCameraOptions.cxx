#include "confocalCameraOptions.h"

#include "confocalCommandLine.h"

#include "vtkCamera.h"

#include <sstream>

namespace confocal
{

namespace
{
std::string Text(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}
} // namespace

void AddCameraOptions(CommandLine& cli, CameraOptions& o)
{
  cli.AddOption("--projection", "", "central|parallel",
    std::string("central (eq. 7) or parallel (default ") + (o.Parallel ? "parallel" : "central") +
      ")",
    [&o](const std::string& v) {
      o.Parallel = ParseChoice(v, { "central", "parallel" }, "--projection") == 1;
    });
  cli.AddOption("--view-angle", "", "DEG",
    "vertical view angle of the central projection (default " + Text(o.ViewAngle) + ")",
    [&o](const std::string& v)
    { o.ViewAngle = ParseInRange(v, "--view-angle", "DEG", 0, 180, true); });
  cli.AddOption("--camera-position", "", "X,Y,Z", "the eye (may be inside the volume)",
    [&o](const std::string& v) { o.CameraPosition = ParseVector3(v, "--camera-position"); });
  cli.AddOption("--focal-point", "", "X,Y,Z", "the point looked at (default the volume's centre)",
    [&o](const std::string& v) { o.FocalPoint = ParseVector3(v, "--focal-point"); });
  cli.AddOption("--view-up", "", "X,Y,Z", "the up direction of the picture (default 0,1,0)",
    [&o](const std::string& v) { o.ViewUp = ParseVector3(v, "--view-up"); });
  cli.AddOption("--azimuth", "", "DEG",
    "turn the default view about the view-up\n(vtkCamera::Azimuth, default " + Text(o.Azimuth) +
      ")",
    [&o](const std::string& v) { o.Azimuth = ParseNumber(v, "--azimuth"); });
  cli.AddOption("--elevation", "", "DEG",
    "tilt the default view up or down, within (-90, 90)\n(vtkCamera::Elevation, default " +
      Text(o.Elevation) + ")",
    [&o](const std::string& v)
    { o.Elevation = ParseInRange(v, "--elevation", "DEG", -90, 90, true); });
  cli.AddOption("--zoom", "", "F",
    "magnify by F > 0: move the eye F times closer (central) or scale the\n"
    "view (parallel; default " +
      Text(o.Zoom) + ")",
    [&o](const std::string& v)
    {
      o.Zoom = ParseNumber(v, "--zoom");
      if (!(o.Zoom > 0 && o.Zoom <= 1e6))
      {
        throw UsageError("--zoom: need 0 < F <= 1e6, got '" + v + "'");
      }
    });
}

void SetProjection(vtkCamera* camera, const CameraOptions& o)
{
  camera->SetParallelProjection(o.Parallel);
  camera->SetViewAngle(o.ViewAngle);
}

void TurnDefaultView(vtkCamera* camera, const CameraOptions& o, double azimuth)
{
  camera->Azimuth(azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();
  if (o.Zoom != 1.0)
  {
    o.Parallel ? camera->Zoom(o.Zoom) : camera->Dolly(o.Zoom);
  }
}

void SetExplicitCamera(vtkCamera* camera, const CameraOptions& o)
{
  if (o.FocalPoint)
  {
    camera->SetFocalPoint(o.FocalPoint->data());
  }
  if (o.CameraPosition)
  {
    camera->SetPosition(o.CameraPosition->data());
  }
  if (o.ViewUp)
  {
    camera->SetViewUp(o.ViewUp->data());
  }
}

} // namespace confocal
