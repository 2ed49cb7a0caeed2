#pragma once
// A check made before a TOML file is handed to toml++. Debian 12's toml++ reaches an
// "unreachable" point (undefined behaviour) when it tests a non-ASCII character outside a
// string or a comment for being whitespace (its generated is_non_ascii_horizontal_whitespace
// misses whole ranges, 'é' among them). TOML has no use for such a character there, so it is
// refused with a located message first; inside strings and comments every UTF-8 text is fine.
#include <optional>
#include <string>
#include <string_view>

#include "gyropanel/model/diagnostic.hpp"

namespace gyropanel {

// The first non-ASCII character outside TOML strings and comments, as an error at its line
// and column (columns count characters), or nothing.
std::optional<Diagnostic> find_non_ascii_outside_toml_strings(std::string_view text, const std::string& file_name);

}  // namespace gyropanel
