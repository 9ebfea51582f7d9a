/**
 * @file confocalRenderOptions.h
 * @brief The options of `confocal-render`, and the command line that fills them.
 */
#ifndef confocalRenderOptions_h
#define confocalRenderOptions_h

#include "confocalCommandLine.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace confocal
{

struct RenderOptions
{
  // Input: files (one multi-page TIFF, a printf pattern with FileRange, or a list), or a phantom.
  std::vector<std::string> Inputs;
  std::optional<std::array<int, 2>> FileRange;
  std::string Phantom = "paramecium-18";
  int Seed = 1;
  bool Clean = false;
  std::optional<std::array<double, 3>> Spacing;
  int Frame = 0;

  // What to compute.
  std::string Mode = "mip"; // fip|mip|sip|aip
  int Axis = 2;
  std::optional<std::array<int, 2>> Slab;
  double Threshold = 0.0;
  bool FromHighEnd = false;

  // How to show it.
  std::vector<std::string> Channels;           // names or indices; empty = all
  std::vector<std::string> Colors;             // per shown channel
  std::optional<std::array<double, 2>> Window; // data units; unset = automatic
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

/// Fills `options` from the command line; throws UsageError.
void ParseRenderOptions(
  int argc, const char* const* argv, RenderOptions& options, std::string& help);

} // namespace confocal

#endif
