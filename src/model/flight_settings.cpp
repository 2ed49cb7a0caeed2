// A flight's settings as `#! key = value` lines above a table's header (flight_settings.hpp).
// The keys, their kinds and ranges are setting_key_table() (real_environment.cpp).
#include "gyropanel/model/flight_settings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/civil_time.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/table_number.hpp"
#include "gyropanel/model/text_util.hpp"

namespace gyropanel {
namespace {

// Columns count characters, as the reader's do.
int column_of(std::string_view line, std::size_t byte_offset) {
  int column = 1;
  for (std::size_t i = 0; i < byte_offset && i < line.size(); ++i)
    if (!detail::is_continuation(line[i])) ++column;
  return column;
}

// A line that is one quoted CSV field, unquoted: the text and, for each of its bytes (and one
// past the end), the byte of the written line it came from.
struct Unquoted {
  std::string text;
  std::vector<std::size_t> at;
};

std::optional<Unquoted> unquote_line(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && detail::is_blank(line[i])) ++i;
  if (i >= line.size() || line[i] != '"') return std::nullopt;
  Unquoted u;
  for (++i;; ++i) {
    if (i >= line.size()) return std::nullopt;  // no closing quote
    if (line[i] != '"') {
      u.text.push_back(line[i]);
      u.at.push_back(i);
    } else if (i + 1 < line.size() && line[i + 1] == '"') {
      u.text.push_back('"');
      u.at.push_back(i++);
    } else {
      break;
    }
  }
  u.at.push_back(i);
  // After the closing quote only the empty cells a spreadsheet pads the row with.
  for (std::size_t j = i + 1; j < line.size(); ++j)
    if (line[j] != ',' && !detail::is_blank(line[j])) return std::nullopt;
  return u;
}

// `text` trimmed, as [begin, end) offsets into it.
std::pair<std::size_t, std::size_t> trimmed_range(std::string_view text, std::size_t begin, std::size_t end) {
  while (begin < end && detail::is_blank(text[begin])) ++begin;
  while (end > begin && detail::is_blank(text[end - 1])) --end;
  return {begin, end};
}

// Splits `text` (the line, or the quoted line's unquoted text) after its "#!"; offsets into
// `text`, mapped to the written line by `written`.
template <class Map>
SettingLineParts split_body(std::string_view text, bool padded, Map written) {
  SettingLineParts parts;
  const std::size_t marker = text.find("#!");
  parts.marker_at = written(marker);
  std::size_t end = text.size();
  // A spreadsheet pads an unquoted line with empty cells: "#! qnh_hpa = 1002,,,,".
  while (end > marker + 2 && ((padded && text[end - 1] == ',') || detail::is_blank(text[end - 1]))) --end;
  const std::size_t eq = text.find('=', marker + 2);
  parts.has_equals = eq != std::string_view::npos && eq < end;
  const auto [key_begin, key_end] = trimmed_range(text, marker + 2, parts.has_equals ? eq : end);
  parts.key = std::string(text.substr(key_begin, key_end - key_begin));
  parts.key_at = written(key_begin);
  if (!parts.has_equals) return parts;
  const auto [value_begin, value_end] = trimmed_range(text, eq + 1, end);
  parts.value = std::string(text.substr(value_begin, value_end - value_begin));
  parts.value_begin = written(value_begin);
  parts.value_end = written(value_end);
  return parts;
}

// A quoted line's number may have a decimal comma (the spreadsheet's locale wrote it; that is
// why it quoted the line): "7,25" reads as 7.25.
std::string with_decimal_point(const SettingLineParts& parts) {
  std::string v = parts.value;
  if (parts.quoted && std::count(v.begin(), v.end(), ',') == 1 && v.find('.') == std::string::npos)
    std::replace(v.begin(), v.end(), ',', '.');
  return v;
}

}  // namespace

const char* setting_key_name(SettingKey key) { return setting_key_info(key).name; }
const char* setting_key_help(SettingKey key) { return setting_key_info(key).help; }

std::optional<SettingKey> parse_setting_key(std::string_view name) {
  for (const SettingKeyInfo& k : setting_key_table())
    if (name == k.name) return k.key;
  return std::nullopt;
}

bool is_setting_line(std::string_view line) { return split_setting_line(line).has_value(); }

std::optional<SettingLineParts> split_setting_line(std::string_view line) {
  if (detail::trim(line).starts_with("#!")) return split_body(line, true, [](std::size_t i) { return i; });
  const std::optional<Unquoted> u = unquote_line(line);
  if (!u || !detail::trim(u->text).starts_with("#!")) return std::nullopt;
  SettingLineParts parts = split_body(u->text, false, [&](std::size_t i) { return u->at[i]; });
  parts.quoted = true;
  return parts;
}

std::string setting_value_as_written(const SettingLineParts& parts, std::string_view value) {
  std::string out(value);
  const bool decimal_comma =
      parts.quoted && parts.value.find(',') != std::string::npos && parts.value.find('.') == std::string::npos;
  if (decimal_comma && std::count(out.begin(), out.end(), '.') == 1) std::replace(out.begin(), out.end(), '.', ',');
  if (!parts.quoted) return out;
  std::string escaped;
  for (const char c : out) {
    if (c == '"') escaped.push_back('"');
    escaped.push_back(c);
  }
  return escaped;
}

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
    std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lldZ", (long long)y, m, d, sod / 3600,
                  sod / 60 % 60, sod % 60);
  else
    std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lld.%03dZ", (long long)y, m, d, sod / 3600,
                  sod / 60 % 60, sod % 60, ms);
  return buf;
}

std::optional<std::int64_t> parse_utc_iso(std::string_view s) {
  const auto digits = [&](std::size_t at, std::size_t n, int& out) { return read_fixed_digits(s, at, n, out); };
  int y, mo, d, h, mi, sec;
  if (!digits(0, 4, y) || s.size() < 20 || s[4] != '-' || !digits(5, 2, mo) || s[7] != '-' || !digits(8, 2, d) ||
      s[10] != 'T' || !digits(11, 2, h) || s[13] != ':' || !digits(14, 2, mi) || s[16] != ':' || !digits(17, 2, sec))
    return std::nullopt;
  if (!is_valid_date(y, mo, d) || h > 23 || mi > 59 || sec > 59) return std::nullopt;
  std::size_t i = 19;
  double fraction = 0.0, scale = 0.1;
  if (s[i] == '.') {
    ++i;
    const std::size_t first = i;
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i) {
      fraction += (s[i] - '0') * scale;
      scale /= 10;
    }
    if (i == first) return std::nullopt;
  }
  if (i + 1 != s.size() || s[i] != 'Z') return std::nullopt;
  const long long seconds = days_from_civil(y, unsigned(mo), unsigned(d)) * 86400 + h * 3600 + mi * 60 + sec;
  return seconds * 1000 + std::llround(fraction * 1000);
}

namespace {

// Reads the setting lines one by one into a SettingsRead, reporting each problem at the key's
// or the value's column, then puts validate_environment's findings where the values were.
class SettingsReader {
 public:
  SettingsReader(int header_line, const std::string& file_name, std::vector<Diagnostic>& diagnostics)
      : header_line_(header_line), file_name_(file_name), diagnostics_(diagnostics) {}

  void read_line(const csv::Comment& comment) {
    const std::optional<SettingLineParts> parts = split_setting_line(comment.text);
    if (!parts) return;
    const std::string_view line = comment.text;
    line_ = comment.line;
    if (header_line_ > 0 && comment.line > header_line_) {
      report(column_of(line, parts->marker_at), Severity::Error,
             "settings go above the header line (line " + std::to_string(header_line_) +
                 "), with the others; move this line up");
      return;
    }
    const int key_column = column_of(line, parts->key_at);
    if (!parts->has_equals) {
      report(key_column, Severity::Error,
             "a setting line is '#! key = value', e.g. '#! qnh_hpa = 1002'; this one has no '='");
      return;
    }
    const std::optional<SettingKey> key = parse_setting_key(parts->key);
    if (!key) {
      std::string known;
      for (const SettingKeyInfo& k : setting_key_table()) known += std::string(known.empty() ? "" : ", ") + k.name;
      report(key_column, Severity::Error, "unknown setting '" + parts->key + "' (the settings are " + known + ")");
      return;
    }
    const SettingKeyInfo& info = setting_key_info(*key);
    const int value_column = column_of(line, parts->value_begin);
    if (parts->value.empty()) {
      report(value_column, Severity::Error, std::string(info.name) + " has no value");
      return;
    }
    const int first = read_.line_of[std::size_t(*key)];
    const bool repeatable = info.kind == SettingKind::Failures || info.kind == SettingKind::Wind;
    if (!repeatable && first != 0) {
      report(key_column, Severity::Error,
             std::string(info.name) + " is set twice (first on line " + std::to_string(first) + ")");
      return;
    }
    value_column_ = value_column;
    if (!read_value(info, *parts, value_column)) return;
    if (info.kind == SettingKind::Failures) {
      read_.failure_lines.push_back(comment.line);
      failure_columns_.push_back(value_column);
    } else if (info.kind == SettingKind::Wind) {
      read_.wind_lines.push_back(comment.line);
      wind_columns_.push_back(value_column);
    } else {
      read_.line_of[std::size_t(*key)] = comment.line;
      value_columns_[std::size_t(*key)] = value_column;
    }
  }

  // validate_environment's findings, at the values they are about (defaults are not in the file).
  SettingsRead finish() {
    for (const EnvironmentProblem& p : validate_environment(read_.settings.environment)) {
      const bool listed = p.field == SettingKey::Fail || p.field == SettingKey::Wind;
      const std::vector<int>& lines = p.field == SettingKey::Fail ? read_.failure_lines : read_.wind_lines;
      const std::vector<int>& columns = p.field == SettingKey::Fail ? failure_columns_ : wind_columns_;
      if (listed && (p.index < 0 || std::size_t(p.index) >= lines.size())) continue;
      line_ = listed ? lines[std::size_t(p.index)] : read_.line_of[std::size_t(p.field)];
      if (line_ == 0) continue;
      report(listed ? columns[std::size_t(p.index)] : value_columns_[std::size_t(p.field)], p.severity, p.message);
    }
    return std::move(read_);
  }

 private:
  void report(int column, Severity severity, std::string message) {
    diagnostics_.push_back({file_name_, line_, column, severity, std::move(message)});
  }

  // A bundled aircraft name, or a profile file that exists (relative to the table's folder).
  bool aircraft_is_found(std::string_view value) {
    if (bundled_aircraft_profile(value)) return true;
    std::filesystem::path path{std::string(value)};
    if (path.is_relative()) path = std::filesystem::path(file_name_).parent_path() / path;
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) return true;
    report(value_column_, Severity::Error,
           looks_like_aircraft_name(value) ? unknown_aircraft_message(value)
                                           : "aircraft: there is no profile file " + path.string());
    return false;
  }

  // Stores the value by its key's kind; false (reported) when it does not read.
  bool read_value(const SettingKeyInfo& info, const SettingLineParts& parts, int column) {
    FlightSettings& settings = read_.settings;
    const std::string_view value = parts.value;
    switch (info.kind) {
      case SettingKind::Failures: {
        std::string why;
        const std::optional<Failure> f = parse_failure_spec(value, &why);
        if (!f) report(column, Severity::Error, "fail: " + why);
        if (f) settings.environment.failures.push_back(*f);
        return f.has_value();
      }
      case SettingKind::Wind: {
        std::string why;
        const std::optional<WindLayer> w = parse_wind_spec(value, &why);
        if (!w) report(column, Severity::Error, "wind: " + why);
        if (w) settings.environment.wind.push_back(*w);
        return w.has_value();
      }
      case SettingKind::Time: {
        const std::optional<std::int64_t> t = parse_utc_iso(value);
        if (!t)
          report(column, Severity::Error,
                 "start_time_utc '" + std::string(value) + "' is not a UTC time like 2026-05-01T09:30:00Z");
        settings.start_time_unix_ms = t ? t : settings.start_time_unix_ms;
        return t.has_value();
      }
      case SettingKind::Text:
        // An aircraft that is not found is reported and kept, as a number out of range is, so
        // that an editor shows the value written and the line it is on.
        if (info.key == SettingKey::Aircraft) aircraft_is_found(value);
        text_setting(settings, info.key) = std::string(value);
        return true;
      case SettingKind::Number:
      case SettingKind::OptionalNumber: break;
    }
    const detail::Number n = detail::parse_number(with_decimal_point(parts));
    if (n.error != detail::NumberError::None) {
      report(column, Severity::Error, detail::number_error_message(info.name, value, n.error));
      return false;
    }
    if (info.kind == SettingKind::Number)
      settings.environment.*info.number = n.value;
    else
      settings.environment.*info.optional = n.value;
    return true;
  }

  int header_line_;
  const std::string& file_name_;
  std::vector<Diagnostic>& diagnostics_;
  int line_ = 0;          // the line being read or reported
  int value_column_ = 0;  // the value being read
  SettingsRead read_;
  std::array<int, kSettingKeyCount> value_columns_{};
  std::vector<int> failure_columns_;
  std::vector<int> wind_columns_;
};

}  // namespace

SettingsRead read_setting_lines(const std::vector<csv::Comment>& comments, int header_line,
                                const std::string& file_name, std::vector<Diagnostic>& diagnostics) {
  SettingsReader reader(header_line, file_name, diagnostics);
  for (const csv::Comment& comment : comments) reader.read_line(comment);
  return reader.finish();
}

FlightSettings read_settings(const std::vector<csv::Comment>& comments, int header_line, const std::string& file_name,
                             std::vector<Diagnostic>& diagnostics) {
  return read_setting_lines(comments, header_line, file_name, diagnostics).settings;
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
  if (wind) env.wind = *wind;
  if (turbulence) env.turbulence = *turbulence;
  if (turbulence_seed) env.turbulence_seed = *turbulence_seed;
  return settings;
}

std::string& text_setting(FlightSettings& settings, SettingKey key) {
  if (key == SettingKey::Turbulence) return settings.environment.turbulence;
  return key == SettingKey::Aircraft ? settings.aircraft : settings.track;
}
const std::string& text_setting(const FlightSettings& settings, SettingKey key) {
  if (key == SettingKey::Turbulence) return settings.environment.turbulence;
  return key == SettingKey::Aircraft ? settings.aircraft : settings.track;
}

std::vector<std::string> setting_values(const FlightSettings& settings, SettingKey key) {
  const SettingKeyInfo& info = setting_key_info(key);
  const FlightEnvironment& env = settings.environment;
  const FlightEnvironment defaults;
  std::vector<std::string> out;
  switch (info.kind) {
    case SettingKind::Number:
      if (env.*info.number != defaults.*info.number) out.push_back(number_text(env.*info.number));
      break;
    case SettingKind::OptionalNumber:
      if (env.*info.optional) out.push_back(number_text(*(env.*info.optional)));
      break;
    case SettingKind::Time:
      if (settings.start_time_unix_ms) out.push_back(format_utc_iso(*settings.start_time_unix_ms));
      break;
    case SettingKind::Failures:
      for (const Failure& f : env.failures)
        out.push_back(std::string(failure_name(f.kind)) + "@" + number_text(f.from_s));
      break;
    case SettingKind::Text:
      if (!text_setting(settings, key).empty()) out.push_back(text_setting(settings, key));
      break;
    case SettingKind::Wind:
      for (const WindLayer& w : env.wind) out.push_back(wind_spec_text(w));
      break;
  }
  return out;
}

std::string format_setting_lines(const FlightSettings& settings, std::string_view line_break) {
  std::string text;
  for (const SettingKeyInfo& k : setting_key_table())
    for (const std::string& value : setting_values(settings, k.key))
      text.append("#! ").append(k.name).append(" = ").append(value).append(line_break);
  return text;
}

}  // namespace gyropanel
