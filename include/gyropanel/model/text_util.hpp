#pragma once
// Small text helpers shared by the CSV layer, the table reader, the table document and the
// track readers: blanks, UTF-8 sequences, and cell text made safe to show inside a message.
#include <cstddef>
#include <string>
#include <string_view>

namespace gyropanel {

// The UTF-8 byte-order mark spreadsheets write at the start of a CSV file.
inline constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

// Inline: the tokenizer and the encoding check call these once a byte.
inline bool is_blank(char c) { return c == ' ' || c == '\t'; }
inline bool is_break(char c) { return c == '\n' || c == '\r'; }  // CR, LF and CRLF all end a line
inline bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

inline char ascii_lower(char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; }
std::string lower(std::string_view s);

std::string hex_byte(unsigned char b);  // two upper-case hex digits

// Length of the valid UTF-8 sequence starting at s[i], or 0 if it is not one
// (overlong forms, surrogates and code points above U+10FFFF are invalid).
inline std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c >= 0xE0 && c <= 0xEF)
    n = 3;
  else if (c >= 0xF0 && c <= 0xF4)
    n = 4;
  else
    return 0;
  // The allowed range of the second byte: narrower after E0, ED, F0 and F4.
  const unsigned char lo = c == 0xE0 ? 0xA0 : c == 0xF0 ? 0x90 : 0x80;
  const unsigned char hi = c == 0xED ? 0x9F : c == 0xF4 ? 0x8F : 0xBF;
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

// A cell's text as it appears inside a message: quoted, control characters and invalid
// bytes escaped, long text cut, so a junk file cannot garble the terminal.
std::string quoted(std::string_view s);
// The same for a std::string and a C string, as exact matches: a std::string argument would
// otherwise pick std::quoted (found through the argument's namespace) in a unity batch where
// another file has brought in <iomanip> (GeographicLib's headers do; docs/build.md).
inline std::string quoted(const std::string& s) { return quoted(std::string_view(s)); }
inline std::string quoted(const char* s) { return quoted(std::string_view(s)); }

// For flight_settings.cpp, which still spells these detail::trim, ...: outside this change.
namespace detail {
using gyropanel::is_blank;
using gyropanel::is_continuation;
using gyropanel::trim;
}  // namespace detail

}  // namespace gyropanel
