/**
 * @file confocalUnits.h
 * @brief Length units as microscope software writes them, converted to micrometres.
 *
 * ImageJ writes `unit=micron`, `unit=um` or `unit=\u00B5m` (the escape itself, six characters),
 * OME-XML writes the symbol "µm" (U+00B5) or "μm" (U+03BC), TIFF resolution tags use inch or cm.
 * Time units (frame intervals) are converted to seconds.
 */
#ifndef confocalUnits_h
#define confocalUnits_h

#include <string>

namespace confocal::io
{

/// Micrometres per `unit`: 1 for "um"/"micron"/"µm"/"\u00B5m", 1e-3 for "nm", 25400 for "inch",
/// ... Case-insensitive for words, surrounding blanks ignored. Returns 0 for anything that is not
/// a known length ("", "pixel", "pixels", "reference frame", "furlong").
double MicrometresPerUnit(const std::string& unit);

/// Micrometres per TIFF ResolutionUnit (2 inch, 3 cm); 0 for 1 (none) or anything else.
double MicrometresPerResolutionUnit(int resolutionUnit);

/// Seconds per time `unit` as OME-XML ("s", "ms", "µs", "min", "h", ...) and ImageJ's `tunit=`
/// ("sec", "msec", "min", "hr", ...) write them; 0 for anything else.
double SecondsPerUnit(const std::string& unit);

} // namespace confocal::io

#endif
