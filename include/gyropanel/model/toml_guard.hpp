#pragma once
// A check made before a TOML file is handed to toml++. Debian 12's toml++ reaches an
// "unreachable" point (undefined behaviour) when it tests a non-ASCII character for being
// whitespace (its generated is_non_ascii_horizontal_whitespace misses whole ranges, 'é' among
// them), and it does so wherever it scans a token, also past a syntax error into what looks
// like a string. No scan of the text short of toml++'s own parser can tell every such place, so
// gyropanel's TOML files are ASCII: text beyond ASCII is written with the \uXXXX escapes of
// TOML's basic strings ("D\u00fcsseldorf"). Control characters other than tab, CR and LF,
// which TOML allows nowhere, are refused too.
#include <optional>
#include <string>
#include <string_view>

#include "gyropanel/model/diagnostic.hpp"

namespace gyropanel {

// The first byte toml++ must not see, as an error at its line and column (columns count
// characters), or nothing.
std::optional<Diagnostic> find_non_ascii_outside_toml_strings(std::string_view text, const std::string& file_name);

}  // namespace gyropanel
