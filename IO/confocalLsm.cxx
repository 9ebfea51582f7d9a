#include "confocalLsm.h"

#include <algorithm>
#include <cstring>

namespace confocal::io
{
namespace
{

// CZ_LSMINFO's MagicNumber: LSM 1.3 and LSM 3.0 and later.
constexpr std::uint32_t MagicOld = 0x0300494C;
constexpr std::uint32_t MagicNew = 0x0400494C;
// The record up to TimeIntervall (offset 112, a double) is what this reader needs.
constexpr std::size_t MinimumRecord = 120;
// DimensionP and DimensionM (LSM 4.0 and later) lie at 264 and 268.
constexpr std::size_t PositionsEnd = 272;
constexpr std::size_t MaximumChannels = 4096;

std::uint32_t U32(const std::vector<std::uint8_t>& b, std::size_t at)
{
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
    static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

int I32(const std::vector<std::uint8_t>& b, std::size_t at)
{
  const std::uint32_t u = U32(b, at);
  std::int32_t i;
  std::memcpy(&i, &u, sizeof i);
  return i;
}

double F64(const std::vector<std::uint8_t>& b, std::size_t at)
{
  std::uint64_t u = 0;
  for (int k = 7; k >= 0; --k)
  {
    u = u << 8 | b[at + static_cast<std::size_t>(k)];
  }
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}

} // namespace

std::string ParseLsmInfo(const std::vector<std::uint8_t>& record, LsmInfo& info)
{
  info = LsmInfo();
  if (record.size() < 8)
  {
    return "its CZ_LSMINFO record (tag 34412) is " + std::to_string(record.size()) +
      " bytes: it is no LSM record";
  }
  const std::uint32_t magic = U32(record, 0);
  if (magic != MagicOld && magic != MagicNew)
  {
    return "its CZ_LSMINFO record (tag 34412) has the magic number " + std::to_string(magic) +
      ", not an LSM one (" + std::to_string(MagicOld) + " or " + std::to_string(MagicNew) + ")";
  }
  // StructureSize says how much of the record the writer filled in.
  const int declared = I32(record, 4);
  const std::size_t size =
    declared > 0 ? std::min(record.size(), static_cast<std::size_t>(declared)) : 0;
  if (size < MinimumRecord)
  {
    return "its CZ_LSMINFO record (tag 34412) is " + std::to_string(size) +
      " bytes, too short for the " + std::to_string(MinimumRecord) + " bytes read here";
  }
  info.DimensionX = I32(record, 8);
  info.DimensionY = I32(record, 12);
  info.DimensionZ = I32(record, 16);
  info.DimensionChannels = I32(record, 20);
  info.DimensionTime = I32(record, 24);
  info.DataType = I32(record, 28);
  for (int i = 0; i < 3; ++i)
  {
    info.VoxelSize[i] = F64(record, 40 + 8 * static_cast<std::size_t>(i));
  }
  info.ScanType = static_cast<int>(record[88] | record[89] << 8);
  info.ChannelColorsOffset = U32(record, 108);
  info.TimeInterval = F64(record, 112);
  if (size >= PositionsEnd)
  {
    info.DimensionP = I32(record, 264);
    info.DimensionM = I32(record, 268);
  }
  return std::string();
}

std::uint32_t LsmChannelColorsOffset(const std::vector<std::uint8_t>& record)
{
  return record.size() >= MinimumRecord ? U32(record, 108) : 0;
}

std::string ParseLsmChannelColors(const std::vector<std::uint8_t>& block, LsmInfo& info)
{
  info.Colors.clear();
  info.Names.clear();
  if (block.size() < 24)
  {
    return "its LSM ChannelColors block is cut short (" + std::to_string(block.size()) + " bytes)";
  }
  const std::uint32_t colours = U32(block, 4);
  const std::uint32_t names = U32(block, 8);
  const std::uint32_t colourOffset = U32(block, 12);
  const std::uint32_t nameOffset = U32(block, 16);
  if (colours > MaximumChannels || names > MaximumChannels)
  {
    return "its LSM ChannelColors block is corrupt (" + std::to_string(colours) + " colours, " +
      std::to_string(names) + " names)";
  }
  if (colours > 0)
  {
    if (colourOffset > block.size() || 4ull * colours > block.size() - colourOffset)
    {
      return "its LSM ChannelColors block is corrupt (its colours lie past its end)";
    }
    for (std::uint32_t c = 0; c < colours; ++c)
    {
      const std::size_t at = colourOffset + 4 * static_cast<std::size_t>(c);
      info.Colors.push_back({ block[at], block[at + 1], block[at + 2] });
    }
  }
  std::size_t at = nameOffset;
  for (std::uint32_t n = 0; n < names; ++n)
  {
    if (at > block.size() || block.size() - at < 4)
    {
      return "its LSM ChannelColors block is corrupt (its names run past its end)";
    }
    const std::uint32_t length = U32(block, at);
    at += 4;
    if (length > block.size() - at)
    {
      return "its LSM ChannelColors block is corrupt (its names run past its end)";
    }
    std::string name(reinterpret_cast<const char*>(block.data() + at), length);
    name.resize(std::strlen(name.c_str())); // up to the NUL
    info.Names.push_back(name);
    at += length;
  }
  return std::string();
}

bool LsmTimeFirst(int scanType, bool& known)
{
  known = scanType >= 0 && scanType <= 10;
  // 3 "time series plane", 5 "time series mean-of-ROIs", 7 "spline scan", 9 "time series
  // spline plane": dimension orders XYTCZ / XYCTZ, time before z once C is in the samples.
  return scanType == 3 || scanType == 5 || scanType == 7 || scanType == 9;
}

} // namespace confocal::io
