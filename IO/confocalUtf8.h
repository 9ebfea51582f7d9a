/**
 * @file confocalUtf8.h
 * @brief One Unicode code point appended to a string as UTF-8, for the metadata decoders
 * (ImageJ's UTF-16 labels in confocalImageJ.cxx, OME-XML's numeric character references in
 * confocalOmeXml.cxx).
 */
#ifndef confocalUtf8_h
#define confocalUtf8_h

#include <cstdint>
#include <string>

namespace confocal::io
{

/// Appends code point `c` to `out` in UTF-8 (1 to 4 bytes). A value that is no Unicode scalar
/// (a UTF-16 surrogate U+D800..U+DFFF, or above U+10FFFF) becomes U+FFFD REPLACEMENT CHARACTER.
inline void AppendUtf8(std::string& out, std::uint32_t c)
{
  if ((c >= 0xD800 && c < 0xE000) || c > 0x10FFFF)
  {
    c = 0xFFFD;
  }
  if (c < 0x80)
  {
    out += static_cast<char>(c);
  }
  else if (c < 0x800)
  {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  else if (c < 0x10000)
  {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  else
  {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

} // namespace confocal::io

#endif
