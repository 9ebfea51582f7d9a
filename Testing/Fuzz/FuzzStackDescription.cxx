// libFuzzer target: the input becomes the ImageDescription (OME-XML, ImageJ or anything) and
// optionally the ImageJ IJMetadata tags of a small, valid multi-page TIFF, so that the fuzzer
// spends its time in the metadata kernels (confocalOmeXml, confocalImageJ, confocalStackLayout)
// instead of rediscovering the TIFF format. See docs/hardening.md.
//
// Input layout: byte 0 configures the TIFF, then the description up to the first NUL; with
// IJMetadata on, after that NUL one byte k (counts), k little-endian uint16 byte counts, and the
// IJMetadata bytes. Configuration bits: 0-2 pages - 1 (1 to 8); 3-4 samples: uint8, uint16,
// float32, RGB uint8; 5 big-endian; 6 IJMetadata; 7 resolution tags (2 and 4 pixels per cm).
#include "FuzzReaderCommon.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace
{
class TiffBuilder
{
public:
  explicit TiffBuilder(bool bigEndian)
    : BigEndian(bigEndian)
  {
    const char order = bigEndian ? 'M' : 'I';
    this->Bytes = { static_cast<std::uint8_t>(order), static_cast<std::uint8_t>(order) };
    this->Put(42, 2);
    this->Put(0, 4); // first IFD, patched
  }

  void Put(std::uint64_t value, int size)
  {
    for (int i = 0; i < size; ++i)
    {
      const int shift = this->BigEndian ? 8 * (size - 1 - i) : 8 * i;
      this->Bytes.push_back(static_cast<std::uint8_t>(value >> shift));
    }
  }
  void PutAt(std::size_t at, std::uint64_t value, int size)
  {
    for (int i = 0; i < size; ++i)
    {
      const int shift = this->BigEndian ? 8 * (size - 1 - i) : 8 * i;
      this->Bytes[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(value >> shift);
    }
  }
  // Appends raw bytes (word-aligned) and returns their offset.
  std::uint32_t Blob(const std::uint8_t* data, std::size_t size)
  {
    if (this->Bytes.size() % 2)
    {
      this->Bytes.push_back(0);
    }
    const auto at = static_cast<std::uint32_t>(this->Bytes.size());
    this->Bytes.insert(this->Bytes.end(), data, data + size);
    return at;
  }

  struct Entry
  {
    std::uint16_t Tag, Type;
    std::uint32_t Count, Value; // Value: inline (SHORT/LONG with count 1) or an offset
  };

  // Writes an IFD with `entries` (sorted by tag here); returns the offset of its next pointer.
  std::size_t Directory(std::vector<Entry> entries, std::size_t previousNext)
  {
    std::sort(
      entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.Tag < b.Tag; });
    if (this->Bytes.size() % 2)
    {
      this->Bytes.push_back(0);
    }
    this->PutAt(previousNext, this->Bytes.size(), 4);
    this->Put(entries.size(), 2);
    for (const Entry& e : entries)
    {
      this->Put(e.Tag, 2);
      this->Put(e.Type, 2);
      this->Put(e.Count, 4);
      if (e.Type == 3 && e.Count == 1)
      {
        this->Put(e.Value, 2);
        this->Put(0, 2);
      }
      else
      {
        this->Put(e.Value, 4);
      }
    }
    const std::size_t next = this->Bytes.size();
    this->Put(0, 4);
    return next;
  }

  bool BigEndian;
  std::vector<std::uint8_t> Bytes;
};
} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  confocalfuzz::Initialize();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
  {
    return 0;
  }
  const std::uint8_t config = data[0];
  const int pages = 1 + (config & 7);
  const int kind = (config >> 3) & 3;
  const bool bigEndian = config & 0x20;
  const bool withIJMetadata = config & 0x40;
  const bool withResolution = config & 0x80;
  const std::uint8_t* text = data + 1;
  const std::size_t rest = size - 1;
  const auto nul = static_cast<const std::uint8_t*>(std::memchr(text, 0, rest));
  const std::size_t textSize = nul ? static_cast<std::size_t>(nul - text) : rest;

  const int width = 5, height = 3;
  const int samples = kind == 3 ? 3 : 1;
  const int bits = kind == 1 ? 16 : kind == 2 ? 32 : 8;
  const int format = kind == 2 ? 3 : 1;
  TiffBuilder tiff(bigEndian);

  std::vector<std::uint8_t> description(text, text + textSize);
  description.push_back(0);
  const std::uint32_t descriptionAt = tiff.Blob(description.data(), description.size());
  std::uint32_t ijCountsAt = 0, ijDataAt = 0, ijCounts = 0, ijBytes = 0;
  if (withIJMetadata && nul && rest > textSize + 1)
  {
    const std::uint8_t* p = nul + 1;
    const std::uint8_t* end = data + size;
    const std::size_t wanted = *p++;
    const std::size_t k = std::min<std::size_t>(wanted, static_cast<std::size_t>(end - p) / 2);
    std::vector<std::uint8_t> counts;
    for (std::size_t i = 0; i < k; ++i, p += 2)
    {
      const std::uint32_t count = p[0] | (p[1] << 8);
      for (int b = 0; b < 4; ++b) // LONG, in the file's byte order
      {
        counts.push_back(static_cast<std::uint8_t>(count >> (bigEndian ? 8 * (3 - b) : 8 * b)));
      }
    }
    ijCounts = static_cast<std::uint32_t>(k);
    ijBytes = static_cast<std::uint32_t>(end - p);
    if (ijCounts > 0 && ijBytes > 0)
    {
      ijCountsAt = tiff.Blob(counts.data(), counts.size());
      ijDataAt = tiff.Blob(p, ijBytes);
    }
  }
  std::uint32_t resolutionAt = 0;
  if (withResolution)
  {
    TiffBuilder values(bigEndian);
    values.Bytes.clear();
    values.Put(2, 4);
    values.Put(1, 4);
    values.Put(4, 4);
    values.Put(1, 4);
    resolutionAt = tiff.Blob(values.Bytes.data(), values.Bytes.size());
  }
  std::uint32_t bitsAt = 0;
  if (samples == 3)
  {
    TiffBuilder values(bigEndian);
    values.Bytes.clear();
    values.Put(8, 2);
    values.Put(8, 2);
    values.Put(8, 2);
    bitsAt = tiff.Blob(values.Bytes.data(), values.Bytes.size());
  }

  std::size_t next = 4;
  const std::size_t pageBytes = static_cast<std::size_t>(width) * height * samples * bits / 8;
  for (int page = 0; page < pages; ++page)
  {
    std::vector<std::uint8_t> pixels(pageBytes);
    for (std::size_t i = 0; i < pixels.size(); ++i)
    {
      pixels[i] = static_cast<std::uint8_t>(i * 7 + static_cast<std::size_t>(page) * 31);
    }
    if (format == 3)
    {
      for (std::size_t i = 0; i + 3 < pixels.size(); i += 4) // finite float32s
      {
        const float v = static_cast<float>(i) * 0.5f + static_cast<float>(page);
        std::uint32_t b;
        std::memcpy(&b, &v, 4);
        for (int k = 0; k < 4; ++k)
        {
          pixels[i + static_cast<std::size_t>(k)] =
            static_cast<std::uint8_t>(b >> (bigEndian ? 8 * (3 - k) : 8 * k));
        }
      }
    }
    const std::uint32_t pixelsAt = tiff.Blob(pixels.data(), pixels.size());
    std::vector<TiffBuilder::Entry> entries = {
      { 256, 3, 1, static_cast<std::uint32_t>(width) },
      { 257, 3, 1, static_cast<std::uint32_t>(height) },
      { 258, 3, static_cast<std::uint32_t>(samples),
        samples == 3 ? bitsAt : static_cast<std::uint32_t>(bits) },
      { 259, 3, 1, 1 },
      { 262, 3, 1, samples == 3 ? 2u : 1u },
      { 273, 4, 1, pixelsAt },
      { 277, 3, 1, static_cast<std::uint32_t>(samples) },
      { 278, 3, 1, static_cast<std::uint32_t>(height) },
      { 279, 4, 1, static_cast<std::uint32_t>(pageBytes) },
      { 339, 3, 1, static_cast<std::uint32_t>(format) },
    };
    if (page == 0)
    {
      entries.push_back({ 270, 2, static_cast<std::uint32_t>(description.size()), descriptionAt });
      if (ijCountsAt)
      {
        entries.push_back({ 50838, 4, ijCounts, ijCountsAt });
        entries.push_back({ 50839, 1, ijBytes, ijDataAt });
      }
    }
    if (withResolution)
    {
      entries.push_back({ 282, 5, 1, resolutionAt });
      entries.push_back({ 283, 5, 1, resolutionAt + 8 });
      entries.push_back({ 296, 3, 1, 3 });
    }
    next = tiff.Directory(entries, next);
  }
  confocalfuzz::ReadAndCheck(confocalfuzz::WriteInput(tiff.Bytes.data(), tiff.Bytes.size()));
  return 0;
}
