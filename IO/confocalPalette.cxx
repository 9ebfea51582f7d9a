#include "confocalPalette.h"

#include <algorithm>

namespace confocal::io
{

bool LookupTableColor(const std::vector<std::uint16_t>& red,
  const std::vector<std::uint16_t>& green, const std::vector<std::uint16_t>& blue,
  std::array<double, 3>& colour)
{
  const std::size_t n = red.size();
  if (n == 0 || green.size() != n || blue.size() != n)
  {
    return false;
  }
  bool grey = true;
  std::size_t brightest = 0;
  unsigned long best = 0;
  std::uint16_t top = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    grey = grey && red[i] == green[i] && green[i] == blue[i];
    const unsigned long sum = static_cast<unsigned long>(red[i]) + green[i] + blue[i];
    if (sum >= best)
    {
      best = sum;
      brightest = i;
    }
    top = std::max({ top, red[i], green[i], blue[i] });
  }
  if (grey || top == 0)
  {
    return false;
  }
  colour = { static_cast<double>(red[brightest]) / top, static_cast<double>(green[brightest]) / top,
    static_cast<double>(blue[brightest]) / top };
  return true;
}

} // namespace confocal::io
