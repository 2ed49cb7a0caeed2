#pragma once
// The columns of a maneuver table (docs/file-format.md): one list for the reader, the editor
// and the messages.
#include <array>
#include <string_view>

namespace gyropanel {

enum class ColumnKind { Maneuver, VHorKmh, VVertKmh, HeadingDeg, DurationMin, RollDeg, PitchDeg, Note, Unknown };

struct ColumnInfo {
  ColumnKind kind = ColumnKind::Unknown;
  std::string_view name;        // as written in the header
  std::string_view unit;        // for the editor's column header; "" when none
  std::string_view unit_words;  // for messages: "(in degrees)"; "" when none
  bool numeric = false;
  bool required = false;
};

// Every known column in its usual order; kKnownColumns[int(kind)].kind == kind.
inline constexpr std::array<ColumnInfo, 8> kKnownColumns{{
    {ColumnKind::Maneuver, "maneuver", "", "", true, false},
    {ColumnKind::VHorKmh, "v_hor_kmh", "km/h", "km/h", true, true},
    {ColumnKind::VVertKmh, "v_vert_kmh", "km/h", "km/h", true, true},
    {ColumnKind::HeadingDeg, "heading_deg", "deg", "degrees", true, true},
    {ColumnKind::DurationMin, "duration_min", "min", "minutes", true, true},
    {ColumnKind::RollDeg, "roll_deg", "deg", "degrees", true, false},
    {ColumnKind::PitchDeg, "pitch_deg", "deg", "degrees", true, false},
    {ColumnKind::Note, "note", "", "", false, false},
}};

// Unknown: a column with no name, not numeric, not required.
const ColumnInfo& column_info(ColumnKind kind);
// Spaces around the name are ignored, case is not (the reader's rule).
ColumnKind column_kind_of(std::string_view header_text);

}  // namespace gyropanel
