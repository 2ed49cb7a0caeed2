// A flight's settings as `#! key = value` lines above a table's header (flight_settings.hpp).
#include "gyropanel/model/flight_settings.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "gyropanel/model/civil_time.hpp"
#include "gyropanel/model/table_number.hpp"
#include "gyropanel/model/text_util.hpp"

namespace gyropanel {
namespace {

struct KeyInfo {
  SettingKey key;
  const char* name;
  const char* help;
};
constexpr std::array<KeyInfo, kSettingKeyCount> kKeys = {{
    {SettingKey::OriginLat, "origin_lat_deg", "latitude of the field the flight starts from, deg, + north"},
    {SettingKey::OriginLon, "origin_lon_deg", "longitude of that field, deg, + east"},
    {SettingKey::FieldElevation, "field_elevation_m", "the field's elevation above mean sea level, m"},
    {SettingKey::StartTime, "start_time_utc", "when the flight starts, UTC, as 2026-05-01T09:30:00Z"},
    {SettingKey::Qnh, "qnh_hpa", "sea-level pressure of the day, hPa"},
    {SettingKey::IsaDev, "isa_dev_c", "temperature deviation from the ISA, deg C"},
    {SettingKey::Kollsman, "kollsman_hpa", "the altimeter setting at the start, hPa (default: the QNH)"},
    {SettingKey::Variation, "variation_deg", "magnetic variation, deg, east + (default: from the origin)"},
    {SettingKey::Dip, "dip_deg", "magnetic dip, deg, + down (default: from the origin)"},
    {SettingKey::Fail, "fail", "a failure from a flight time on, NAME@SECONDS (vacuum, pitot, static, electrical)"},
    {SettingKey::Track, "track", "the recorded track this table was fitted to, a path relative to the table"},
}};

// The shortest text that reads back as v, in plain decimals when they fit in 20 characters
// (1000 is "1000", where the shortest %g gives "1e+03"; 0.0001 "0.0001"), else with an exponent.
std::string number_text(double v) {
  char buf[40];
  if (const auto r = std::to_chars(buf, buf + 20, v, std::chars_format::fixed); r.ec == std::errc())
    return std::string(buf, r.ptr);
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Columns count characters, as the reader's do.
int column_of(std::string_view line, std::size_t byte_offset) {
  int column = 1;
  for (std::size_t i = 0; i < byte_offset && i < line.size(); ++i)
    if (!detail::is_continuation(line[i])) ++column;
  return column;
}

}  // namespace

const char* setting_key_name(SettingKey key) { return kKeys[int(key)].name; }
const char* setting_key_help(SettingKey key) { return kKeys[int(key)].help; }

std::optional<SettingKey> parse_setting_key(std::string_view name) {
  for (const KeyInfo& k : kKeys)
    if (name == k.name) return k.key;
  return std::nullopt;
}

bool is_setting_line(std::string_view line) { return detail::trim(line).starts_with("#!"); }

std::string format_utc_iso(std::int64_t unix_ms) {
  const long long seconds = unix_ms >= 0 ? unix_ms / 1000 : -((-unix_ms + 999) / 1000);
  const int ms = int(unix_ms - seconds * 1000);
  const long long days = seconds >= 0 ? seconds / 86400 : -((-seconds + 86399) / 86400);
  const long long sod = seconds - days * 86400;
  std::int64_t y = 0;
  unsigned m = 0, d = 0;
  civil_from_days(days, y, m, d);
  char buf[64];
  if (ms == 0)
    std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lldZ", (long long)y, m, d, sod / 3600, sod / 60 % 60, sod % 60);
  else
    std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lld.%03dZ", (long long)y, m, d, sod / 3600, sod / 60 % 60,
                  sod % 60, ms);
  return buf;
}

std::optional<std::int64_t> parse_utc_iso(std::string_view s) {
  const auto digits = [&](std::size_t at, std::size_t n, int& out) { return read_fixed_digits(s, at, n, out); };
  int y, mo, d, h, mi, sec;
  if (!digits(0, 4, y) || s.size() < 20 || s[4] != '-' || !digits(5, 2, mo) || s[7] != '-' || !digits(8, 2, d) ||
      s[10] != 'T' || !digits(11, 2, h) || s[13] != ':' || !digits(14, 2, mi) || s[16] != ':' ||
      !digits(17, 2, sec))
    return std::nullopt;
  if (!is_valid_date(y, mo, d) || h > 23 || mi > 59 || sec > 59) return std::nullopt;
  std::size_t i = 19;
  double fraction = 0.0, scale = 0.1;
  if (s[i] == '.') {
    ++i;
    const std::size_t first = i;
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i, scale /= 10) fraction += (s[i] - '0') * scale;
    if (i == first) return std::nullopt;
  }
  if (i + 1 != s.size() || s[i] != 'Z') return std::nullopt;
  const long long seconds = days_from_civil(y, unsigned(mo), unsigned(d)) * 86400 + h * 3600 + mi * 60 + sec;
  return seconds * 1000 + std::llround(fraction * 1000);
}

FlightSettings read_settings(const std::vector<csv::Comment>& comments, int header_line,
                             const std::string& file_name, std::vector<Diagnostic>& diagnostics) {
  FlightSettings settings;
  FlightEnvironment& env = settings.environment;
  // Where each setting's value was written, to put validate_environment's findings on it.
  std::array<std::pair<int, int>, kSettingKeyCount> where{};
  std::vector<std::pair<int, int>> failure_where;
  const auto report = [&](int line, int column, Severity severity, std::string message) {
    diagnostics.push_back({file_name, line, column, severity, std::move(message)});
  };

  for (const csv::Comment& comment : comments) {
    const std::string_view line = comment.text;
    if (!is_setting_line(line)) continue;
    const std::size_t marker = line.find("#!");
    if (header_line > 0 && comment.line > header_line) {
      report(comment.line, column_of(line, marker), Severity::Error,
             "settings go above the header line (line " + std::to_string(header_line) +
                 "), with the others; move this line up");
      continue;
    }
    // A spreadsheet pads the line with empty cells: "#! qnh_hpa = 1002,,,,".
    std::string_view body = line.substr(marker + 2);
    while (!body.empty() && (body.back() == ',' || detail::is_blank(body.back()))) body.remove_suffix(1);
    const std::size_t body_at = marker + 2;
    const std::size_t eq = body.find('=');
    const std::string_view key_text = detail::trim(body.substr(0, eq));
    const std::size_t key_at = body_at + std::size_t(key_text.data() - body.data());
    if (eq == std::string_view::npos) {
      report(comment.line, column_of(line, key_at), Severity::Error,
             "a setting line is '#! key = value', e.g. '#! qnh_hpa = 1002'; this one has no '='");
      continue;
    }
    const std::optional<SettingKey> key = parse_setting_key(key_text);
    if (!key) {
      std::string known;
      for (const KeyInfo& k : kKeys) known += std::string(known.empty() ? "" : ", ") + k.name;
      report(comment.line, column_of(line, key_at), Severity::Error,
             "unknown setting '" + std::string(key_text) + "' (the settings are " + known + ")");
      continue;
    }
    const std::string_view value = detail::trim(body.substr(eq + 1));
    const std::size_t value_at = body_at + eq + 1 + std::size_t(value.data() - body.substr(eq + 1).data());
    const int value_column = column_of(line, value_at);
    const std::string name = setting_key_name(*key);
    if (value.empty()) {
      report(comment.line, value_column, Severity::Error, name + " has no value");
      continue;
    }
    if (*key != SettingKey::Fail && where[int(*key)].first != 0) {
      report(comment.line, column_of(line, key_at), Severity::Error,
             name + " is set twice (first on line " + std::to_string(where[int(*key)].first) + ")");
      continue;
    }
    if (*key == SettingKey::Fail) {
      std::string why;
      const std::optional<Failure> f = parse_failure_spec(value, &why);
      if (!f) {
        report(comment.line, value_column, Severity::Error, "fail: " + why);
        continue;
      }
      env.failures.push_back(*f);
      failure_where.push_back({comment.line, value_column});
      continue;
    }
    if (*key == SettingKey::StartTime) {
      const std::optional<std::int64_t> t = parse_utc_iso(value);
      if (!t) {
        report(comment.line, value_column, Severity::Error,
               "start_time_utc '" + std::string(value) + "' is not a UTC time like 2026-05-01T09:30:00Z");
        continue;
      }
      settings.start_time_unix_ms = *t;
      where[int(*key)] = {comment.line, value_column};
      continue;
    }
    if (*key == SettingKey::Track) {
      settings.track = std::string(value);
      where[int(*key)] = {comment.line, value_column};
      continue;
    }
    const detail::Number n = detail::parse_number(value);
    if (n.error != detail::NumberError::None) {
      report(comment.line, value_column, Severity::Error, detail::number_error_message(name, value, n.error));
      continue;
    }
    where[int(*key)] = {comment.line, value_column};
    switch (*key) {
      case SettingKey::OriginLat: env.origin_lat_deg = n.value; break;
      case SettingKey::OriginLon: env.origin_lon_deg = n.value; break;
      case SettingKey::FieldElevation: env.field_elevation_m = n.value; break;
      case SettingKey::Qnh: env.qnh_hpa = n.value; break;
      case SettingKey::IsaDev: env.isa_dev_c = n.value; break;
      case SettingKey::Kollsman: env.kollsman_hpa = n.value; break;
      case SettingKey::Variation: env.variation_deg = n.value; break;
      case SettingKey::Dip: env.dip_deg = n.value; break;
      case SettingKey::StartTime:
      case SettingKey::Fail:
      case SettingKey::Track: break;
    }
  }

  for (const EnvironmentProblem& p : validate_environment(env)) {
    std::pair<int, int> at{0, 0};
    switch (p.field) {
      case EnvironmentField::Latitude: at = where[int(SettingKey::OriginLat)]; break;
      case EnvironmentField::Longitude: at = where[int(SettingKey::OriginLon)]; break;
      case EnvironmentField::Elevation: at = where[int(SettingKey::FieldElevation)]; break;
      case EnvironmentField::Qnh: at = where[int(SettingKey::Qnh)]; break;
      case EnvironmentField::IsaDev: at = where[int(SettingKey::IsaDev)]; break;
      case EnvironmentField::Kollsman: at = where[int(SettingKey::Kollsman)]; break;
      case EnvironmentField::Variation: at = where[int(SettingKey::Variation)]; break;
      case EnvironmentField::Dip: at = where[int(SettingKey::Dip)]; break;
      case EnvironmentField::FailureTime:
        if (p.index >= 0 && std::size_t(p.index) < failure_where.size()) at = failure_where[std::size_t(p.index)];
        break;
    }
    if (at.first == 0) continue;  // a default value: nothing in the file to point at
    report(at.first, at.second, p.severity, p.message);
  }
  return settings;
}

FlightSettings SettingsOverride::applied_to(FlightSettings settings) const {
  FlightEnvironment& env = settings.environment;
  if (origin_lat_deg) env.origin_lat_deg = *origin_lat_deg;
  if (origin_lon_deg) env.origin_lon_deg = *origin_lon_deg;
  if (field_elevation_m) env.field_elevation_m = *field_elevation_m;
  if (start_time_unix_ms) settings.start_time_unix_ms = start_time_unix_ms;
  if (qnh_hpa) env.qnh_hpa = *qnh_hpa;
  if (isa_dev_c) env.isa_dev_c = *isa_dev_c;
  if (kollsman_hpa) env.kollsman_hpa = kollsman_hpa;
  if (variation_deg) env.variation_deg = variation_deg;
  if (dip_deg) env.dip_deg = dip_deg;
  if (failures)  // added to the file's: the instructor's failures of the table fly too
    for (const Failure& f : *failures)
      if (std::find(env.failures.begin(), env.failures.end(), f) == env.failures.end()) env.failures.push_back(f);
  return settings;
}

std::vector<std::string> setting_values(const FlightSettings& settings, SettingKey key) {
  const FlightEnvironment& env = settings.environment;
  const FlightEnvironment defaults;
  std::vector<std::string> out;
  const auto number_if = [&](bool present, double v) {
    if (present) out.push_back(number_text(v));
  };
  switch (key) {
    case SettingKey::OriginLat: number_if(env.origin_lat_deg != defaults.origin_lat_deg, env.origin_lat_deg); break;
    case SettingKey::OriginLon: number_if(env.origin_lon_deg != defaults.origin_lon_deg, env.origin_lon_deg); break;
    case SettingKey::FieldElevation:
      number_if(env.field_elevation_m != defaults.field_elevation_m, env.field_elevation_m);
      break;
    case SettingKey::StartTime:
      if (settings.start_time_unix_ms) out.push_back(format_utc_iso(*settings.start_time_unix_ms));
      break;
    case SettingKey::Qnh: number_if(env.qnh_hpa != defaults.qnh_hpa, env.qnh_hpa); break;
    case SettingKey::IsaDev: number_if(env.isa_dev_c != defaults.isa_dev_c, env.isa_dev_c); break;
    case SettingKey::Kollsman: number_if(env.kollsman_hpa.has_value(), env.kollsman_hpa.value_or(0)); break;
    case SettingKey::Variation: number_if(env.variation_deg.has_value(), env.variation_deg.value_or(0)); break;
    case SettingKey::Dip: number_if(env.dip_deg.has_value(), env.dip_deg.value_or(0)); break;
    case SettingKey::Fail:
      for (const Failure& f : env.failures) out.push_back(std::string(failure_name(f.kind)) + "@" + number_text(f.from_s));
      break;
    case SettingKey::Track:
      if (!settings.track.empty()) out.push_back(settings.track);
      break;
  }
  return out;
}

std::string format_setting_lines(const FlightSettings& settings, std::string_view line_break) {
  std::string text;
  for (const KeyInfo& k : kKeys)
    for (const std::string& value : setting_values(settings, k.key))
      text.append("#! ").append(k.name).append(" = ").append(value).append(line_break);
  return text;
}

}  // namespace gyropanel
