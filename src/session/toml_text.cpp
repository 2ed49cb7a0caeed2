// TOML basic strings (toml_text.hpp).
#include "gyropanel/session/toml_text.hpp"

#include <cstdint>
#include <cstdio>
#include <utility>

namespace gyropanel::session {
namespace {

constexpr char32_t kReplacement = 0xFFFD;

// The code point that starts at text[i], and its length in bytes; 0 bytes when the bytes
// there are not well-formed UTF-8 (RFC 3629).
std::pair<char32_t, std::size_t> decode(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return {b0, 1};
  std::size_t n = 0;
  char32_t c = 0, least = 0;
  if ((b0 & 0xE0) == 0xC0) {
    n = 2, c = b0 & 0x1F, least = 0x80;
  } else if ((b0 & 0xF0) == 0xE0) {
    n = 3, c = b0 & 0x0F, least = 0x800;
  } else if ((b0 & 0xF8) == 0xF0) {
    n = 4, c = b0 & 0x07, least = 0x10000;
  } else {
    return {0, 0};
  }
  if (i + n > text.size()) return {0, 0};
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return {0, 0};
    c = (c << 6) | (byte(i + k) & 0x3F);
  }
  if (c < least || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return {0, 0};
  return {c, n};
}

}  // namespace

bool is_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = decode(text, i).second;
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string toml_basic_string(std::string_view text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size();) {
    auto [c, n] = decode(text, i);
    if (n == 0) c = kReplacement, n = 1;
    i += n;
    switch (c) {
      case '"': out += "\\\""; continue;
      case '\\': out += "\\\\"; continue;
      case '\n': out += "\\n"; continue;
      case '\t': out += "\\t"; continue;
      case '\r': out += "\\r"; continue;
      case '\b': out += "\\b"; continue;
      case '\f': out += "\\f"; continue;
      default: break;
    }
    if (c >= 0x20 && c < 0x7F) {
      out += char(c);
      continue;
    }
    char buf[16];
    if (c <= 0xFFFF)
      std::snprintf(buf, sizeof buf, "\\u%04X", unsigned(c));
    else
      std::snprintf(buf, sizeof buf, "\\U%08X", unsigned(std::uint32_t(c)));
    out += buf;
  }
  return out + "\"";
}

}  // namespace gyropanel::session
