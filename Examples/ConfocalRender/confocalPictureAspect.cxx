#include "confocalPictureAspect.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace confocal
{

int PhysicalRowCount(int rows, double rowPitch, double columnPitch)
{
  const double count = std::round(static_cast<double>(rows) * rowPitch / columnPitch);
  return static_cast<int>(std::clamp(count, 1.0, 1e9));
}

void ResampleRows(const std::vector<float>& in, int width, int rows, int components, int outRows,
  std::vector<float>& out)
{
  const std::size_t rowValues = static_cast<std::size_t>(width) * components;
  out.assign(rowValues * static_cast<std::size_t>(outRows), 0.0f);
  // Output row j covers input rows [j * scale, (j + 1) * scale); the tent is one output row
  // wide on either side of its centre, and never narrower than one input row.
  const double scale = static_cast<double>(rows) / outRows;
  const double stretch = std::max(scale, 1.0);
  const double support = stretch;
  std::vector<double> weights;
  std::vector<double> sum(rowValues);
  for (int j = 0; j < outRows; ++j)
  {
    const double centre = (j + 0.5) * scale;
    const int first = std::max(0, static_cast<int>(centre - support + 0.5));
    const int last = std::min(rows, static_cast<int>(centre + support + 0.5)); // exclusive
    weights.assign(static_cast<std::size_t>(std::max(0, last - first)), 0.0);
    double total = 0.0;
    for (int i = first; i < last; ++i)
    {
      const double x = std::fabs((i - centre + 0.5) / stretch);
      const double w = x < 1.0 ? 1.0 - x : 0.0;
      weights[static_cast<std::size_t>(i - first)] = w;
      total += w;
    }
    std::fill(sum.begin(), sum.end(), 0.0);
    for (int i = first; i < last; ++i)
    {
      const double w = total != 0.0 ? weights[static_cast<std::size_t>(i - first)] / total : 0.0;
      const float* row = in.data() + rowValues * static_cast<std::size_t>(i);
      for (std::size_t k = 0; k < rowValues; ++k)
      {
        sum[k] += w * static_cast<double>(row[k]);
      }
    }
    float* target = out.data() + rowValues * static_cast<std::size_t>(j);
    for (std::size_t k = 0; k < rowValues; ++k)
    {
      target[k] = static_cast<float>(sum[k]);
    }
  }
}

} // namespace confocal
