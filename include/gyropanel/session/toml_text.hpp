#pragma once
// TOML text for what the window writes into a lesson file: a string as a TOML basic string.
// gyropanel's TOML files are ASCII (model/toml_guard.hpp), so a character beyond ASCII is
// written as its \uXXXX (or \UXXXXXXXX) escape, which toml++ reads back as the same UTF-8.
#include <string>
#include <string_view>

namespace gyropanel::session {

// Whether text is well-formed UTF-8 (no overlong forms, no surrogates, nothing past U+10FFFF).
bool is_utf8(std::string_view text);
// text (UTF-8) quoted as a TOML basic string: " and \ escaped, \n \t \r \b \f and the other
// control characters escaped, every character beyond ASCII as \uXXXX or \UXXXXXXXX. A byte
// that is not part of well-formed UTF-8 is written as U+FFFD (check is_utf8 first).
std::string toml_basic_string(std::string_view text);

}  // namespace gyropanel::session
