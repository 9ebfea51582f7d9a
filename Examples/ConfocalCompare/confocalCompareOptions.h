/**
 * @file confocalCompareOptions.h
 * @brief The options of `confocal-compare`, and the command line that fills them.
 */
#ifndef confocalCompareOptions_h
#define confocalCompareOptions_h

#include "confocalCameraOptions.h"
#include "confocalStackInput.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace confocal
{

inline CameraOptions DefaultCamera()
{
  CameraOptions camera;
  camera.ViewAngle = 25.0;
  camera.Elevation = -35.0;
  return camera;
}

struct CompareOptions
{
  StackInputOptions Input; // files or the phantom
  int Channel = 0;         // the channel both reconstructions show

  // Surface fitting (SF).
  std::optional<double> Iso; // data units; unset: Otsu's threshold of the channel
  int Smooth = 0;            // vtkWindowedSincPolyDataFilter iterations, 0 = none
  double PassBand = 0.1;

  // Direct volume rendering (DVR).
  std::string Mode = "btf";
  std::string Traversal = "bresenham";
  std::optional<double> Threshold; // data units; unset: the iso-value
  double Transparency = 0.85;
  double Background = 0.2; // I0, normalised units
  bool Shade = true;
  int Neighbourhood = 0;     // the Hanning filter n of eq. 14-16 (0: off)
  double ActivityRadius = 3; // Hanning r_max, voxels

  // The scene both share: one light, Phong's coefficients, the camera, the panel size.
  std::optional<std::array<double, 4>> Light; // direction towards the light, intensity
  std::array<double, 5> Phong{ { 0.2, 0.2, 0.4, 0.4, 10.0 } }; // Ia, a, d, s, h
  CameraOptions Camera = DefaultCamera(); // 25 degrees as Fig. 9, the cells from the side
  std::array<int, 2> Size{ { 320, 320 } };

  // Outputs.
  std::string Output;
  std::string Json;     // file or "-" (standard output)
  std::string Markdown; // file or "-"
  std::string Panels;   // prefix of the four single panels (PREFIX-surface.png, ...)
  std::string Surface;  // the surface as a .vtp file
  bool Progress = true;
  int Threads = 0;
  bool Help = false;
  bool Version = false;
};

/// Fills `options` from the command line; throws UsageError.
void ParseCompareOptions(
  int argc, const char* const* argv, CompareOptions& options, std::string& help);

} // namespace confocal

#endif
