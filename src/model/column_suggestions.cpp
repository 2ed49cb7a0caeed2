// The "did you mean" suggestion for a header cell that names no known column, and the
// one list of known columns behind it (column_info, column_kind_of).
#include "gyropanel/model/column_suggestions.hpp"

#include <algorithm>
#include <vector>

#include "gyropanel/model/edit_distance.hpp"
#include "gyropanel/model/table_columns.hpp"
#include "gyropanel/model/text_util.hpp"

namespace gyropanel {

const ColumnInfo& column_info(ColumnKind kind) {
  static constexpr ColumnInfo kUnknown{};
  const auto i = static_cast<std::size_t>(kind);
  return i < kKnownColumns.size() ? kKnownColumns[i] : kUnknown;
}

ColumnKind column_kind_of(std::string_view header_text) {
  const std::string_view name = trim(header_text);
  for (const ColumnInfo& c : kKnownColumns)
    if (c.name == name) return c.kind;
  return ColumnKind::Unknown;
}

namespace detail {

std::string column_list() {
  std::string out;
  for (const auto& c : kKnownColumns) {
    if (!out.empty()) out += ", ";
    out += c.name;
  }
  return out;
}

std::string_view stem(std::string_view name) {
  const auto cut = name.rfind('_');
  return cut == std::string_view::npos ? name : name.substr(0, cut);
}

std::string unknown_column_message(std::string_view name) {
  const std::string message = "unknown column " + quoted(name);
  constexpr std::size_t kMaxNameForDistance = 64;  // keeps the suggestion cheap on junk
  const std::string low = lower(name.substr(0, kMaxNameForDistance));
  for (const auto& c : kKnownColumns)
    if (low == c.name)
      return message + "; did you mean \"" + std::string(c.name) + "\"? (column names are case-sensitive)";
  for (const auto& c : kKnownColumns) {
    const bool unit_missing = c.name.starts_with(low + "_");
    const bool unit_differs = !c.unit_words.empty() && low.find('_') != std::string::npos && stem(low) == stem(c.name);
    if (unit_missing || unit_differs)
      return message + "; did you mean \"" + std::string(c.name) + "\"? (in " + std::string(c.unit_words) + ")";
  }
  const ColumnInfo* best = nullptr;
  std::size_t best_distance = low.size() <= 4 ? 1 : 2;  // the furthest still called a typo
  for (const auto& c : kKnownColumns) {
    const std::size_t d = edit_distance(low, c.name);
    if (d <= best_distance && (!best || d < best_distance)) {
      best = &c;
      best_distance = d;
    }
  }
  if (best) return message + "; did you mean \"" + std::string(best->name) + "\"?";
  return message + "; the known columns are " + column_list();
}

}  // namespace detail
}  // namespace gyropanel
