// The "did you mean" suggestion for a header cell that names no known column, and the
// one list of known columns behind it (column_info, column_kind_of).
#include "column_suggestions.hpp"

#include <algorithm>
#include <vector>

#include "gyropanel/table_columns.hpp"
#include "text_util.hpp"

namespace gyropanel {

const ColumnInfo& column_info(ColumnKind kind) {
  static constexpr ColumnInfo kUnknown{};
  const auto i = static_cast<std::size_t>(kind);
  return i < kKnownColumns.size() ? kKnownColumns[i] : kUnknown;
}

ColumnKind column_kind_of(std::string_view header_text) {
  const std::string_view name = detail::trim(header_text);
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

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev2(b.size() + 1), prev(b.size() + 1), row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({prev[j] + 1, row[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        row[j] = std::min(row[j], prev2[j - 2] + 1);
    }
    prev2.swap(prev);
    prev.swap(row);
  }
  return prev[b.size()];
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
      return message + "; did you mean \"" + std::string(c.name) +
             "\"? (column names are case-sensitive)";
  for (const auto& c : kKnownColumns) {
    const bool unit_missing = c.name.starts_with(low + "_");
    const bool unit_differs = !c.unit_words.empty() && low.find('_') != std::string::npos &&
                              stem(low) == stem(c.name);
    if (unit_missing || unit_differs)
      return message + "; did you mean \"" + std::string(c.name) + "\"? (in " +
             std::string(c.unit_words) + ")";
  }
  const ColumnInfo* best = nullptr;
  std::size_t best_distance = low.size() <= 4 ? 1 : 2;  // the furthest still called a typo
  for (const auto& c : kKnownColumns) {
    const std::size_t d = edit_distance(low, c.name);
    if (d <= best_distance && (!best || d < best_distance)) best = &c, best_distance = d;
  }
  if (best) return message + "; did you mean \"" + std::string(best->name) + "\"?";
  return message + "; the known columns are " + column_list();
}

}  // namespace detail
}  // namespace gyropanel
