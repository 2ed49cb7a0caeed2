// A CSV of fixes: a header naming the time, latitude, longitude and altitude columns (other
// columns are ignored), then one fix a row. Times are ISO 8601 (2026-05-01T09:30:00Z) or
// seconds since 1970-01-01T00:00:00Z; a t_s or time_s column (the flight time `gyropanel
// export` and `trace` write) counts from 2000-01-01T00:00:00Z, the start of a table without a
// start_time_utc. Altitudes are metres above mean sea level.
#include <array>
#include <cmath>
#include <optional>

#include "gyropanel/interop/reader_diagnostics.hpp"
#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_text.hpp"
#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/text_util.hpp"

namespace gyropanel::interop {
namespace {

enum Column { kTime, kLat, kLon, kAlt, kColumns };

// The names each column may have (compared case-insensitively).
const std::array<std::vector<std::string>, kColumns>& column_names() {
  static const std::array<std::vector<std::string>, kColumns> names{{
      {"time", "time_utc", "timestamp", "utc", "time_unix_s", "t_s", "time_s"},
      {"lat", "latitude", "lat_deg", "latitude_deg"},
      {"lon", "lng", "long", "longitude", "lon_deg", "longitude_deg"},
      {"alt", "altitude", "alt_m", "altitude_m", "altitude_msl_m", "ele", "elevation", "elevation_m"},
  }};
  return names;
}

const char* column_word(int c) {
  static const char* words[] = {"time", "latitude", "longitude", "altitude"};
  return words[c];
}

std::optional<std::int64_t> parse_time(std::string_view text, std::int64_t epoch_ms) {
  if (const auto ms = parse_iso_time_ms(text)) return ms;
  const auto seconds = parse_number(text);
  if (!seconds || std::abs(*seconds) > 1e11) return std::nullopt;
  return epoch_ms + std::int64_t(std::llround(*seconds * 1000.0));
}

// The columns a header names (-1 for one it lacks), each missing one reported.
std::array<int, kColumns> find_columns(const csv::Record& header, ReaderDiagnostics& issues) {
  std::array<int, kColumns> index;
  index.fill(-1);
  for (std::size_t f = 0; f < header.fields.size(); ++f) {
    const std::string name = lower(trim_space(header.fields[f].text));
    for (int c = 0; c < kColumns; ++c)
      for (const std::string& known : column_names()[std::size_t(c)])
        if (name == known && index[std::size_t(c)] < 0) index[std::size_t(c)] = int(f);
  }
  for (int c = 0; c < kColumns; ++c)
    if (index[std::size_t(c)] < 0)
      issues.error(header.line, 0,
                   std::string("the header has no ") + column_word(c) + " column (one of " +
                       column_names()[std::size_t(c)][0] + ", " + column_names()[std::size_t(c)][1] + ", ...)");
  return index;
}

// One row's fix, or nothing when the row is reported.
std::optional<Fix> read_row(const csv::Record& rec, const csv::Record& header, const std::array<int, kColumns>& index,
                            std::int64_t epoch_ms, ReaderDiagnostics& issues) {
  if (rec.fields.size() != header.fields.size()) {
    issues.error(
        rec.line, 0,
        "row has " + std::to_string(rec.fields.size()) + " fields, header has " + std::to_string(header.fields.size()));
    return std::nullopt;
  }
  const auto field = [&](int c) -> const csv::Field& { return rec.fields[std::size_t(index[std::size_t(c)])]; };
  const auto bad = [&](int c, const char* what) {
    issues.error(field(c).start.line, field(c).start.column,
                 std::string(column_word(c)) + " must be " + what + ", got " + quoted(field(c).text));
  };
  const auto time_ms = parse_time(field(kTime).text, epoch_ms);
  if (!time_ms) {
    bad(kTime, "an ISO 8601 time or a number of seconds");
    return std::nullopt;
  }
  std::optional<double> v[kColumns];
  bool ok = true;
  for (int c = kLat; c <= kAlt; ++c) {
    v[c] = parse_number(field(c).text);
    if (!v[c]) {
      bad(c, "a number");
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  if (const auto why = check_lat_lon(*v[kLat], *v[kLon])) {
    const int c = (*v[kLat] >= -90 && *v[kLat] <= 90) ? kLon : kLat;
    issues.error(field(c).start.line, field(c).start.column, *why);
    return std::nullopt;
  }
  return Fix{*time_ms, *v[kLat], *v[kLon], *v[kAlt], rec.line};
}

void read_rows(const csv::Document& doc, ReaderDiagnostics& issues, std::vector<Fix>& fixes) {
  for (const csv::Problem& p : doc.problems) {
    issues.error(p.at.line, p.at.column, p.message);
    if (issues.full()) return;
  }
  if (issues.any() || doc.records.empty()) return;
  const csv::Record& header = doc.records.front();
  const std::array<int, kColumns> index = find_columns(header, issues);
  if (issues.any()) return;
  const std::string time_name = lower(trim_space(header.fields[std::size_t(index[kTime])].text));
  const std::int64_t epoch_ms = time_name == "t_s" || time_name == "time_s" ? kDefaultStartTimeUnixMs : 0;
  // The cap is checked a row at a time: a row reports all of its bad cells.
  for (std::size_t row = 1; row < doc.records.size() && !issues.full(); ++row) {
    const std::optional<Fix> fix = read_row(doc.records[row], header, index, epoch_ms, issues);
    if (fix) fixes.push_back(*fix);
  }
}

}  // namespace

bool csv_header_names_fixes(const std::vector<std::string>& names) {
  bool lat = false, lon = false;
  for (const std::string& given : names) {
    const std::string name = lower(trim_space(given));
    if (name == "v_hor_kmh") return false;  // a maneuver table's first speed column
    for (const std::string& known : column_names()[kLat]) lat = lat || name == known;
    for (const std::string& known : column_names()[kLon]) lon = lon || name == known;
  }
  return lat && lon;
}

TrackReadResult read_track_csv(std::string_view text, const std::string& file_name) {
  TrackReadResult r;
  r.altitude_source = "the altitude column";
  ReaderDiagnostics issues(file_name);
  read_rows(csv::parse(text), issues, r.fixes);
  r.diagnostics = issues.take();
  return r;
}

}  // namespace gyropanel::interop
