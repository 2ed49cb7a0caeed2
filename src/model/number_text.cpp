#include "gyropanel/model/number_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace gyropanel {

std::string number_text(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0.0) value = 0.0;  // no "-0"
  char buf[64];
  // Plain decimals while they stay short (a setting line reads '1000' and 'vacuum@600'),
  // else the shortest form, which may be scientific (1e-07, 1e+300).
  if (const auto r = std::to_chars(buf, buf + 20, value, std::chars_format::fixed); r.ec == std::errc())
    return std::string(buf, r.ptr);
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

std::string number_text(double value, int max_decimals) {
  if (!std::isfinite(value)) return number_text(value);
  char buf[400];
  const int written = std::snprintf(buf, sizeof buf, "%.*f", std::clamp(max_decimals, 0, 60), value);
  std::size_t n = written > 0 ? std::min(std::size_t(written), sizeof buf - 1) : 0;
  if (std::memchr(buf, '.', n)) {
    while (n > 0 && buf[n - 1] == '0') --n;
    if (n > 0 && buf[n - 1] == '.') --n;
  }
  const std::string_view s(buf, n);
  return s == "-0" ? std::string("0") : std::string(s);
}

std::string fixed_text(double value, int decimals) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 12), value);
  std::string s(buf);
  // "-0.0" reads as a sign that is not there.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace gyropanel
