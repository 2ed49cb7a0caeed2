#pragma once
// Small text helpers shared by the CSV layer, the table reader and the table document:
// blanks, UTF-8 sequences, and cell text made safe to show inside a message.
#include <cstddef>
#include <string>
#include <string_view>

namespace gyropanel::detail {

// Inline: the tokenizer calls these once a byte.
inline bool is_blank(char c) { return c == ' ' || c == '\t'; }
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
std::size_t utf8_length(std::string_view s, std::size_t i);

// A cell's text as it appears inside a message: quoted, control characters and invalid
// bytes escaped, long text cut, so a junk file cannot garble the terminal.
std::string quoted(std::string_view s);

}  // namespace gyropanel::detail
