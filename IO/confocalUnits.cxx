#include "confocalUnits.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace confocal::io
{

double MicrometresPerUnit(const std::string& unit)
{
  // Trim blanks and lower-case ASCII letters (multi-byte UTF-8 symbols are left alone).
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
