#include "confocalTiffStructure.h"

#include "confocalLsm.h"
#include "confocalMemory.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <sys/stat.h>

namespace confocal::io
{
namespace
{

// Tags this walker looks at (TIFF 6.0, the two private ImageJ tags, Zeiss's CZ_LSMINFO).
enum Tag : std::uint16_t
{
  NewSubfileTypeTag = 254,
  SubfileTypeTag = 255,
  ImageWidth = 256,
  ImageLength = 257,
  BitsPerSampleTag = 258,
  CompressionTag = 259,
  PhotometricTag = 262,
  ImageDescriptionTag = 270,
  StripOffsets = 273,
  SamplesPerPixelTag = 277,
  RowsPerStripTag = 278,
  StripByteCounts = 279,
  XResolutionTag = 282,
  YResolutionTag = 283,
  PlanarConfigurationTag = 284,
  ResolutionUnitTag = 296,
  SoftwareTag = 305,
  TileWidthTag = 322,
  TileLengthTag = 323,
  TileOffsets = 324,
  TileByteCounts = 325,
  ColorMapTag = 320,
  ExtraSamplesTag = 338,
  SampleFormatTag = 339,
  LsmInfoTag = 34412,
  IJMetadataByteCountsTag = 50838,
  IJMetadataTag = 50839
};

constexpr std::size_t MaximumPages = 1000000;
constexpr std::uint64_t MaximumEntries = 100000;
// VTK extents are ints: a page may be at most this many pixels across or down.
constexpr std::uint32_t MaximumSide = 2147483647u;
// A decoded tile larger than this is refused (OpenImageIO and libtiff allocate one whole).
constexpr std::uint64_t MaximumTileBytes = 1ULL << 28;
// A ColorMap of 16-bit samples has 3 x 65536 values; CZ_LSMINFO and ChannelColors are small.
constexpr std::uint64_t MaximumColorMapValues = 3u << 16;
constexpr std::uint64_t MaximumLsmBlock = 1u << 20;

std::size_t TypeSize(std::uint16_t type)
{
  switch (type)
  {
    case 1: // BYTE
    case 2: // ASCII
    case 6: // SBYTE
    case 7: // UNDEFINED
      return 1;
    case 3: // SHORT
    case 8: // SSHORT
      return 2;
    case 4:  // LONG
    case 9:  // SLONG
    case 11: // FLOAT
    case 13: // IFD
      return 4;
    case 5:  // RATIONAL
    case 10: // SRATIONAL
    case 12: // DOUBLE
    case 16: // LONG8
    case 17: // SLONG8
    case 18: // IFD8
      return 8;
    default:
      return 0;
  }
}

struct Entry
{
  std::uint16_t Tag = 0;
  std::uint16_t Type = 0;
  std::uint64_t Count = 0;
  std::uint64_t ValueOffset = 0; // file offset of the values
};

// Bounds-checked, byte-order-aware reads from the file.
class FileReader
{
public:
  std::ifstream Stream;
  std::uint64_t Size = 0;
  bool BigEndian = false;
  /// Bytes the walker may still read. Directories and their value arrays of a real file lie in
  /// the file once each; a hostile one makes many directories share (or overlap) large arrays,
  /// which would take time quadratic in its size. Set from the file size; see ReadTiffStructure.
  std::uint64_t Budget = 0;
  bool OverBudget = false;

  bool Read(std::uint64_t offset, void* buffer, std::uint64_t count)
  {
    if (offset > this->Size || count > this->Size - offset)
    {
      return false;
    }
    if (count > this->Budget)
    {
      this->OverBudget = true;
      return false;
    }
    this->Budget -= count;
    this->Stream.clear();
    this->Stream.seekg(static_cast<std::streamoff>(offset));
    this->Stream.read(static_cast<char*>(buffer), static_cast<std::streamsize>(count));
    return static_cast<std::uint64_t>(this->Stream.gcount()) == count;
  }

  std::uint64_t Decode(const std::uint8_t* p, std::size_t size) const
  {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i)
    {
      const std::size_t shift = this->BigEndian ? (size - 1 - i) : i;
      v |= static_cast<std::uint64_t>(p[i]) << (8 * shift);
    }
    return v;
  }

  bool ReadUInt(std::uint64_t offset, std::size_t size, std::uint64_t& value)
  {
    std::uint8_t b[8];
    if (!this->Read(offset, b, size))
    {
      return false;
    }
    value = this->Decode(b, size);
    return true;
  }

  // The integer values of an entry (BYTE, SHORT, LONG, LONG8 and signed variants).
  bool Values(const Entry& e, std::vector<std::uint64_t>& values)
  {
    const std::size_t size = TypeSize(e.Type);
    if (size == 0 || e.Type == 5 || e.Type == 10 || e.Type == 11 || e.Type == 12 ||
      e.Count > this->Size)
    {
      return false;
    }
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(e.Count) * size);
    if (!bytes.empty() && !this->Read(e.ValueOffset, bytes.data(), bytes.size()))
    {
      return false;
    }
    values.resize(static_cast<std::size_t>(e.Count));
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      values[i] = this->Decode(bytes.data() + i * size, size);
    }
    return true;
  }

  bool First(const Entry& e, std::uint64_t& value)
  {
    std::vector<std::uint64_t> values;
    if (e.Count == 0 || !this->Values(Entry{ e.Tag, e.Type, 1, e.ValueOffset }, values))
    {
      return false;
    }
    value = values[0];
    return true;
  }

  bool Rational(const Entry& e, double& value)
  {
    std::uint64_t num = 0, den = 0;
    if (e.Count < 1)
    {
      return false;
    }
    if (e.Type == 5 || e.Type == 10)
    {
      if (!this->ReadUInt(e.ValueOffset, 4, num) || !this->ReadUInt(e.ValueOffset + 4, 4, den))
      {
        return false;
      }
      if (e.Type == 10)
      {
        const auto n = static_cast<std::int32_t>(static_cast<std::uint32_t>(num));
        const auto d = static_cast<std::int32_t>(static_cast<std::uint32_t>(den));
        value = d == 0 ? 0.0 : static_cast<double>(n) / static_cast<double>(d);
        return true;
      }
      value = den == 0 ? 0.0 : static_cast<double>(num) / static_cast<double>(den);
      return true;
    }
    if (e.Type == 11 || e.Type == 12)
    {
      std::uint64_t bits = 0;
      if (!this->ReadUInt(e.ValueOffset, TypeSize(e.Type), bits))
      {
        return false;
      }
      if (e.Type == 11)
      {
        const auto b32 = static_cast<std::uint32_t>(bits);
        float f;
        std::memcpy(&f, &b32, sizeof f);
        value = static_cast<double>(f);
      }
      else
      {
        std::memcpy(&value, &bits, sizeof value);
      }
      return true;
    }
    std::uint64_t v = 0;
    if (!this->First(e, v))
    {
      return false;
    }
    value = static_cast<double>(v);
    return true;
  }

  bool Bytes(const Entry& e, std::string& text)
  {
    if (e.Count > this->Size)
    {
      return false;
    }
    text.resize(static_cast<std::size_t>(e.Count));
    if (!text.empty() && !this->Read(e.ValueOffset, &text[0], text.size()))
    {
      return false;
    }
    // ASCII values end with NUL; keep what precedes the first one.
    const auto nul = text.find('\0');
    if (nul != std::string::npos && e.Type == 2)
    {
      text.resize(nul);
    }
    return true;
  }
};

std::string Ordinal(std::size_t page)
{
  return "page " + std::to_string(page);
}

// Old LSM writers stored the two BitsPerSample values of two-channel pages apart and wrote their
// offset where the values belong (tifffile's _fix_lsm_bitspersample). The strips decide which
// reading is right: uncompressed LSM strips hold exactly width x height x samples values.
// When the stored offset is, the page gets those values and the decoder sees them in place.
void FixLsmBitsPerSample(FileReader& f, const Entry& bits, const std::vector<std::uint64_t>& counts,
  TiffPage& page, std::vector<TiffPatch>& patches)
{
  std::uint64_t offset = 0;
  std::uint8_t stored[4];
  if (!f.ReadUInt(bits.ValueOffset, 4, offset) || offset > f.Size || f.Size - offset < 4 ||
    !f.Read(offset, stored, 4))
  {
    return; // the values are where they belong, or nowhere
  }
  const auto apart0 = static_cast<std::uint16_t>(f.Decode(stored, 2));
  const auto apart1 = static_cast<std::uint16_t>(f.Decode(stored + 2, 2));
  std::uint64_t bytes = 0;
  for (const std::uint64_t c : counts)
  {
    bytes += c;
  }
  const std::uint64_t values = std::uint64_t(page.Width) * page.Height * page.SamplesPerPixel;
  const auto fits = [&](std::uint16_t b0, std::uint16_t b1)
  {
    const bool usual = b0 == b1 && (b0 == 8 || b0 == 16 || b0 == 32);
    return usual && (page.Compression != 1 || bytes == values * b0 / 8);
  };
  if (fits(page.BitsPerSample, page.MixedBitsPerSample ? 0 : page.BitsPerSample) ||
    !fits(apart0, apart1))
  {
    return;
  }
  page.BitsPerSample = apart0;
  page.MixedBitsPerSample = false;
  patches.push_back({ bits.ValueOffset, std::vector<std::uint8_t>(stored, stored + 4) });
}

} // namespace

bool HasTiffSignature(const std::string& path)
{
  struct stat s;
  if (::stat(path.c_str(), &s) != 0 || !S_ISREG(s.st_mode))
  {
    return false; // a FIFO would block the open
  }
  std::ifstream in(path, std::ios::binary);
  unsigned char b[4] = { 0, 0, 0, 0 };
  if (!in.read(reinterpret_cast<char*>(b), 4))
  {
    return false;
  }
  const bool little = b[0] == 'I' && b[1] == 'I' && (b[2] == 42 || b[2] == 43) && b[3] == 0;
  const bool big = b[0] == 'M' && b[1] == 'M' && b[2] == 0 && (b[3] == 42 || b[3] == 43);
  return little || big;
}

std::string ReadTiffStructure(const std::string& path, TiffStructure& structure)
{
  structure = TiffStructure();
  // Only regular files: a directory "opens" and reads as garbage, a FIFO blocks the open, a
  // device has no size.
  struct stat status;
  if (::stat(path.c_str(), &status) != 0)
  {
    return "cannot open the file (" + std::string(std::strerror(errno)) + ")";
  }
  if (S_ISDIR(status.st_mode))
  {
    return "it is a directory, not a TIFF file";
  }
  if (!S_ISREG(status.st_mode))
  {
    return std::string("it is not a regular file (") +
      (S_ISFIFO(status.st_mode)      ? "a FIFO"
          : S_ISSOCK(status.st_mode) ? "a socket"
                                     : "a device") +
      "), not a TIFF file";
  }
  FileReader f;
  errno = 0;
  f.Stream.open(path, std::ios::binary);
  if (!f.Stream)
  {
    return "cannot open the file (" + std::string(errno ? std::strerror(errno) : "unknown reason") +
      ")";
  }
  f.Stream.seekg(0, std::ios::end);
  const std::streamoff fileSize = f.Stream.tellg();
  if (fileSize < 0)
  {
    return "cannot read the file (its size is unknown)";
  }
  f.Size = static_cast<std::uint64_t>(fileSize);
  structure.FileSize = f.Size;
  f.Budget = 4 * f.Size + (16u << 20);

  std::uint8_t header[16] = {};
  if (f.Size < 8 || !f.Read(0, header, std::min<std::uint64_t>(16, f.Size)))
  {
    return f.Size == 0 ? "the file is empty" : "not a TIFF file (too short for a TIFF header)";
  }
  if (header[0] == 'I' && header[1] == 'I')
  {
    f.BigEndian = false;
  }
  else if (header[0] == 'M' && header[1] == 'M')
  {
    f.BigEndian = true;
  }
  else
  {
    if (header[0] == 0x89 && header[1] == 'P' && header[2] == 'N' && header[3] == 'G')
    {
      return "not a TIFF file (it is a PNG image)";
    }
    if (header[0] == 0xFF && header[1] == 0xD8)
    {
      return "not a TIFF file (it is a JPEG image)";
    }
    return "not a TIFF file (no TIFF signature II*/MM* at its start)";
  }
  structure.BigEndian = f.BigEndian;
  const auto version = f.Decode(header + 2, 2);
  std::uint64_t next = 0;
  if (version == 42)
  {
    next = f.Decode(header + 4, 4);
  }
  else if (version == 43)
  {
    if (f.Size < 16 || f.Decode(header + 4, 2) != 8)
    {
      return "not a valid BigTIFF header";
    }
    structure.BigTiff = true;
    next = f.Decode(header + 8, 8);
  }
  else
  {
    return "not a TIFF file (version " + std::to_string(version) + " instead of 42)";
  }

  const bool big = structure.BigTiff;
  const std::size_t countSize = big ? 8 : 2;
  const std::size_t entrySize = big ? 20 : 12;
  const std::size_t inlineSize = big ? 8 : 4;
  std::set<std::uint64_t> visited;

  while (next != 0)
  {
    const std::size_t index = structure.Pages.size();
    if (index >= MaximumPages)
    {
      return "more than " + std::to_string(MaximumPages) + " pages";
    }
    if (!visited.insert(next).second)
    {
      return Ordinal(index) + "'s directory points back to an earlier one (a loop)";
    }
    std::uint64_t n = 0;
    if (next >= f.Size || !f.ReadUInt(next, countSize, n))
    {
      std::ostringstream msg;
      msg << Ordinal(index) << "'s directory at byte " << next << " lies past the end of the file ("
          << f.Size << " bytes): the file is truncated";
      return msg.str();
    }
    if (n == 0 || n > MaximumEntries)
    {
      return Ordinal(index) + "'s directory is corrupt (" + std::to_string(n) + " entries)";
    }
    std::vector<std::uint8_t> block(static_cast<std::size_t>(n) * entrySize + (big ? 8 : 4));
    if (!f.Read(next + countSize, block.data(), block.size()))
    {
      std::ostringstream msg;
      msg << Ordinal(index) << "'s directory at byte " << next
          << " is cut short by the end of the file (" << f.Size << " bytes): the file is truncated";
      return msg.str();
    }

    TiffPage page;
    page.DirectoryOffset = next;
    const bool first = index == 0;
    std::vector<std::uint64_t> offsets, counts;
    std::uint64_t tileWidth = 0, tileLength = 0, rowsPerStrip = 0;
    Entry ijCounts, ijData, bitsEntry, photometricEntry;
    bool haveIJCounts = false, haveIJData = false;
    bool bad = false;
    std::string badTag;
    for (std::uint64_t i = 0; i < n && !bad; ++i)
    {
      const std::uint8_t* p = block.data() + i * entrySize;
      Entry e;
      e.Tag = static_cast<std::uint16_t>(f.Decode(p, 2));
      e.Type = static_cast<std::uint16_t>(f.Decode(p + 2, 2));
      e.Count = f.Decode(p + 4, big ? 8 : 4);
      const std::size_t size = TypeSize(e.Type);
      const std::uint64_t valuePos = next + countSize + i * entrySize + (big ? 12 : 8);
      if (size != 0 && e.Count <= inlineSize / size)
      {
        e.ValueOffset = valuePos;
      }
      else
      {
        e.ValueOffset = f.Decode(p + (big ? 12 : 8), inlineSize);
      }
      std::uint64_t v = 0;
      std::vector<std::uint64_t> values;
      switch (e.Tag)
      {
        case ImageWidth:
          bad = !f.First(e, v);
          page.Width = static_cast<std::uint32_t>(v);
          break;
        case ImageLength:
          bad = !f.First(e, v);
          page.Height = static_cast<std::uint32_t>(v);
          break;
        case NewSubfileTypeTag:
          bad = !f.First(e, v);
          page.Reduced = page.Reduced || (v & 1) != 0;
          break;
        case SubfileTypeTag: // (the old tag: 2 is a reduced-resolution image)
          bad = !f.First(e, v);
          page.Reduced = page.Reduced || v == 2;
          break;
        case BitsPerSampleTag:
          bitsEntry = e;
          bad = !f.Values(e, values); // (no values: SamplesPerPixel 0, reported below)
          if (!bad && !values.empty())
          {
            page.BitsPerSample = static_cast<std::uint16_t>(values[0]);
            page.MixedBitsPerSample = std::any_of(
              values.begin(), values.end(), [&](std::uint64_t b) { return b != values[0]; });
          }
          break;
        case CompressionTag:
          bad = !f.First(e, v);
          page.Compression = static_cast<std::uint16_t>(v);
          break;
        case PhotometricTag:
          photometricEntry = e;
          bad = !f.First(e, v);
          page.Photometric = static_cast<std::uint16_t>(v);
          break;
        case SamplesPerPixelTag:
          bad = !f.First(e, v);
          page.SamplesPerPixel = static_cast<std::uint16_t>(v);
          break;
        case PlanarConfigurationTag:
          bad = !f.First(e, v);
          page.PlanarConfiguration = static_cast<std::uint16_t>(v);
          break;
        case ResolutionUnitTag:
          bad = !f.First(e, v);
          page.ResolutionUnit = static_cast<std::uint16_t>(v);
          page.ResolutionUnitOffset = e.Type == 3 ? e.ValueOffset : 0;
          break;
        case ExtraSamplesTag:
          page.ExtraSamples = static_cast<std::uint16_t>(e.Count);
          break;
        case SampleFormatTag:
          bad = !f.Values(e, values);
          if (!bad && !values.empty())
          {
            page.SampleFormat = static_cast<std::uint16_t>(values[0]);
          }
          break;
        case XResolutionTag:
          bad = !f.Rational(e, page.XResolution);
          page.HasResolution = true;
          page.XResolutionOffset = e.Type == 5 ? e.ValueOffset : 0;
          break;
        case YResolutionTag:
          bad = !f.Rational(e, page.YResolution);
          page.YResolutionOffset = e.Type == 5 ? e.ValueOffset : 0;
          break;
        case StripOffsets:
        case TileOffsets:
          page.Tiled = e.Tag == TileOffsets;
          bad = !f.Values(e, offsets);
          break;
        case StripByteCounts:
        case TileByteCounts:
          bad = !f.Values(e, counts);
          break;
        case RowsPerStripTag:
          bad = !f.First(e, rowsPerStrip);
          break;
        case TileWidthTag:
          bad = !f.First(e, tileWidth);
          break;
        case TileLengthTag:
          bad = !f.First(e, tileLength);
          break;
        case ColorMapTag:
          page.ColorMapEntries = e.Count / 3;
          if (first && e.Count <= MaximumColorMapValues && e.Count % 3 == 0)
          {
            bad = !f.Values(e, values);
            page.ColorMap.assign(values.begin(), values.end());
          }
          break;
        case LsmInfoTag:
          if (first && TypeSize(e.Type) != 0 && e.Count <= MaximumLsmBlock)
          {
            std::string bytes;
            bad = !f.Bytes(Entry{ e.Tag, 7, e.Count * TypeSize(e.Type), e.ValueOffset }, bytes);
            page.LsmInfo.assign(bytes.begin(), bytes.end());
          }
          break;
        case ImageDescriptionTag:
          if (first)
          {
            bad = !f.Bytes(e, page.ImageDescription);
          }
          break;
        case SoftwareTag:
          if (first)
          {
            bad = !f.Bytes(e, page.Software);
          }
          break;
        case IJMetadataByteCountsTag:
          ijCounts = e;
          haveIJCounts = first;
          break;
        case IJMetadataTag:
          ijData = e;
          haveIJData = first;
          break;
        default:
          break;
      }
      if (bad)
      {
        badTag = std::to_string(e.Tag);
      }
    }
    if (f.OverBudget)
    {
      return Ordinal(index) +
        ": the directories reference more data than the file holds (they share or overlap " +
        "their entries): the file is corrupt";
    }
    if (bad)
    {
      return Ordinal(index) + ": tag " + badTag +
        " is corrupt or points past the end of the file (truncated?)";
    }
    if (page.HasResolution && page.YResolution == 0.0)
    {
      page.YResolution = page.XResolution;
    }
    const bool lsm = first ? !page.LsmInfo.empty() : structure.IsLsm();
    if (lsm && bitsEntry.Count == 2 && bitsEntry.Type == 3)
    {
      FixLsmBitsPerSample(f, bitsEntry, counts, page, structure.Patches);
    }
    if (page.Photometric == 3 && (photometricEntry.Type == 3 || photometricEntry.Type == 4))
    {
      // A palette page: the decoder is to see min-is-black and return the stored indices.
      const std::size_t size = TypeSize(photometricEntry.Type);
      TiffPatch patch{ photometricEntry.ValueOffset, std::vector<std::uint8_t>(size, 0) };
      patch.Bytes[f.BigEndian ? size - 1 : 0] = 1;
      structure.Patches.push_back(std::move(patch));
    }
    if (first && !page.LsmInfo.empty())
    {
      // The ChannelColors block: its first uint32 is its size (little-endian, as LSM files).
      const std::uint64_t at = LsmChannelColorsOffset(page.LsmInfo);
      std::uint64_t size = 0;
      if (at >= 8 && f.ReadUInt(at, 4, size))
      {
        size = std::min({ size, f.Size - at, MaximumLsmBlock });
        structure.LsmChannelColors.resize(static_cast<std::size_t>(size));
        if (!f.Read(at, structure.LsmChannelColors.data(), size))
        {
          structure.LsmChannelColors.clear();
        }
      }
    }
    if (haveIJCounts && haveIJData)
    {
      std::vector<std::uint64_t> c;
      std::string bytes;
      if (f.Values(ijCounts, c) && f.Bytes(ijData, bytes))
      {
        page.IJMetadataByteCounts.assign(c.begin(), c.end());
        page.IJMetadata.assign(bytes.begin(), bytes.end());
      }
    }
    if (page.Width == 0 || page.Height == 0)
    {
      return Ordinal(index) + " has no image size (ImageWidth/ImageLength missing or 0)";
    }
    if (page.Width > MaximumSide || page.Height > MaximumSide)
    {
      return Ordinal(index) + " is " + std::to_string(page.Width) + "x" +
        std::to_string(page.Height) + " pixels: more than " + std::to_string(MaximumSide) +
        " across or down is not supported";
    }
    if (page.SamplesPerPixel == 0)
    {
      return Ordinal(index) + " has 0 samples per pixel";
    }
    if (page.Tiled)
    {
      std::uint64_t tileBytes = 0;
      if (tileWidth == 0 || tileLength == 0)
      {
        return Ordinal(index) + " has tiles but no tile size (TileWidth/TileLength missing or 0)";
      }
      if (!CheckedProduct({ tileWidth, tileLength, page.SamplesPerPixel,
                            std::max<std::uint64_t>(page.BitsPerSample, 1) },
            tileBytes) ||
        tileBytes / 8 > MaximumTileBytes)
      {
        return Ordinal(index) + "'s tiles are " + std::to_string(tileWidth) + "x" +
          std::to_string(tileLength) + " pixels: larger than " + FormatBytes(MaximumTileBytes) +
          " decoded is not supported";
      }
    }
    std::uint64_t stripBytes = 0;
    if (!page.Tiled && page.PlanarConfiguration == 2 &&
      (!CheckedProduct({ rowsPerStrip, page.Width, std::max<std::uint64_t>(page.BitsPerSample, 1) },
         stripBytes) ||
        stripBytes / 8 > MaximumTileBytes))
    {
      // OpenImageIO 2.4 allocates RowsPerStrip rows per channel plane, even beyond the height.
      return Ordinal(index) + " declares " + std::to_string(rowsPerStrip) +
        " rows per strip of separate channel planes: strips larger than " +
        FormatBytes(MaximumTileBytes) + " decoded are not supported";
    }
    if (offsets.empty())
    {
      return Ordinal(index) + " has no strip or tile offsets";
    }
    if (counts.size() < offsets.size())
    {
      return Ordinal(index) + " lacks byte counts for its " + std::to_string(offsets.size()) +
        (page.Tiled ? " tiles" : " strips");
    }
    page.DataBlocks = offsets.size();
    std::uint64_t dataBytes = 0;
    bool wraps = false;
    for (std::size_t b = 0; b < offsets.size(); ++b)
    {
      std::uint64_t end = 0;
      if (counts[b] > 0)
      {
        // offset + count may wrap around 2^64 in a BigTIFF.
        wraps = wraps || __builtin_add_overflow(offsets[b], counts[b], &end);
        page.DataEnd = std::max(page.DataEnd, end);
        if (__builtin_add_overflow(dataBytes, counts[b], &dataBytes))
        {
          dataBytes = std::numeric_limits<std::uint64_t>::max(); // (overlapping strips)
        }
      }
    }
    if (wraps || page.DataEnd > f.Size)
    {
      std::ostringstream msg;
      msg << Ordinal(index) << "'s pixel data " << (page.Reduced ? "(a thumbnail) " : "")
          << "ends ";
      if (wraps)
      {
        msg << "beyond byte 2^64";
      }
      else
      {
        msg << "at byte " << page.DataEnd;
      }
      msg << ", past the end of the file (" << f.Size << " bytes): the file is truncated";
      return msg.str();
    }
    // Uncompressed samples must all be there: a page declaring 65535 x 65535 pixels over a few
    // bytes of strips is refused here, before anything is allocated for it.
    std::uint64_t bits = 0;
    const bool sized = CheckedProduct({ page.Width, page.Height, page.SamplesPerPixel,
                                        std::max<std::uint64_t>(page.BitsPerSample, 1) },
      bits);
    if (page.Compression == 1 && (!sized || dataBytes < (bits + 7) / 8))
    {
      std::ostringstream msg;
      msg << Ordinal(index) << "'s " << (page.Tiled ? "tiles" : "strips") << " hold " << dataBytes
          << " bytes, but its " << page.Width << "x" << page.Height << "x" << page.SamplesPerPixel
          << " uncompressed samples of " << page.BitsPerSample << " bits need ";
      if (sized)
      {
        msg << (bits + 7) / 8 << " bytes";
      }
      else
      {
        msg << "more than 2^64 bits";
      }
      msg << ": the file is truncated or corrupt";
      return msg.str();
    }
    // Each uncompressed strip must hold its own rows: the sum above can hide one that is short
    // (libtiff then reads it differently for a whole page and for a box of rows).
    if (page.Compression == 1 && !page.Tiled && sized)
    {
      const std::uint64_t planes = page.PlanarConfiguration == 2 ? page.SamplesPerPixel : 1;
      const std::uint64_t rowBytes = (page.Width * (page.SamplesPerPixel / planes) *
                                         std::max<std::uint64_t>(page.BitsPerSample, 1) +
                                       7) /
        8;
      const std::uint64_t rows =
        rowsPerStrip > 0 ? std::min<std::uint64_t>(rowsPerStrip, page.Height) : page.Height;
      const std::uint64_t perPlane = (page.Height + rows - 1) / rows;
      for (std::size_t b = 0; b < offsets.size() && b < perPlane * planes; ++b)
      {
        const std::uint64_t firstRow = (b % perPlane) * rows;
        const std::uint64_t need = std::min(rows, page.Height - firstRow) * rowBytes;
        if (counts[b] < need)
        {
          return Ordinal(index) + "'s strip " + std::to_string(b) + " holds " +
            std::to_string(counts[b]) + " bytes, but its rows of uncompressed samples need " +
            std::to_string(need) + ": the file is truncated or corrupt";
        }
      }
    }
    structure.Pages.push_back(std::move(page));

    next = f.Decode(block.data() + n * entrySize, big ? 8 : 4);
  }
  if (structure.Pages.empty())
  {
    return "the file has no pages";
  }
  return std::string();
}

void ToTiffRational(double value, std::uint32_t& numerator, std::uint32_t& denominator)
{
  const double limit = 4294967295.0;
  numerator = denominator = 1;
  if (!(value > 0.0) || !std::isfinite(value))
  {
    return;
  }
  for (double scale = 1e9; scale >= 1.0; scale /= 10.0)
  {
    // value >= 1: a power-of-ten denominator; value < 1: a power-of-ten numerator.
    const double other = value >= 1.0 ? std::round(value * scale) : std::round(scale / value);
    if (other <= limit && other >= 1.0)
    {
      numerator = static_cast<std::uint32_t>(value >= 1.0 ? other : scale);
      denominator = static_cast<std::uint32_t>(value >= 1.0 ? scale : other);
      return;
    }
  }
  numerator = value >= 1.0 ? static_cast<std::uint32_t>(limit) : 1;
  denominator = value >= 1.0 ? 1 : static_cast<std::uint32_t>(limit);
}

std::string RewriteTiffResolution(
  const std::string& path, double xResolution, double yResolution, int resolutionUnit)
{
  TiffStructure structure;
  if (std::string problem = ReadTiffStructure(path, structure); !problem.empty())
  {
    return problem;
  }
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  if (!file)
  {
    return "cannot open the file for update (" + std::string(std::strerror(errno)) + ")";
  }
  auto put = [&](std::uint64_t offset, std::uint64_t value, int size)
  {
    unsigned char b[4];
    for (int i = 0; i < size; ++i)
    {
      const int shift = structure.BigEndian ? 8 * (size - 1 - i) : 8 * i;
      b[i] = static_cast<unsigned char>(value >> shift);
    }
    file.seekp(static_cast<std::streamoff>(offset));
    file.write(reinterpret_cast<const char*>(b), size);
  };
  std::uint32_t xn, xd, yn, yd;
  ToTiffRational(xResolution, xn, xd);
  ToTiffRational(yResolution, yn, yd);
  for (std::size_t i = 0; i < structure.Pages.size(); ++i)
  {
    const TiffPage& page = structure.Pages[i];
    if (!page.XResolutionOffset || !page.YResolutionOffset || !page.ResolutionUnitOffset)
    {
      return "page " + std::to_string(i) + " lacks rational X/YResolution or ResolutionUnit tags";
    }
    put(page.XResolutionOffset, xn, 4);
    put(page.XResolutionOffset + 4, xd, 4);
    put(page.YResolutionOffset, yn, 4);
    put(page.YResolutionOffset + 4, yd, 4);
    put(page.ResolutionUnitOffset, static_cast<std::uint64_t>(resolutionUnit), 2);
  }
  file.flush();
  if (!file)
  {
    return "cannot update the resolution tags (" + std::string(std::strerror(errno)) + ")";
  }
  return std::string();
}

std::string DescribeSampleType(const TiffPage& page)
{
  const std::string bits = std::to_string(page.BitsPerSample);
  switch (page.SampleFormat)
  {
    case 1:
    case 4:
      return page.BitsPerSample < 8 ? bits + "-bit" : "uint" + bits;
    case 2:
      return "int" + bits;
    case 3:
      return "float" + bits;
    case 5: // BitsPerSample counts both parts
      return "complex int" + std::to_string(page.BitsPerSample / 2);
    case 6:
      return "complex float" + std::to_string(page.BitsPerSample / 2);
    default:
      return "sample format " + std::to_string(page.SampleFormat) + " (" + bits + " bits)";
  }
}

std::string DescribeCompression(std::uint16_t compression)
{
  switch (compression)
  {
    case 1:
      return "none";
    case 2:
      return "CCITT RLE";
    case 3:
      return "CCITT G3";
    case 4:
      return "CCITT G4";
    case 5:
      return "LZW";
    case 6:
    case 7:
      return "JPEG";
    case 8:
    case 32946:
      return "Deflate";
    case 32773:
      return "PackBits";
    case 34925:
      return "LZMA";
    case 50000:
      return "Zstandard";
    default:
      return "compression " + std::to_string(compression);
  }
}

std::string DescribePhotometric(std::uint16_t photometric)
{
  switch (photometric)
  {
    case 0:
      return "min-is-white";
    case 1:
      return "min-is-black";
    case 2:
      return "RGB";
    case 3:
      return "palette";
    case 4:
      return "transparency mask";
    case 5:
      return "CMYK";
    case 6:
      return "YCbCr";
    case 8:
      return "CIE L*a*b*";
    case 0xFFFF:
      return "missing";
    default:
      return "photometric " + std::to_string(photometric);
  }
}

} // namespace confocal::io
