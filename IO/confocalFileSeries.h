/**
 * @file confocalFileSeries.h
 * @brief File series: natural order of names, printf-style patterns, gaps in a numbered series.
 */
#ifndef confocalFileSeries_h
#define confocalFileSeries_h

#include <cstddef>
#include <string>
#include <vector>

namespace confocal::io
{

/// Natural order: runs of digits compare by value, so "slice2.tif" < "slice10.tif"; ties (equal
/// values such as "01" and "1") and the rest of the text compare as plain bytes.
bool NaturalLess(const std::string& a, const std::string& b);

/// Sorts `names` in natural order (stable).
void NaturalSort(std::vector<std::string>& names);

/// Expands a printf-style `pattern` with exactly one integer conversion (%d, %i, %u with optional
/// flags "0-+ " and width, e.g. "/d/slice_%03d.tif"; "%%" is a literal %) for first..last.
/// Returns "" on success, else the problem (e.g. "the pattern has no integer conversion (%d)").
std::string ExpandFilePattern(
  const std::string& pattern, int first, int last, std::vector<std::string>& names);

/// For names that differ only in their last run of digits (the slice number), the index i of the
/// first name whose number is not one more than that of name i-1; 0 when the numbers are
/// consecutive or the names do not form such a series.
std::size_t FindSeriesGap(const std::vector<std::string>& names);

} // namespace confocal::io

#endif
