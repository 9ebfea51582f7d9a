/**
 * @file confocalStackLayout.h
 * @brief From TIFF directories and their metadata to a stack: which page holds which channel,
 * slice and time point, the sample type, channel names, voxel size in micrometres.
 *
 * Works on the structures of confocalTiffStructure.h only (no pixel is read), so that a reader
 * can answer RequestInformation from headers. The rules, in order of priority:
 * - placement: OME-XML (SizeC/Z/T, DimensionOrder, TiffData) > ImageJ description (channels,
 *   slices, frames; pages in XYCZT order) > every page a z-slice. Samples of a page (RGB) are
 *   channels too: channel = pageChannel * SamplesPerPage + sample.
 * - spacing: OME PhysicalSizeX/Y/Z with their units > ImageJ unit (or the ResolutionUnit
 *   inch/cm when the description has none) with 1/XResolution, 1/YResolution and spacing= >
 *   TIFF resolution tags in inch or cm (z taken equal to x) > uncalibrated (1, 1, 1) "pixel".
 */
#ifndef confocalStackLayout_h
#define confocalStackLayout_h

#include "confocalTiffStructure.h"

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
  std::string Kind; ///< "OME-TIFF", "ImageJ hyperstack", "TIFF", "file series"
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

  /// Global page number (pages of all files one after the other) of plane
  /// (pageChannel c, slice z, time t), at index c + PageChannels * (z + Slices * t).
  std::vector<int> PageOfPlane;
  /// File of a global page: file f holds pages [FirstPageOfFile[f], FirstPageOfFile[f + 1]).
  std::vector<int> FirstPageOfFile;
  /// Compression tag of every global page (1: none).
  std::vector<std::uint16_t> PageCompression;

  std::vector<std::string> ChannelNames; ///< one per channel (PageChannels * SamplesPerPage)
  double Spacing[3] = { 1.0, 1.0, 1.0 }; ///< micrometres, or pixels when uncalibrated
  std::string SpacingUnit = "pixel";     ///< "um" or "pixel"
  std::string SpacingSource = "none";    ///< "OME-XML", "ImageJ", "TIFF resolution tags", "none"
  int SignificantBits = 0;               ///< 0 when unknown (floating point)
  std::vector<std::string> Warnings;     ///< things a reader may want to mention

  int NumberOfChannels() const { return this->PageChannels * this->SamplesPerPage; }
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
