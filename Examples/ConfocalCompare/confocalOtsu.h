/**
 * @file confocalOtsu.h
 * @brief Otsu's threshold (1979) of a histogram, and the histograms confocal-compare takes it of.
 *
 * The convention is scikit-image's `skimage.filters.threshold_otsu`, so that it can serve as the
 * oracle: the threshold t is one of the bin centres, class 0 is every bin with centre <= t and
 * class 1 the others (the foreground is "value > t"), and t maximises the between-class
 * variance w0 w1 (m0 - m1)^2 (the first maximum when several bins tie). Integer data has one bin
 * per integer value from its minimum to its maximum (as skimage's histogram of integer images);
 * floating-point data has `bins` equal bins over [min, max] of its finite values.
 */
#ifndef confocalOtsu_h
#define confocalOtsu_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace confocal
{

/// Counts per bin and the bin centres (same length, centres increasing).
struct Histogram
{
  std::vector<double> Counts;
  std::vector<double> Centres;
};

/// The threshold: the centre of the bin that maximises the between-class variance when it and
/// the bins below it form class 0. A histogram of one non-empty bin returns its centre; an
/// empty histogram throws std::invalid_argument.
double OtsuThreshold(const Histogram& histogram);

/// One bin per integer value in [min, max] of the `count` values values[0], values[stride], ...
/// (one channel of interleaved data). Throws std::invalid_argument without values or when the
/// range holds more than 2^24 integers.
template <typename T>
Histogram IntegerHistogram(const T* values, std::size_t count, std::size_t stride)
{
  if (count == 0)
  {
    throw std::invalid_argument("no values");
  }
  T low = values[0], high = values[0];
  for (std::size_t i = 0; i < count; ++i)
  {
    low = std::min(low, values[i * stride]);
    high = std::max(high, values[i * stride]);
  }
  const double span = static_cast<double>(high) - static_cast<double>(low) + 1.0;
  if (span > 16777216.0)
  {
    throw std::invalid_argument("the value range is too wide for one bin per integer");
  }
  Histogram histogram;
  histogram.Counts.assign(static_cast<std::size_t>(span), 0.0);
  histogram.Centres.resize(histogram.Counts.size());
  for (std::size_t b = 0; b < histogram.Centres.size(); ++b)
  {
    histogram.Centres[b] = static_cast<double>(low) + static_cast<double>(b);
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    const double offset = static_cast<double>(values[i * stride]) - static_cast<double>(low);
    histogram.Counts[static_cast<std::size_t>(offset)] += 1.0;
  }
  return histogram;
}

/// `bins` equal bins over [min, max] of the finite values among values[0], values[stride], ...
/// (numpy.histogram's rule: the last bin includes max). Constant data gives one bin.
template <typename T>
Histogram BinnedHistogram(const T* values, std::size_t count, std::size_t stride, int bins)
{
  double low = HUGE_VAL, high = -HUGE_VAL;
  for (std::size_t i = 0; i < count; ++i)
  {
    const double v = static_cast<double>(values[i * stride]);
    if (std::isfinite(v))
    {
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  if (!(low <= high))
  {
    throw std::invalid_argument("no finite values");
  }
  Histogram histogram;
  if (high == low || bins < 2)
  {
    histogram.Counts.assign(1, 0.0);
    histogram.Centres.assign(1, low);
    for (std::size_t i = 0; i < count; ++i)
    {
      histogram.Counts[0] += std::isfinite(static_cast<double>(values[i * stride])) ? 1.0 : 0.0;
    }
    return histogram;
  }
  const double width = (high - low) / bins;
  histogram.Counts.assign(static_cast<std::size_t>(bins), 0.0);
  histogram.Centres.resize(static_cast<std::size_t>(bins));
  for (int b = 0; b < bins; ++b)
  {
    histogram.Centres[static_cast<std::size_t>(b)] = low + (b + 0.5) * width;
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    const double v = static_cast<double>(values[i * stride]);
    if (std::isfinite(v))
    {
      const int b = std::min(static_cast<int>((v - low) / width), bins - 1);
      histogram.Counts[static_cast<std::size_t>(b)] += 1.0;
    }
  }
  return histogram;
}

/// The smallest of values[0], values[stride], ... that is greater than `threshold` (the lowest
/// value of Otsu's class 1), or `threshold` itself when there is none.
template <typename T>
double SmallestAbove(const T* values, std::size_t count, std::size_t stride, double threshold)
{
  double smallest = HUGE_VAL;
  for (std::size_t i = 0; i < count; ++i)
  {
    const double v = static_cast<double>(values[i * stride]);
    if (v > threshold && v < smallest)
    {
      smallest = v;
    }
  }
  return smallest == HUGE_VAL ? threshold : smallest;
}

} // namespace confocal

#endif
