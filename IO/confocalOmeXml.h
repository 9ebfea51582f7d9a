/**
 * @file confocalOmeXml.h
 * @brief The part of OME-XML (the ImageDescription of an OME-TIFF) that places TIFF pages in a
 * C x Z x T stack and gives its physical voxel size.
 *
 * Reads the first `Image` of the document: its `Pixels` (SizeX/Y/Z/C/T, DimensionOrder,
 * PhysicalSizeX/Y/Z and their units, default "µm", TimeIncrement and its unit, default "s"),
 * its `Channel` elements (Name, SamplesPerPixel, Color) and its `TiffData` elements (IFD,
 * FirstC/Z/T, PlaneCount, UUID FileName). A small tolerant scanner, not a validating XML parser:
 * namespaces prefixes are ignored, entities and character references are decoded,
 * comments/CDATA/processing instructions skipped.
 */
#ifndef confocalOmeXml_h
#define confocalOmeXml_h

#include <cstdint>
#include <string>
#include <vector>

namespace confocal::io
{

struct OmeChannel
{
  std::string Name;
  int SamplesPerPixel = 0; ///< 0 when absent
  bool HasColor = false;
  std::uint8_t Color[4] = { 0, 0, 0, 0 }; ///< RGBA, from the signed 32-bit RGBA integer Color
};

struct OmeTiffData
{
  bool HasIFD = false;
  int IFD = 0;
  int FirstC = 0;
  int FirstZ = 0;
  int FirstT = 0;
  int PlaneCount = -1;  ///< -1 when absent
  std::string FileName; ///< of a child UUID element, "" when absent
};

struct OmePixels
{
  int SizeX = 0;
  int SizeY = 0;
  int SizeZ = 1;
  int SizeC = 1;
  int SizeT = 1;
  std::string DimensionOrder = "XYZCT";
  std::string Type;
  double PhysicalSizeX = 0.0; ///< 0 when absent
  double PhysicalSizeY = 0.0;
  double PhysicalSizeZ = 0.0;
  std::string PhysicalSizeXUnit = "\xc2\xb5m";
  std::string PhysicalSizeYUnit = "\xc2\xb5m";
  std::string PhysicalSizeZUnit = "\xc2\xb5m";
  double TimeIncrement = 0.0; ///< time between time points in TimeIncrementUnit, 0 when absent
  std::string TimeIncrementUnit = "s";
  std::vector<OmeChannel> Channels;
  std::vector<OmeTiffData> TiffData;
};

struct OmeMetadata
{
  bool IsOme = false; ///< the root element is OME
  int NumberOfImages = 0;
  std::string ImageName;
  OmePixels Pixels;
};

/// Parses `xml`. Returns "" when it is not OME-XML (IsOme false) or was read; else the problem
/// ("OME-XML has no Pixels element", "OME-XML: DimensionOrder XYZZT is invalid", ...).
std::string ParseOmeXml(const std::string& xml, OmeMetadata& ome);

/// Places the planes of `pixels` in the pages of a file with `pageCount` pages.
/// `pageChannels` is the number of pages per (z, t): SizeC divided by the samples per page. On
/// success `pageOfPlane[c + pageChannels * (z + SizeZ * t)]` is the page that holds channel
/// plane c of slice z at time t, and "" is returned; else the problem (e.g. "OME-XML describes
/// 30 planes (SizeC=3, SizeZ=10, SizeT=1) but the file has 27 pages"). TiffData that name one
/// file (UUID FileName) are taken to be this file, even renamed; several names are refused.
std::string MapOmePlanes(
  const OmePixels& pixels, int pageChannels, int pageCount, std::vector<int>& pageOfPlane);

} // namespace confocal::io

#endif
