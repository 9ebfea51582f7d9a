#include "confocalMemory.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/resource.h>

namespace confocal::io
{
namespace
{
constexpr std::uint64_t Unlimited = std::numeric_limits<std::uint64_t>::max();

// A size such as "2G", "512M", "1048576" (bytes); false if it is not one.
bool ParseSize(const char* text, std::uint64_t& bytes)
{
  if (!text || !*text)
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (end == text || errno == ERANGE || *text == '-')
  {
    return false;
  }
  std::uint64_t scale = 1;
  switch (std::toupper(static_cast<unsigned char>(*end)))
  {
    case '\0':
      break;
    case 'K':
      scale = 1ULL << 10;
      break;
    case 'M':
      scale = 1ULL << 20;
      break;
    case 'G':
      scale = 1ULL << 30;
      break;
    case 'T':
      scale = 1ULL << 40;
      break;
    default:
      return false;
  }
  if (*end && end[1] && !(std::toupper(static_cast<unsigned char>(end[1])) == 'B' && !end[2]))
  {
    return false; // "2G" and "2GB" are sizes, "2Gx" is not
  }
  return CheckedProduct({ value, scale }, bytes);
}

// The value in kB of a "Key:   123 kB" line of a /proc file, in bytes.
bool ProcField(const char* file, const std::string& key, std::uint64_t& bytes)
{
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, key.size() + 1, key + ":") == 0)
    {
      std::istringstream fields(line.substr(key.size() + 1));
      std::uint64_t kb = 0;
      if (fields >> kb)
      {
        bytes = kb * 1024;
        return true;
      }
    }
  }
  return false;
}

// The room under the cgroup v2 memory.max of this process, if it has one.
bool CgroupRoom(std::uint64_t& bytes)
{
  std::ifstream cgroup("/proc/self/cgroup");
  std::string line;
  while (std::getline(cgroup, line))
  {
    if (line.compare(0, 3, "0::") != 0)
    {
      continue;
    }
    const std::string dir = "/sys/fs/cgroup" + line.substr(3);
    std::ifstream maxFile(dir + "/memory.max"), currentFile(dir + "/memory.current");
    std::string max;
    std::uint64_t limit = 0, current = 0;
    if (!(maxFile >> max) || max == "max" || !ParseSize(max.c_str(), limit) ||
      !(currentFile >> current))
    {
      return false;
    }
    bytes = limit > current ? limit - current : 0;
    return true;
  }
  return false;
}
} // namespace

bool CheckedProduct(std::initializer_list<std::uint64_t> factors, std::uint64_t& product)
{
  std::uint64_t p = 1;
  for (const std::uint64_t f : factors)
  {
    if (__builtin_mul_overflow(p, f, &p))
    {
      return false;
    }
  }
  product = p;
  return true;
}

std::uint64_t AvailableMemoryBytes(std::string* limitedBy)
{
  std::uint64_t available = Unlimited;
  std::string source = "nothing";
  auto consider = [&](std::uint64_t bytes, const char* name)
  {
    if (bytes < available)
    {
      available = bytes;
      source = name;
    }
  };
  std::uint64_t bytes = 0;
  if (ProcField("/proc/meminfo", "MemAvailable", bytes))
  {
    consider(bytes, "MemAvailable");
  }
  if (CgroupRoom(bytes))
  {
    consider(bytes, "cgroup memory.max");
  }
  struct rlimit limit;
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
  {
    std::uint64_t used = 0;
    ProcField("/proc/self/status", "VmSize", used);
    const auto cap = static_cast<std::uint64_t>(limit.rlim_cur);
    consider(cap > used ? cap - used : 0, "RLIMIT_AS");
  }
  if (ParseSize(std::getenv("CONFOCAL_MEMORY_LIMIT"), bytes))
  {
    consider(bytes, "CONFOCAL_MEMORY_LIMIT");
  }
  if (limitedBy)
  {
    *limitedBy = source;
  }
  return available;
}

std::string CheckMemory(std::uint64_t bytes, const std::string& what)
{
  std::string source;
  const std::uint64_t available = AvailableMemoryBytes(&source);
  if (bytes <= available)
  {
    return std::string();
  }
  return what + " needs " + FormatBytes(bytes) + " but only " + FormatBytes(available) +
    " of memory is available (" + source + ")";
}

std::string FormatBytes(std::uint64_t bytes)
{
  static const char* units[] = { "B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB" };
  if (bytes < 1024)
  {
    return std::to_string(bytes) + " B";
  }
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1024.0 && unit < 6)
  {
    value /= 1024.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
  return text;
}

} // namespace confocal::io
