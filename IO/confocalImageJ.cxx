#include "confocalImageJ.h"

#include "confocalUtf8.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace confocal::io
{
namespace
{

std::string Trim(const std::string& s)
{
  const char* blanks = " \t\r\n";
  const auto b = s.find_first_not_of(blanks);
  if (b == std::string::npos)
  {
    return std::string();
  }
  const auto e = s.find_last_not_of(blanks);
  return s.substr(b, e - b + 1);
}

bool ToInt(const std::string& s, int& value)
{
  const char* begin = s.c_str();
  char* end = nullptr;
  const long v = std::strtol(begin, &end, 10);
  if (end == begin || v < 0 || v > 100000000)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

bool ToDouble(const std::string& s, double& value)
{
  const char* begin = s.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(v))
  {
    return false;
  }
  value = v;
  return true;
}

// Shortest text that reads back as the same double (like Java's Double.toString for ImageJ).
std::string Shortest(double v)
{
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  std::string s(buffer, result.ptr);
  if (s.find_first_of(".e") == std::string::npos)
  {
    s += ".0"; // ImageJ writes doubles with a decimal point
  }
  return s;
}

std::uint32_t Read32(const std::uint8_t* p, bool bigEndian)
{
  return bigEndian ? (std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 |
                       std::uint32_t(p[2]) << 8 | std::uint32_t(p[3]))
                   : (std::uint32_t(p[3]) << 24 | std::uint32_t(p[2]) << 16 |
                       std::uint32_t(p[1]) << 8 | std::uint32_t(p[0]));
}

// UTF-16 (either byte order) to UTF-8.
std::string Utf16ToUtf8(const std::uint8_t* p, std::size_t bytes, bool bigEndian)
{
  std::string out;
  for (std::size_t i = 0; i + 1 < bytes; i += 2)
  {
    std::uint32_t c = bigEndian ? (p[i] << 8 | p[i + 1]) : (p[i + 1] << 8 | p[i]);
    if (c >= 0xD800 && c < 0xDC00 && i + 3 < bytes)
    {
      const std::uint32_t low = bigEndian ? (p[i + 2] << 8 | p[i + 3]) : (p[i + 3] << 8 | p[i + 2]);
      c = 0x10000 + ((c - 0xD800) << 10) + (low - 0xDC00);
      i += 2;
    }
    AppendUtf8(out, c);
  }
  return out;
}

} // namespace

ImageJDescription ParseImageJDescription(const std::string& text)
{
  ImageJDescription d;
  if (text.compare(0, 7, "ImageJ=") != 0)
  {
    return d;
  }
  d.IsImageJ = true;
  std::istringstream lines(text);
  std::string line;
  bool haveMin = false, haveMax = false;
  while (std::getline(lines, line))
  {
    const auto eq = line.find('=');
    if (eq == std::string::npos)
    {
      continue;
    }
    const std::string key = Trim(line.substr(0, eq));
    const std::string value = Trim(line.substr(eq + 1));
    if (key == "ImageJ")
    {
      d.Version = value;
    }
    else if (key == "images")
    {
      ToInt(value, d.Images);
    }
    else if (key == "channels")
    {
      ToInt(value, d.Channels);
    }
    else if (key == "slices")
    {
      ToInt(value, d.Slices);
    }
    else if (key == "frames")
    {
      ToInt(value, d.Frames);
    }
    else if (key == "hyperstack")
    {
      d.Hyperstack = value == "true";
    }
    else if (key == "mode")
    {
      d.Mode = value;
    }
    else if (key == "unit")
    {
      d.Unit = value;
    }
    else if (key == "yunit")
    {
      d.YUnit = value;
    }
    else if (key == "zunit")
    {
      d.ZUnit = value;
    }
    else if (key == "spacing")
    {
      d.HasSpacing = ToDouble(value, d.Spacing) && d.Spacing > 0.0;
      if (!d.HasSpacing)
      {
        d.Spacing = 1.0;
      }
    }
    else if (key == "min")
    {
      haveMin = ToDouble(value, d.Min);
    }
    else if (key == "finterval")
    {
      if (!ToDouble(value, d.FrameInterval) || !(d.FrameInterval > 0.0))
      {
        d.FrameInterval = 0.0;
      }
    }
    else if (key == "tunit")
    {
      d.TimeUnit = value;
    }
    else if (key == "max")
    {
      haveMax = ToDouble(value, d.Max);
    }
  }
  d.HasRange = haveMin && haveMax;
  return d;
}

bool ParseImageJMetadata(const std::vector<std::uint8_t>& data,
  const std::vector<std::uint32_t>& byteCounts, ImageJMetadata& metadata)
{
  metadata = ImageJMetadata();
  if (data.size() < 4 || byteCounts.empty())
  {
    return false;
  }
  bool bigEndian;
  if (std::memcmp(data.data(), "IJIJ", 4) == 0)
  {
    bigEndian = true;
  }
  else if (std::memcmp(data.data(), "JIJI", 4) == 0)
  {
    bigEndian = false;
  }
  else
  {
    return false;
  }
  const std::uint32_t headerSize = byteCounts[0];
  if (headerSize < 12 || headerSize > data.size())
  {
    return false;
  }
  const std::size_t types = (headerSize - 4) / 8;
  std::size_t pos = headerSize;
  std::size_t counter = 1;
  for (std::size_t t = 0; t < types; ++t)
  {
    const std::uint8_t* entry = data.data() + 4 + 8 * t;
    char code[5] = { 0, 0, 0, 0, 0 };
    std::memcpy(code, entry, 4);
    if (!bigEndian)
    {
      std::swap(code[0], code[3]);
      std::swap(code[1], code[2]);
    }
    const std::uint32_t count = Read32(entry + 4, bigEndian);
    for (std::uint32_t k = 0; k < count; ++k, ++counter)
    {
      if (counter >= byteCounts.size() || byteCounts[counter] > data.size() - pos)
      {
        return false;
      }
      const std::uint8_t* block = data.data() + pos;
      const std::size_t size = byteCounts[counter];
      if (std::strcmp(code, "labl") == 0)
      {
        metadata.Labels.push_back(Utf16ToUtf8(block, size, bigEndian));
      }
      else if (std::strcmp(code, "luts") == 0 && size == 768)
      {
        metadata.Luts.emplace_back(block, block + size);
      }
      else if (std::strcmp(code, "rang") == 0)
      {
        for (std::size_t b = 0; b + 8 <= size; b += 8)
        {
          std::uint64_t bits = 0;
          for (int i = 0; i < 8; ++i)
          {
            const int shift = bigEndian ? 8 * (7 - i) : 8 * i;
            bits |= std::uint64_t(block[b + static_cast<std::size_t>(i)]) << shift;
          }
          double v;
          std::memcpy(&v, &bits, sizeof v);
          metadata.Ranges.push_back(v);
        }
      }
      pos += size;
    }
  }
  return true;
}

std::string FormatImageJDescription(const ImageJHyperstack& stack)
{
  std::ostringstream s;
  s << "ImageJ=1.53t\n";
  s << "images=" << stack.Channels * stack.Slices * stack.Frames << "\n";
  s << "channels=" << stack.Channels << "\n";
  s << "slices=" << stack.Slices << "\n";
  if (stack.Frames > 1)
  {
    s << "frames=" << stack.Frames << "\n";
  }
  s << "hyperstack=true\n";
  if (stack.Channels > 1)
  {
    s << "mode=composite\n";
  }
  if (!stack.Unit.empty())
  {
    s << "unit=" << stack.Unit << "\n";
    s << "spacing=" << Shortest(stack.Spacing) << "\n";
  }
  s << "loop=false\n";
  if (stack.HasRange)
  {
    s << "min=" << Shortest(stack.Min) << "\n";
    s << "max=" << Shortest(stack.Max) << "\n";
  }
  return s.str();
}

} // namespace confocal::io
