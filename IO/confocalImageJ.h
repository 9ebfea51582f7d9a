/**
 * @file confocalImageJ.h
 * @brief ImageJ's TIFF conventions: the `ImageDescription` of a hyperstack and the private
 * IJMetadata tag (slice labels, display ranges, channel LUTs).
 *
 * ImageJ stores a C x Z x T hyperstack as C*Z*T grey pages in XYCZT order (channel fastest) and
 * describes it in the first page's ImageDescription, one `key=value` per line:
 * `ImageJ=1.53t images=6 channels=2 slices=3 frames=1 hyperstack=true mode=composite
 * unit=micron spacing=0.5 loop=false`. Pixel width and height are 1/XResolution and 1/YResolution
 * in `unit`; `spacing` is the z step in the same unit; `finterval` the time between frames in
 * `tunit` (seconds by default).
 */
#ifndef confocalImageJ_h
#define confocalImageJ_h

#include <cstdint>
#include <string>
#include <vector>

namespace confocal::io
{

struct ImageJDescription
{
  bool IsImageJ = false; ///< the text starts with "ImageJ="
  std::string Version;
  int Images = 0;   ///< 0 when absent
  int Channels = 0; ///< 0 when absent (then 1)
  int Slices = 0;
  int Frames = 0;
  bool Hyperstack = false;
  std::string Mode;
  std::string Unit;  ///< as written ("micron", "\u00B5m", "nm", "" ...)
  std::string YUnit; ///< "yunit=", when y has its own unit
  std::string ZUnit; ///< "zunit="
  bool HasSpacing = false;
  double Spacing = 1.0; ///< z step in Unit (ImageJ's default pixelDepth is 1)
  bool HasRange = false;
  double Min = 0.0; ///< display range
  double Max = 0.0;
  double FrameInterval = 0.0; ///< `finterval=` (time between frames) in TimeUnit, 0 if absent
  std::string TimeUnit;       ///< `tunit=`, "" when absent (ImageJ's default is seconds)
};

/// Parses an ImageDescription. Returns IsImageJ false (and nothing else set) for other text.
ImageJDescription ParseImageJDescription(const std::string& text);

/// The contents of the IJMetadata tag that a stack reader uses.
struct ImageJMetadata
{
  std::vector<std::string> Labels; ///< one per page (UTF-8), may be empty strings
  std::vector<double> Ranges;      ///< min0, max0, min1, max1, ... per channel
  /// Channel LUTs ("luts" entries): 256 red, 256 green, 256 blue bytes each, one per channel.
  std::vector<std::vector<std::uint8_t>> Luts;
};

/// Decodes IJMetadata (tag 50839) given its byte counts (tag 50838). Returns false when the
/// block is not IJMetadata; unknown entry types are skipped.
bool ParseImageJMetadata(const std::vector<std::uint8_t>& data,
  const std::vector<std::uint32_t>& byteCounts, ImageJMetadata& metadata);

/// What the writer puts into a hyperstack's ImageDescription.
struct ImageJHyperstack
{
  int Channels = 1;
  int Slices = 1;
  int Frames = 1;
  std::string Unit;      ///< "" for an uncalibrated stack (no unit line then)
  double Spacing = 1.0;  ///< z step in Unit
  bool HasRange = false; ///< write min= and max= (display range)
  double Min = 0.0;
  double Max = 0.0;
};

/// "ImageJ=1.53t\nimages=..\nchannels=..\nslices=..\nhyperstack=true\nmode=composite\n
/// unit=micron\nspacing=..\nloop=false\n": frames only when T > 1, mode only when C > 1, unit and
/// spacing only for a calibrated stack, min/max only when HasRange.
std::string FormatImageJDescription(const ImageJHyperstack& stack);

} // namespace confocal::io

#endif
