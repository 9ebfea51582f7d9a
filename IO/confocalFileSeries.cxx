#include "confocalFileSeries.h"

#include <algorithm>
#include <cctype>

namespace confocal::io
{
namespace
{

bool IsDigit(char c)
{
  return c >= '0' && c <= '9';
}

// Splits the base name into prefix, the last run of digits, suffix (directory in the prefix).
bool SplitNumber(
  const std::string& name, std::string& prefix, unsigned long long& number, std::string& suffix)
{
  const auto slash = name.find_last_of("/\\");
  const std::size_t baseBegin = slash == std::string::npos ? 0 : slash + 1;
  std::size_t end = name.size();
  while (end > baseBegin && !IsDigit(name[end - 1]))
  {
    --end;
  }
  if (end == baseBegin)
  {
    return false;
  }
  std::size_t begin = end;
  while (begin > baseBegin && IsDigit(name[begin - 1]))
  {
    --begin;
  }
  if (end - begin > 18)
  {
    return false;
  }
  prefix = name.substr(0, begin);
  number = std::stoull(name.substr(begin, end - begin));
  suffix = name.substr(end);
  return true;
}

} // namespace

bool NaturalLess(const std::string& a, const std::string& b)
{
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size())
  {
    if (IsDigit(a[i]) && IsDigit(b[j]))
    {
      // Compare the digit runs by value: skip leading zeros, then longer is larger.
      std::size_t ia = i, jb = j;
      while (ia < a.size() && a[ia] == '0')
        ++ia;
      while (jb < b.size() && b[jb] == '0')
        ++jb;
      std::size_t ea = ia, eb = jb;
      while (ea < a.size() && IsDigit(a[ea]))
        ++ea;
      while (eb < b.size() && IsDigit(b[eb]))
        ++eb;
      if (ea - ia != eb - jb)
      {
        return ea - ia < eb - jb;
      }
      const int cmp = a.compare(ia, ea - ia, b, jb, eb - jb);
      if (cmp != 0)
      {
        return cmp < 0;
      }
      i = ea;
      j = eb;
      continue;
    }
    if (a[i] != b[j])
    {
      return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
    }
    ++i;
    ++j;
  }
  if (a.size() - i != b.size() - j)
  {
    return a.size() - i < b.size() - j;
  }
  return a < b; // equal by value ("01" vs "1"): fall back to bytes for a strict order
}

void NaturalSort(std::vector<std::string>& names)
{
  std::stable_sort(names.begin(), names.end(), NaturalLess);
}

std::string ExpandFilePattern(
  const std::string& pattern, int first, int last, std::vector<std::string>& names)
{
  names.clear();
  // The one conversion: text before it, its flags and width, text after it (with %% undone).
  std::string before, after, flags;
  int width = 0, conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i)
  {
    std::string& text = conversions == 0 ? before : after;
    if (pattern[i] != '%')
    {
      text += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%')
    {
      text += '%';
      ++i;
      continue;
    }
    std::size_t k = i + 1;
    std::string f;
    while (k < pattern.size() && std::string("0-+ ").find(pattern[k]) != std::string::npos)
      f += pattern[k++];
    int w = 0;
    while (k < pattern.size() && IsDigit(pattern[k]) && w < 100)
      w = 10 * w + (pattern[k++] - '0');
    if (k >= pattern.size() || (pattern[k] != 'd' && pattern[k] != 'i' && pattern[k] != 'u'))
    {
      return "the pattern \"" + pattern + "\" has a conversion other than %d, %i or %u";
    }
    ++conversions;
    flags = f;
    width = w;
    i = k;
  }
  if (conversions != 1)
  {
    return "the pattern \"" + pattern + "\" must have exactly one integer conversion such as %03d";
  }
  if (last < first)
  {
    return "the file range [" + std::to_string(first) + ", " + std::to_string(last) + "] is empty";
  }
  if (static_cast<long long>(last) - first >= 1000000)
  {
    return "the file range [" + std::to_string(first) + ", " + std::to_string(last) +
      "] is too long";
  }
  const bool left = flags.find('-') != std::string::npos;
  const bool zero = !left && flags.find('0') != std::string::npos;
  const std::string sign = flags.find('+') != std::string::npos ? "+"
    : flags.find(' ') != std::string::npos                      ? " "
                                                                : "";
  for (long long n = first; n <= last; ++n)
  {
    std::string digits = std::to_string(n < 0 ? -n : n);
    std::string prefix = n < 0 ? "-" : sign;
    const std::size_t length = prefix.size() + digits.size();
    const std::size_t pad = static_cast<std::size_t>(width) > length ? width - length : 0;
    std::string number;
    if (left)
      number = prefix + digits + std::string(pad, ' ');
    else if (zero)
      number = prefix + std::string(pad, '0') + digits;
    else
      number = std::string(pad, ' ') + prefix + digits;
    names.push_back(before + number + after);
  }
  return std::string();
}

std::size_t FindSeriesGap(const std::vector<std::string>& names)
{
  std::string prefix0, suffix0;
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    std::string prefix, suffix;
    unsigned long long number = 0;
    if (!SplitNumber(names[i], prefix, number, suffix))
    {
      return 0;
    }
    if (i == 0)
    {
      prefix0 = prefix;
      suffix0 = suffix;
    }
    else if (prefix != prefix0 || suffix != suffix0)
    {
      return 0;
    }
  }
  // All names share prefix and suffix: now check the numbers are consecutive.
  for (std::size_t i = 1; i < names.size(); ++i)
  {
    std::string p, s;
    unsigned long long a = 0, b = 0;
    SplitNumber(names[i - 1], p, a, s);
    SplitNumber(names[i], p, b, s);
    if (b != a + 1)
    {
      return i;
    }
  }
  return 0;
}

} // namespace confocal::io
