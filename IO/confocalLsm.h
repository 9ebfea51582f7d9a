/**
 * @file confocalLsm.h
 * @brief Zeiss LSM files (LSM 5xx/7xx/8xx confocals): the CZ_LSMINFO record of TIFF tag 34412
 * and the ChannelColors block it points to.
 *
 * An LSM file is a little-endian TIFF whose first page carries CZ_LSMINFO: the stack's
 * dimensions (x, y, z, channels, time), the sample type, the voxel size in metres, the scan
 * type (which says whether the pages run through z or through time first), the time between
 * stacks in seconds ("TimeIntervall") and file offsets of further blocks, among them
 * ChannelColors (an RGBA colour and a name per channel). Every full-resolution page holds all
 * channels of one (z, t) as its samples; every one is followed by a reduced-resolution
 * thumbnail (NewSubfileType 1). The layout follows Zeiss's "Image File Format Description LSM
 * 5/7 Release 6.0" as tifffile (TIFF.CZ_LSMINFO, read_lsm_channelcolors) and Bio-Formats
 * (ZeissLSMReader) read it. VTK-free.
 */
#ifndef confocalLsm_h
#define confocalLsm_h

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace confocal::io
{

struct LsmInfo
{
  int DimensionX = 0;
  int DimensionY = 0;
  int DimensionZ = 0;
  int DimensionChannels = 0;
  int DimensionTime = 0;
  int DimensionP = 0; ///< positions (0 when the record is too short to say)
  int DimensionM = 0; ///< mosaic tiles
  int DataType = 0;   ///< 1 uint8, 2 12-bit in uint16, 5 float32, 0 varying per channel
  double VoxelSize[3] = { 0.0, 0.0, 0.0 }; ///< metres
  int ScanType = 0;
  double TimeInterval = 0.0; ///< seconds between time points, 0 when not a time series
  std::uint32_t ChannelColorsOffset = 0;
  /// From the ChannelColors block, when there is one: RGB bytes and names, one per channel.
  std::vector<std::array<std::uint8_t, 3>> Colors;
  std::vector<std::string> Names;
};

/// Reads the record (the values of tag 34412). Returns "" or the problem in words, e.g.
/// "its CZ_LSMINFO record (tag 34412) is 60 bytes, too short for the 120 bytes read here".
std::string ParseLsmInfo(const std::vector<std::uint8_t>& record, LsmInfo& info);

/// The file offset of the ChannelColors block that a record names (0: none, or too short).
std::uint32_t LsmChannelColorsOffset(const std::vector<std::uint8_t>& record);

/// Reads a ChannelColors block (its bytes from its offset on: six uint32 size, colours, names,
/// colour offset, name offset, mono; the colours as RGBA bytes; the names as uint32 length and
/// NUL-terminated text) into info.Colors and info.Names. Returns "" or the problem.
std::string ParseLsmChannelColors(const std::vector<std::uint8_t>& block, LsmInfo& info);

/// Whether the full-resolution pages of a scan type run through time before z (time series of
/// planes and of spline scans: 3, 5, 7, 9); the others run through z first. `known` is false
/// for a scan type this reader does not know (then z first, as in a plain stack).
bool LsmTimeFirst(int scanType, bool& known);

} // namespace confocal::io

#endif
