// Small text helpers shared by the CSV layer, the table reader and the table document.
#include "gyropanel/model/text_util.hpp"

#include <cstdio>

namespace gyropanel {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = ascii_lower(c);
  return out;
}

std::string hex_byte(unsigned char b) {
  char buf[4];
  std::snprintf(buf, sizeof buf, "%02X", b);
  return buf;
}

std::string quoted(std::string_view s) {
  constexpr std::size_t kMaxShown = 40;
  std::string out = "\"";
  std::size_t shown = 0;
  for (std::size_t i = 0; i < s.size();) {
    if (shown == kMaxShown) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = utf8_length(s, i);
    if (c == '\t')
      out += "\\t";
    else if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c < 0x20 || c == 0x7F || n == 0)
      out += "\\x" + hex_byte(c);
    else
      out.append(s.substr(i, n));
    i += n == 0 ? 1 : n;
    ++shown;
  }
  return out + "\"";
}

}  // namespace gyropanel
