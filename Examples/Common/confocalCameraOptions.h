/**
 * @file confocalCameraOptions.h
 * @brief The camera options of the example programs (world coordinates in micrometres), and
 * how they change the default view that frames the volume.
 */
#ifndef confocalCameraOptions_h
#define confocalCameraOptions_h

#include <array>
#include <optional>

class vtkCamera;

namespace confocal
{

class CommandLine;

struct CameraOptions
{
  bool Parallel = false;
  double ViewAngle = 30.0; // degrees, vertical, of the central projection
  double Azimuth = 0.0, Elevation = 0.0, Zoom = 1.0;
  std::optional<std::array<double, 3>> CameraPosition, FocalPoint, ViewUp;
};

/// --projection, --view-angle, --camera-position, --focal-point, --view-up, --azimuth,
/// --elevation, --zoom; their help names the defaults `camera` holds.
void AddCameraOptions(CommandLine& cli, CameraOptions& camera);

/// The projection and view angle, set before the camera is reset to frame the volume.
void SetProjection(vtkCamera* camera, const CameraOptions& o);
/// After the reset: turns the view by `azimuth` (the option's, or a turntable frame's) about
/// its view-up, tilts it by the elevation and zooms (moves the eye closer in central
/// projection, scales the view in parallel projection).
void TurnDefaultView(vtkCamera* camera, const CameraOptions& o, double azimuth);
/// Last, the explicit focal point, position and view-up, in that order, where given.
void SetExplicitCamera(vtkCamera* camera, const CameraOptions& o);

} // namespace confocal

#endif
