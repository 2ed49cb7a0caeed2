// The table reader's numbers: strict decimal parsing, and the messages for a cell that
// is not one.
#include "gyropanel/model/table_number.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "gyropanel/model/text_util.hpp"

namespace gyropanel::detail {

bool underflows(std::string_view s) {
  if (!s.empty() && s.front() == '-') s.remove_prefix(1);
  long long magnitude = 0;  // decimal exponent of the first significant digit, saturating
  bool found = false;
  long long int_digits = 0, frac_zeros = 0;
  std::size_t i = 0;
  for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i)
    if (found || s[i] != '0') {
      found = true;
      ++int_digits;
    }
  if (i < s.size() && s[i] == '.') {
    for (++i; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i) {
      if (!found && s[i] == '0')
        ++frac_zeros;
      else
        found = true;
    }
  }
  magnitude = int_digits > 0 ? int_digits - 1 : -(frac_zeros + 1);
  long long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i)
      exponent = std::min<long long>(exponent * 10 + (s[i] - '0'), 1'000'000'000);
    if (negative) exponent = -exponent;
  }
  return magnitude + exponent < 0;
}

Number parse_number(std::string_view field) {
  std::string_view s = trim(field);
  if (s.empty()) return {0.0, NumberError::Empty};
  std::string_view body = s;
  if (body.front() == '+') {
    body.remove_prefix(1);
    if (body.empty() || body.front() == '-' || body.front() == '+') return {0.0, NumberError::Junk};
  }
  const std::string_view digits = body.front() == '-' ? body.substr(1) : body;
  if (digits.size() >= 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) return {0.0, NumberError::Hex};
  double value = 0.0;
  const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), value, std::chars_format::general);
  if (ec == std::errc::invalid_argument || end != body.data() + body.size()) return {0.0, NumberError::Junk};
  if (ec == std::errc::result_out_of_range)
    return {0.0, underflows(body) ? NumberError::TooSmall : NumberError::TooLarge};
  if (!std::isfinite(value)) return {0.0, NumberError::NotFinite};
  return {value, NumberError::None};
}

std::string got(std::string_view field) {
  const std::string_view s = trim(field);
  if (s.empty()) return "an empty cell";
  return parse_number(s).error == NumberError::None ? std::string(s) : quoted(s);
}

std::string number_error_message(std::string_view column, std::string_view field, NumberError error) {
  const std::string name(column);
  const std::string text = quoted(trim(field));
  switch (error) {
    case NumberError::Empty: return name + " must be a number, got an empty cell";
    case NumberError::Junk: return name + " must be a number, got " + text;
    case NumberError::Hex: return name + " must be a decimal number, got " + text + " (hexadecimal is not accepted)";
    case NumberError::NotFinite: return name + " must be a finite number, got " + text;
    case NumberError::TooLarge: return name + " must be a finite number, got " + text + " (too large)";
    case NumberError::TooSmall: return name + " must be a number, got " + text + " (too close to zero; write 0)";
    case NumberError::None: break;
  }
  return name + " is fine";  // not reached
}

}  // namespace gyropanel::detail
