/**
 * @file confocalTiffStructure.h
 * @brief The directory structure of a TIFF file (pages, tags, where the pixel data lies),
 * read without decoding any pixel.
 *
 * OpenImageIO decodes the pixels; this walker answers the questions it does not: how many pages
 * the file really has (a truncated chain of directories is an error here, not a shorter stack),
 * whether each page's strips or tiles lie inside the file, the exact BitsPerSample and
 * SampleFormat (OIIO silently widens 1/2/4-bit samples and expands palettes), which pages are
 * reduced-resolution thumbnails, the ColorMap, the private ImageJ tags (IJMetadata,
 * 50838/50839) that carry slice labels, display ranges and LUTs, and Zeiss's CZ_LSMINFO (34412)
 * with the ChannelColors block it points to. Classic TIFF and BigTIFF, both byte orders.
 *
 * Two kinds of page are decoded through a corrected view of the file (TiffStructure::Patches):
 * palette pages are shown to the decoder as min-is-black, so that it returns the stored indices
 * (OpenImageIO would expand them to 8-bit RGB through the palette); and the BitsPerSample of
 * two-channel pages of old LSM writers, who stored the two values apart and put their offset
 * where the values belong (tifffile's _fix_lsm_bitspersample), is shown as the two values.
 */
#ifndef confocalTiffStructure_h
#define confocalTiffStructure_h

#include <cstdint>
#include <string>
#include <vector>

namespace confocal::io
{

/// One image file directory (a page), reduced to what a stack reader needs.
struct TiffPage
{
  std::uint64_t DirectoryOffset = 0;
  std::uint32_t Width = 0;
  std::uint32_t Height = 0;
  std::uint16_t SamplesPerPixel = 1;
  std::uint16_t BitsPerSample = 1;    ///< of the first sample (TIFF default 1)
  bool MixedBitsPerSample = false;    ///< the samples do not all have the same depth
  std::uint16_t SampleFormat = 1;     ///< 1 uint, 2 int, 3 float, 4 void, 5/6 complex
  std::uint16_t Photometric = 0xFFFF; ///< 0xFFFF when the tag is missing
  std::uint16_t PlanarConfiguration = 1;
  std::uint16_t Compression = 1;
  std::uint16_t ExtraSamples = 0; ///< number of extra (alpha) samples
  bool Reduced = false; ///< a reduced-resolution image (NewSubfileType bit 0): a thumbnail
  std::uint64_t ColorMapEntries = 0; ///< entries of the ColorMap (its values / 3), 0 without
  bool Tiled = false;
  bool HasResolution = false;
  double XResolution = 0.0; ///< pixels per ResolutionUnit
  double YResolution = 0.0;
  std::uint16_t ResolutionUnit = 2; ///< 1 none, 2 inch (TIFF default), 3 cm
  /// File offsets of the XResolution/YResolution values (RATIONAL) and of the ResolutionUnit
  /// value (SHORT); 0 when the tag is missing or of another type.
  std::uint64_t XResolutionOffset = 0;
  std::uint64_t YResolutionOffset = 0;
  std::uint64_t ResolutionUnitOffset = 0;
  std::uint64_t DataEnd = 0;    ///< one past the last byte of strip/tile data
  std::uint64_t DataBlocks = 0; ///< number of strips or tiles
  /// The strings, tables and private tags below are kept for the first page only.
  std::string ImageDescription;
  std::string Software;
  std::vector<std::uint8_t> IJMetadata;
  std::vector<std::uint32_t> IJMetadataByteCounts;
  std::vector<std::uint16_t> ColorMap; ///< red entries, then green, then blue
  std::vector<std::uint8_t> LsmInfo;   ///< the CZ_LSMINFO record (tag 34412), as stored
};

/// Bytes of the file that a decoder must see replaced (see the file's description).
struct TiffPatch
{
  std::uint64_t Offset = 0;
  std::vector<std::uint8_t> Bytes;
};

struct TiffStructure
{
  bool BigEndian = false;
  bool BigTiff = false;
  std::uint64_t FileSize = 0;
  std::vector<TiffPage> Pages;
  /// The ChannelColors block that page 0's CZ_LSMINFO points to, empty without one.
  std::vector<std::uint8_t> LsmChannelColors;
  std::vector<TiffPatch> Patches;

  bool IsLsm() const { return !this->Pages.empty() && !this->Pages[0].LsmInfo.empty(); }
};

/// Reads the directory chain of `path`. Returns an empty string on success, else the problem in
/// words without the file name (e.g. "not a TIFF file (it starts like a PNG image)", "page 3's
/// directory at byte 1736 lies past the end of the file (1400 bytes): the file is truncated").
std::string ReadTiffStructure(const std::string& path, TiffStructure& structure);

/// Rewrites, in place, the XResolution and YResolution (pixels per unit, stored as exact-as-
/// possible rationals) and the ResolutionUnit of every page of an existing file whose pages all
/// have these three tags. A writer that cannot store a resolution below 1 (OpenImageIO) or an
/// XResolution different from YResolution writes placeholders and fixes them with this.
/// Returns "" on success, else the problem.
std::string RewriteTiffResolution(
  const std::string& path, double xResolution, double yResolution, int resolutionUnit);

/// The rational num/den (both < 2^32) closest to `value` > 0 with a power-of-ten numerator or
/// denominator, as large as fits: 1/0.3 -> 3333333333/1000000000, 1/1.24 -> 1000000000/1240000000.
void ToTiffRational(double value, std::uint32_t& numerator, std::uint32_t& denominator);

/// True when the first bytes of `path` are a TIFF or BigTIFF header.
bool HasTiffSignature(const std::string& path);

/// "uint16", "float32", "1-bit", "complex float64": words for a page's sample type.
std::string DescribeSampleType(const TiffPage& page);

/// "none", "LZW", "Deflate", "PackBits", "JPEG", ... for a Compression tag value.
std::string DescribeCompression(std::uint16_t compression);

/// "min-is-black", "RGB", "palette", ... for a PhotometricInterpretation value.
std::string DescribePhotometric(std::uint16_t photometric);

} // namespace confocal::io

#endif
