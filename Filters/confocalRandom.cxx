#include "confocalRandom.h"

#include <array>
#include <cmath>

namespace confocal
{

double LogFactorial(long long k)
{
  static const std::array<double, 128> table = []()
  {
    std::array<double, 128> t{};
    for (size_t i = 1; i < t.size(); ++i)
    {
      t[i] = t[i - 1] + std::log(static_cast<double>(i));
    }
    return t;
  }();
  if (k < 128)
  {
    return table[static_cast<size_t>(k < 0 ? 0 : k)];
  }
  // ln Gamma(x) for x = k + 1 by Stirling's series.
  const double x = static_cast<double>(k) + 1.0;
  const double x2 = x * x;
  return (x - 0.5) * std::log(x) - x + 0.91893853320467274178 +
    (1.0 / 12.0 - (1.0 / 360.0 - 1.0 / (1260.0 * x2)) / x2) / x;
}

} // namespace confocal
