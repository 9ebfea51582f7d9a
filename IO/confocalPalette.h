/**
 * @file confocalPalette.h
 * @brief The colour of a channel from its lookup table: a TIFF ColorMap (palette pages, or a
 * display LUT that ImageJ stores with 16-bit grey pages) or an ImageJ channel LUT.
 *
 * In a palette stack the stored index is the intensity (ImageJ, Fiji, tifffile and napari read
 * it so); the table only says how the channel was shown. A grey table (red = green = blue in
 * every entry, increasing or inverted) gives no colour; any other gives its brightest entry
 * (the largest red + green + blue, the last of equals: the top of a ramp), divided by the
 * largest value of the whole table, so that ImageJ's tables (scaled by 256, up to 65280) and
 * full-range ones (up to 65535) both give (0, 1, 0) for green. VTK-free.
 */
#ifndef confocalPalette_h
#define confocalPalette_h

#include <array>
#include <cstdint>
#include <vector>

namespace confocal::io
{

/// The channel colour of a table of `red.size()` entries (the three sizes must be equal and
/// not 0): true and the colour in [0, 1], or false for a grey (or black) table.
bool LookupTableColor(const std::vector<std::uint16_t>& red,
  const std::vector<std::uint16_t>& green, const std::vector<std::uint16_t>& blue,
  std::array<double, 3>& colour);

} // namespace confocal::io

#endif
