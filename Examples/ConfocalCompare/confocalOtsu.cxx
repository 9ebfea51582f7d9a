#include "confocalOtsu.h"

namespace confocal
{

double OtsuThreshold(const Histogram& histogram)
{
  const std::size_t n = histogram.Counts.size();
  if (n == 0 || histogram.Centres.size() != n)
  {
    throw std::invalid_argument("an empty histogram has no threshold");
  }
  if (n == 1)
  {
    return histogram.Centres[0];
  }
  // Cumulative weights and means from below (class 0 = bins 0..i) and from above (class 1 =
  // bins i+1..n-1), summed in the same order as skimage's numpy.cumsum.
  std::vector<double> weightBelow(n), meanBelow(n), weightAbove(n), meanAbove(n);
  double weight = 0.0, moment = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    weight += histogram.Counts[i];
    moment += histogram.Counts[i] * histogram.Centres[i];
    weightBelow[i] = weight;
    meanBelow[i] = moment / weight;
  }
  weight = 0.0;
  moment = 0.0;
  for (std::size_t i = n; i-- > 0;)
  {
    weight += histogram.Counts[i];
    moment += histogram.Counts[i] * histogram.Centres[i];
    weightAbove[i] = weight;
    meanAbove[i] = moment / weight;
  }
  std::size_t best = 0;
  double bestVariance = -1.0;
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    const double difference = meanBelow[i] - meanAbove[i + 1];
    const double variance = weightBelow[i] * weightAbove[i + 1] * difference * difference;
    // No class is ever empty (0/0): the first bin holds the minimum and the last the maximum.
    if (variance > bestVariance)
    {
      bestVariance = variance;
      best = i;
    }
  }
  return histogram.Centres[best];
}

} // namespace confocal
