/**
 * @file confocalPseudocolor.h
 * @brief Channel colours and windowing: from per-channel intensities to an RGB picture.
 *
 * Confocal channels are shown in pseudocolour (the paper's Fig. 4 and 12: nucleus red, the
 * other structures green). A picture's RGB is the sum over channels of colour times value,
 * computed in linear units; windowing then maps a value range [low, high] to [0, 1].
 * VTK-free: used by vtkConfocalPseudocolorFilter, the ray caster and the command line.
 */
#ifndef confocalPseudocolor_h
#define confocalPseudocolor_h

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace confocal::rendering
{

using Rgb = std::array<float, 3>;

/// Named colours accepted by ParseColor(): red green blue cyan magenta yellow grey white.
inline bool ParseColor(const std::string& name, Rgb& colour)
{
  static const std::pair<const char*, Rgb> table[] = { { "red", { 1, 0, 0 } },
    { "green", { 0, 1, 0 } }, { "blue", { 0, 0, 1 } }, { "cyan", { 0, 1, 1 } },
    { "magenta", { 1, 0, 1 } }, { "yellow", { 1, 1, 0 } }, { "grey", { 1, 1, 1 } },
    { "gray", { 1, 1, 1 } }, { "white", { 1, 1, 1 } } };
  for (const auto& entry : table)
  {
    if (name == entry.first)
    {
      colour = entry.second;
      return true;
    }
  }
  return false;
}

/// Default colours for n channels: grey for one; red, green (nucleus, other structures) for
/// two; red, green, blue for three (an RGB stack shows in its own colours); then cycling
/// through blue, cyan, magenta, yellow.
inline std::vector<Rgb> DefaultChannelColors(int numberOfChannels)
{
  if (numberOfChannels == 1)
  {
    return { Rgb{ 1, 1, 1 } };
  }
  static const Rgb cycle[] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, 1, 1 }, { 1, 0, 1 },
    { 1, 1, 0 } };
  std::vector<Rgb> colours;
  for (int c = 0; c < numberOfChannels; ++c)
  {
    colours.push_back(cycle[c % 6]);
  }
  return colours;
}

/// rgb = sum over channels of colours[c] * values[c].
inline Rgb MixChannels(const float* values, const Rgb* colours, int numberOfChannels)
{
  Rgb rgb{ 0, 0, 0 };
  for (int c = 0; c < numberOfChannels; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      rgb[k] += colours[c][k] * values[c];
    }
  }
  return rgb;
}

/// A linear window: low maps to 0, high to 1, clamped; NaN maps to 0. An empty window
/// (high <= low) is a step: values above low map to 1, the rest to 0.
struct Window
{
  double Low = 0.0;
  double High = 1.0;

  float operator()(double value) const
  {
    if (!(this->High > this->Low))
    {
      return value > this->Low ? 1.0f : 0.0f;
    }
    const double x = (value - this->Low) / (this->High - this->Low);
    return static_cast<float>(std::clamp(std::isnan(x) ? 0.0 : x, 0.0, 1.0));
  }
};

/**
 * An automatic window over values: from the `lowPercentile` to the `highPercentile` of the
 * finite values (percentiles in [0, 100]), by sorting a copy of the values. Used for
 * "auto" window/level; NaN and infinite values are ignored.
 */
inline Window PercentileWindow(
  std::vector<float> values, double lowPercentile, double highPercentile)
{
  values.erase(
    std::remove_if(values.begin(), values.end(), [](float v) { return !std::isfinite(v); }),
    values.end());
  Window window;
  if (values.empty())
  {
    return window;
  }
  auto at = [&values](double percentile)
  {
    const double position =
      std::clamp(percentile, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
    auto index = static_cast<std::size_t>(std::lround(position));
    std::nth_element(
      values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index), values.end());
    return static_cast<double>(values[index]);
  };
  window.Low = at(lowPercentile);
  window.High = at(highPercentile);
  return window;
}

} // namespace confocal::rendering

#endif
