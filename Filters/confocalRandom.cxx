#include "confocalRandom.h"

#include <array>
#include <cmath>

namespace confocal::filters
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

const CounterRandom::ZigguratTables& CounterRandom::Ziggurat()
{
  static const ZigguratTables tables = []()
  {
    // 256 layers of equal area v; r is the start of the tail (Marsaglia and Tsang 2000).
    const double r = 3.6541528853610088;
    const double v = 4.92867323399e-3;
    ZigguratTables z{};
    z.X[0] = v / std::exp(-0.5 * r * r);
    z.X[1] = r;
    for (int i = 2; i < 256; ++i)
    {
      const double previous = z.X[i - 1];
      z.X[i] = std::sqrt(-2.0 * std::log(v / previous + std::exp(-0.5 * previous * previous)));
    }
    z.X[256] = 0.0;
    for (int i = 0; i <= 256; ++i)
    {
      z.F[i] = std::exp(-0.5 * z.X[i] * z.X[i]);
    }
    return z;
  }();
  return tables;
}

} // namespace confocal::filters
