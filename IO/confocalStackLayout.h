/**
 * @file confocalStackLayout.h
 * @brief From TIFF directories and their metadata to a stack: which page holds which channel,
 * slice and time point, the sample type, channel names, voxel size in micrometres.
 *
 * Works on the structures of confocalTiffStructure.h only (no pixel is read), so that a reader
 * can answer RequestInformation from headers. The rules, in order of priority:
 * - placement: OME-XML (SizeC/Z/T, DimensionOrder, TiffData) > Zeiss LSM (CZ_LSMINFO: every
 *   full-resolution page one (z, t) with the channels as samples, z or t first by ScanType) >
 *   ImageJ description (channels, slices, frames; pages in XYCZT order) > every page a z-slice.
 *   Samples of a page (RGB) are channels too: channel = pageChannel * SamplesPerPage + sample.
 *   Reduced-resolution pages (thumbnails) are no slices, except where OME-XML names its IFDs.
 * - spacing: OME PhysicalSizeX/Y/Z with their units > LSM VoxelSizeX/Y/Z (metres) > ImageJ unit
 *   (or the ResolutionUnit inch/cm when the description has none) with 1/XResolution,
 *   1/YResolution and spacing= > TIFF resolution tags in inch or cm (z taken equal to x) >
 *   uncalibrated (1, 1, 1) "pixel".
 * - channel colours: OME Channel Color > LSM ChannelColors > ImageJ channel LUTs (IJMetadata) >
 *   the ColorMap of a one-channel stack (palette pages, or a display LUT on grey pages); a grey
 *   or black one is no colour.
 * - time between time points: OME TimeIncrement > LSM TimeIntervall > ImageJ finterval.
 */
#ifndef confocalStackLayout_h
#define confocalStackLayout_h

#include "confocalTiffStructure.h"

#include <cmath>

#include <array>
#include <string>
#include <vector>

namespace confocal::io
{

/// The sample types a stack can have. UInt16Packed is 10, 12 or 14-bit data packed in the file
/// (BitsPerSample 10/12/14), decoded to 16-bit and shifted back to its own range.
enum class SampleType
{
  UInt8,
  Int8,
  UInt16,
  Int16,
  UInt32,
  Int32,
  Float16,
  Float32,
  Float64,
  UInt16Packed
};

/// "uint8", "uint16", "float32", ...
const char* SampleTypeName(SampleType type);

struct StackLayout
{
  std::string Kind; ///< "OME-TIFF", "LSM", "ImageJ hyperstack", "TIFF", "file series"
  int Width = 0;
  int Height = 0;
  int Slices = 1;
  int TimePoints = 1;
  int PageChannels = 1; ///< pages per (z, t)
  int SamplesPerPage = 1;
  SampleType Type = SampleType::UInt8;
  int BitsPerSample = 8;    ///< as stored in the file
  bool Photometric = false; ///< RGB pages (names red, green, blue)
  bool MinIsWhite = false;  ///< grey pages with PhotometricInterpretation 0
  bool Palette = false;     ///< palette pages: the stored indices are the values

  /// Global page number (pages of all files one after the other) of plane
  /// (pageChannel c, slice z, time t), at index c + PageChannels * (z + Slices * t).
  std::vector<int> PageOfPlane;
  /// File of a global page: file f holds pages [FirstPageOfFile[f], FirstPageOfFile[f + 1]).
  std::vector<int> FirstPageOfFile;
  /// Compression tag of every global page (1: none).
  std::vector<std::uint16_t> PageCompression;

  std::vector<std::string> ChannelNames; ///< one per channel (PageChannels * SamplesPerPage)
  /// One per channel, RGB in [0, 1]; NaN (all three) where the file gives the channel none.
  std::vector<std::array<double, 3>> ChannelColors;
  double TimeInterval = 0.0; ///< seconds between time points, 0 when the file does not say
  double Spacing[3] = { 1.0, 1.0, 1.0 }; ///< micrometres, or pixels when uncalibrated
  std::string SpacingUnit = "pixel";     ///< "um" or "pixel"
  std::string SpacingSource =
    "none";                          ///< "OME-XML", "LSM", "ImageJ", "TIFF resolution tags", "none"
  int SignificantBits = 0;           ///< 0 when unknown (floating point)
  std::vector<std::string> Warnings; ///< things a reader may want to mention

  int NumberOfChannels() const { return this->PageChannels * this->SamplesPerPage; }
  bool HasChannelColor(int channel) const
  {
    return !std::isnan(this->ChannelColors[static_cast<std::size_t>(channel)][0]);
  }
  int Page(int pageChannel, int z, int t) const
  {
    return this->PageOfPlane[static_cast<std::size_t>(
      pageChannel + this->PageChannels * (z + this->Slices * t))];
  }
  /// The file that holds a global page, and the page's number in that file.
  void Locate(int page, int& file, int& localPage) const;
};

/// Builds the layout of one multi-page file (`files.size() == 1`: its OME/ImageJ metadata
/// place the pages) or of a series of files (every page of every file a z-slice; calibration
/// from the first file). `names` are the files' names as the user gave them; they start every
/// error message, e.g. "cells.tif: page 7 is 512x480, page 0 is 512x512". Returns "" on success.
std::string BuildStackLayout(const std::vector<TiffStructure>& files,
  const std::vector<std::string>& names, StackLayout& layout);

} // namespace confocal::io

#endif
