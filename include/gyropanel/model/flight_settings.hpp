#pragma once
// A flight's settings: where and when it starts and the day it flies in (FlightEnvironment),
// written in the table file itself as setting lines above the header:
//
//   #! origin_lat_deg = 47.2603
//   #! qnh_hpa = 1002
//   #! fail = vacuum@600
//
// One line per setting, `#!` then `key = value`; a table without them flies as the seed's
// world (FlightEnvironment's defaults). docs/file-format.md is the contract.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/real_environment.hpp"

namespace gyropanel {

// When a flight without a start_time_utc setting is said to start (exports need a date).
inline constexpr std::int64_t kDefaultStartTimeUnixMs = 946684800000;  // 2000-01-01T00:00:00Z

struct FlightSettings {
  FlightEnvironment environment;
  std::optional<std::int64_t> start_time_unix_ms;  // UTC, milliseconds since 1970-01-01
  std::string track;  // the recorded track the table was fitted to, relative to the table; "" = none
  // The aircraft profile: a bundled name (trainer, glider, fast-trainer) or a profile file
  // relative to the table; "" = the trainer. --aircraft wins over it.
  std::string aircraft;

  std::int64_t start_or_default_unix_ms() const { return start_time_unix_ms.value_or(kDefaultStartTimeUnixMs); }
  bool operator==(const FlightSettings&) const = default;
};

// Settings given outside the file (command-line options), put over the file's: each one
// given replaces the file's value; failures given are added to the file's.
struct SettingsOverride {
  std::optional<double> origin_lat_deg, origin_lon_deg, field_elevation_m;
  std::optional<std::int64_t> start_time_unix_ms;
  std::optional<double> qnh_hpa, isa_dev_c, kollsman_hpa, variation_deg, dip_deg;
  std::optional<std::vector<Failure>> failures;
  std::optional<std::vector<WindLayer>> wind;  // replaces the file's wind lines
  std::optional<std::string> turbulence;
  std::optional<double> turbulence_seed;

  FlightSettings applied_to(FlightSettings settings) const;
  bool operator==(const SettingsOverride&) const = default;
};

// The keys (SettingKey and setting_key_table(), real_environment.hpp), in the order they are
// written: origin_lat_deg, origin_lon_deg, field_elevation_m, start_time_utc, qnh_hpa,
// isa_dev_c, kollsman_hpa, variation_deg, dip_deg, fail, track, aircraft, wind, turbulence,
// turbulence_seed.
const char* setting_key_name(SettingKey key);
std::optional<SettingKey> parse_setting_key(std::string_view name);
// What the key means and its unit, for the editor and the messages ("sea-level pressure, hPa").
const char* setting_key_help(SettingKey key);

// The setting line marker: a comment whose first non-blank characters are "#!", or such a
// line that a spreadsheet has quoted as one CSV field ("#! origin_lon_deg = 7,25", maybe
// padded with empty cells) because the line holds a comma.
bool is_setting_line(std::string_view line);

// A setting line taken apart. The texts are trimmed (and unquoted for a quoted line); the
// offsets are bytes of the line as written, for the columns of the messages and for an editor
// that rewrites one value in place.
struct SettingLineParts {
  std::size_t marker_at = 0;  // the "#!"
  std::string key;
  std::size_t key_at = 0;
  bool has_equals = false;
  std::string value;
  std::size_t value_begin = 0, value_end = 0;  // the value as written
  bool quoted = false;                         // the whole line is one quoted CSV field
};
// Nothing when `line` is no setting line.
std::optional<SettingLineParts> split_setting_line(std::string_view line);

// `value` as it replaces a setting's value in `parts`'s line: quotes doubled in a quoted line,
// and a decimal comma kept where the line had one.
std::string setting_value_as_written(const SettingLineParts& parts, std::string_view value);

// read_settings, and the line each setting was read from (0 = not in the file), so that an
// editor rewrites only the lines whose setting changed.
struct SettingsRead {
  FlightSettings settings;
  std::array<int, kSettingKeyCount> line_of{};  // every key but Fail and Wind
  std::vector<int> failure_lines;               // one per settings.environment.failures
  std::vector<int> wind_lines;                  // one per settings.environment.wind
};
SettingsRead read_setting_lines(const std::vector<csv::Comment>& comments, int header_line,
                                const std::string& file_name, std::vector<Diagnostic>& diagnostics);

// The settings of a table from its comment lines (csv::Document::comments). Lines after
// header_line (the header's line; 0 = no header) are errors: settings go above the header.
// Problems are appended to `diagnostics` as FILE:LINE:COL, pointing at the key or the value;
// the returned settings hold every setting that was read correctly.
FlightSettings read_settings(const std::vector<csv::Comment>& comments, int header_line, const std::string& file_name,
                             std::vector<Diagnostic>& diagnostics);

// A Text setting's value in `settings` (track, aircraft, turbulence).
std::string& text_setting(FlightSettings& settings, SettingKey key);
const std::string& text_setting(const FlightSettings& settings, SettingKey key);

// One setting as its value text, the way it is written ("47.2603", "2026-05-01T09:30:00Z",
// "vacuum@600"); one entry per failure for Fail. Absent settings give an empty list.
std::vector<std::string> setting_values(const FlightSettings& settings, SettingKey key);
// The setting lines of `settings` (the absent ones left out), each ending in `line_break`.
std::string format_setting_lines(const FlightSettings& settings, std::string_view line_break = "\n");

// "2026-05-01T09:30:00Z" (".250" fractions when the milliseconds are not 0) and back. Parsing
// accepts exactly YYYY-MM-DDTHH:MM:SS[.fff...]Z (fractions rounded to the millisecond).
std::string format_utc_iso(std::int64_t unix_ms);
std::optional<std::int64_t> parse_utc_iso(std::string_view text);

}  // namespace gyropanel
