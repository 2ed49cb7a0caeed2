#pragma once
// The table reader's numbers: strict decimal parsing, and the messages for a cell that
// is not one.
#include <string>
#include <string_view>

namespace gyropanel::detail {

enum class NumberError { None, Empty, Junk, Hex, NotFinite, TooLarge, TooSmall };

struct Number {
  double value = 0.0;
  NumberError error = NumberError::None;
};

// True when the decimal text (already known to be out of range) is tiny rather than huge.
bool underflows(std::string_view s);

// Strict decimal or scientific number; spaces around it are allowed, a leading '+' too.
Number parse_number(std::string_view field);

// What a bad cell holds, for "got ...": numbers as typed, anything else quoted.
std::string got(std::string_view field);

std::string number_error_message(std::string_view column, std::string_view field, NumberError error);

}  // namespace gyropanel::detail
