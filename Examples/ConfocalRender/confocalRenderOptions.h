/**
 * @file confocalRenderOptions.h
 * @brief The options of `confocal-render`, and the command line that fills them.
 */
#ifndef confocalRenderOptions_h
#define confocalRenderOptions_h

#include "confocalCameraOptions.h"
#include "confocalCommandLine.h"
#include "confocalStackInput.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace confocal
{

struct RenderOptions
{
  StackInputOptions Input; // files or the phantom

  // What to compute: an axis projection (Fig. 6) when --axis is given, else volume rendering.
  std::string Mode = "mip"; // fip|mip|sip|aip, and btf|ftb for volume rendering
  std::optional<int> Axis;
  std::optional<std::array<int, 2>> Slab;
  double Threshold = 0.0; // data units
  // A preset's threshold as a fraction of the value range (the paper's 8-bit thresholds
  // carried over to data of any depth); an explicit --threshold replaces it.
  std::optional<double> ThresholdFraction;
  bool FromHighEnd = false;

  // Volume rendering: traversal, values, compositing, shading.
  std::string Traversal = "bresenham";
  double Step = 1.0;
  std::array<int, 2> Size{ { 512, 512 } };
  std::optional<std::array<double, 2>> Range; // data units mapped to [0, 1]
  std::optional<double> Transparency;
  double Ambient = 0.0;                       // I0, normalised units
  std::vector<std::array<double, 2>> Opacity; // (data value, opacity per µm) points
  bool Shade = false;
  std::vector<std::array<double, 4>> Lights;  // direction towards the light, intensity
  std::optional<std::array<double, 5>> Phong; // Ia, a, d, s, h
  int Hanning = 0;                            // the paper's neighbourhood n (0 = off)
  std::optional<double> ActivityRadius;       // r_max in voxels (default n)
  std::string FilterMethod = "auto";          // auto|exact|fast
  double FilterMemory = 256.0;                // fast: the filtered volume's limit, MiB (0: none)
  std::string HanningUnits;                   // voxel|physical ("": the filter's default)
  std::string Preset;                         // a paper figure's parameters, or ""
  bool CameraInside = false;                  // the preset puts the eye inside the cell

  // Volume rendering: the camera, relative to the default view that frames the volume.
  CameraOptions Camera;
  int Turntable = 0; // frames orbiting the volume; 0 = one picture
  double FramesPerSecond = 12.0;

  // How to show it.
  std::vector<std::string> Channels;           // names or indices; empty = all
  std::vector<std::string> Colors;             // per shown channel; "auto" or empty: the file's
  bool RawVoxels = false;                      // --axis pictures: one pixel per voxel
  std::optional<std::array<double, 2>> Window; // output units; unset = automatic
  std::array<double, 2> Percentiles{ { 0.1, 99.9 } };

  // Outputs.
  std::string Output;
  std::string WriteVolume;
  bool Float = false;
  bool Info = false;
  bool Json = false;
  bool Progress = true;
  int Threads = 0;
  bool Help = false;
  bool Version = false;
};

/// The presets reproducing the parameter sets of the paper's figures, and what each sets.
std::vector<std::pair<std::string, std::string>> PaperPresets();

/// Fills `options` from the command line; throws UsageError. A --preset sets its parameters
/// first, so that the other options given change them.
void ParseRenderOptions(
  int argc, const char* const* argv, RenderOptions& options, std::string& help);

} // namespace confocal

#endif
