#include "confocalUnits.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace confocal::io
{

namespace
{
// Trims blanks and lower-cases ASCII letters (multi-byte UTF-8 symbols are left alone).
std::string Normalised(const std::string& unit)
{
  std::size_t b = 0, e = unit.size();
  while (b < e && std::isspace(static_cast<unsigned char>(unit[b])))
  {
    ++b;
  }
  while (e > b && std::isspace(static_cast<unsigned char>(unit[e - 1])))
  {
    --e;
  }
  std::string u = unit.substr(b, e - b);
  std::transform(u.begin(), u.end(), u.begin(),
    [](unsigned char c)
    { return c < 128 ? static_cast<char>(std::tolower(c)) : static_cast<char>(c); });
  return u;
}
} // namespace

double MicrometresPerUnit(const std::string& unit)
{
  const std::string u = Normalised(unit);

  static const std::pair<const char*, double> table[] = { { "um", 1.0 }, { "micron", 1.0 },
    { "microns", 1.0 }, { "micrometer", 1.0 }, { "micrometers", 1.0 }, { "micrometre", 1.0 },
    { "micrometres", 1.0 }, { "\\u00b5m", 1.0 }, // ImageJ's escaped micro sign
    { "\xc2\xb5m", 1.0 },                        // U+00B5 MICRO SIGN in UTF-8
    { "\xce\xbcm", 1.0 },                        // U+03BC GREEK SMALL LETTER MU in UTF-8
    { "\xb5m", 1.0 },                            // U+00B5 in Latin-1
    { "nm", 1e-3 }, { "nanometer", 1e-3 }, { "nanometers", 1e-3 }, { "nanometre", 1e-3 },
    { "nanometres", 1e-3 }, { "pm", 1e-6 }, { "\xc3\x85", 1e-4 }, { "\xe2\x84\xab", 1e-4 },
    { "angstrom", 1e-4 }, { "mm", 1e3 }, { "millimeter", 1e3 }, { "millimeters", 1e3 },
    { "millimetre", 1e3 }, { "millimetres", 1e3 }, { "cm", 1e4 }, { "centimeter", 1e4 },
    { "centimeters", 1e4 }, { "centimetre", 1e4 }, { "centimetres", 1e4 }, { "m", 1e6 },
    { "meter", 1e6 }, { "meters", 1e6 }, { "metre", 1e6 }, { "metres", 1e6 }, { "inch", 25400.0 },
    { "inches", 25400.0 }, { "in", 25400.0 } };
  for (const auto& entry : table)
  {
    if (u == entry.first)
    {
      return entry.second;
    }
  }
  return 0.0;
}

double SecondsPerUnit(const std::string& unit)
{
  const std::string u = Normalised(unit);
  static const std::pair<const char*, double> table[] = { { "s", 1.0 }, { "sec", 1.0 },
    { "second", 1.0 }, { "seconds", 1.0 }, { "ms", 1e-3 }, { "msec", 1e-3 },
    { "millisecond", 1e-3 }, { "milliseconds", 1e-3 }, { "\\u00b5s", 1e-6 }, { "\xc2\xb5s", 1e-6 },
    { "\xce\xbcs", 1e-6 }, { "us", 1e-6 }, { "usec", 1e-6 }, { "microsecond", 1e-6 },
    { "microseconds", 1e-6 }, { "ns", 1e-9 }, { "nanosecond", 1e-9 }, { "nanoseconds", 1e-9 },
    { "min", 60.0 }, { "minute", 60.0 }, { "minutes", 60.0 }, { "h", 3600.0 }, { "hr", 3600.0 },
    { "hour", 3600.0 }, { "hours", 3600.0 }, { "d", 86400.0 }, { "day", 86400.0 },
    { "days", 86400.0 } };
  for (const auto& entry : table)
  {
    if (u == entry.first)
    {
      return entry.second;
    }
  }
  return 0.0;
}

double MicrometresPerResolutionUnit(int resolutionUnit)
{
  switch (resolutionUnit)
  {
    case 2:
      return 25400.0;
    case 3:
      return 10000.0;
    default:
      return 0.0;
  }
}

} // namespace confocal::io
