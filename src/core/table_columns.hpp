#pragma once
// The table reader's known columns, and the "did you mean" suggestion for a header cell
// that names none of them.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace gyropanel::detail {

enum Column { kManeuver, kVHor, kVVert, kHeading, kDuration, kRoll, kPitch, kNote, kColumnCount };

struct ColumnSpec {
  std::string_view name;
  bool required;
  std::string_view unit;  // for the suggestion when only the unit suffix differs
};

inline constexpr std::array<ColumnSpec, kColumnCount> kColumns{{
    {"maneuver", false, ""},
    {"v_hor_kmh", true, "km/h"},
    {"v_vert_kmh", true, "km/h"},
    {"heading_deg", true, "degrees"},
    {"duration_min", true, "minutes"},
    {"roll_deg", false, "degrees"},
    {"pitch_deg", false, "degrees"},
    {"note", false, ""},
}};

std::string column_list();  // "maneuver, v_hor_kmh, ..."

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The name up to its last '_' (the whole name when it has none): "heading_deg" -> "heading".
std::string_view stem(std::string_view name);

std::string unknown_column_message(std::string_view name);

}  // namespace gyropanel::detail
