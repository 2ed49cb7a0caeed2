#pragma once
// The "did you mean" suggestion for a header cell that names no known column
// (gyropanel/table_columns.hpp).
#include <cstddef>
#include <string>
#include <string_view>

namespace gyropanel::detail {

std::string column_list();  // "maneuver, v_hor_kmh, ..."

// The name up to its last '_' (the whole name when it has none): "heading_deg" -> "heading".
std::string_view stem(std::string_view name);

std::string unknown_column_message(std::string_view name);

}  // namespace gyropanel::detail
