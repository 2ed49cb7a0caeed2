// Track formats, reading a track file, the shared text helpers and the cleaning of fixes.
#include "gyropanel/interop/track.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include <GeographicLib/Geodesic.hpp>

#include "gyropanel/interop/reader_diagnostics.hpp"
#include "gyropanel/interop/track_text.hpp"
#include "gyropanel/model/civil_time.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/text_util.hpp"

namespace gyropanel::interop {

const char* track_format_name(TrackFormat format) {
  switch (format) {
    case TrackFormat::Gpx: return "gpx";
    case TrackFormat::Igc: return "igc";
    case TrackFormat::Kml: return "kml";
    case TrackFormat::Acmi: return "acmi";
    case TrackFormat::Csv: return "csv";
  }
  return "?";
}

std::optional<TrackFormat> parse_track_format(std::string_view name) {
  const std::string n = lower(name);
  for (TrackFormat f : {TrackFormat::Gpx, TrackFormat::Igc, TrackFormat::Kml, TrackFormat::Acmi, TrackFormat::Csv})
    if (n == track_format_name(f)) return f;
  return std::nullopt;
}

std::optional<TrackFormat> track_format_of_path(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  const std::size_t slash = path.find_last_of("/\\");
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return std::nullopt;
  return parse_track_format(path.substr(dot + 1));  // ".txt.acmi" ends in ".acmi" too
}

std::optional<std::int64_t> parse_iso_time_ms(std::string_view text) {
  const std::string_view s = trim_space(text);
  int y, mo, d, h, mi, se;
  if (!read_fixed_digits(s, 0, 4, y) || s.size() < 19 || s[4] != '-' || !read_fixed_digits(s, 5, 2, mo) ||
      s[7] != '-' || !read_fixed_digits(s, 8, 2, d) || (s[10] != 'T' && s[10] != ' ') ||
      !read_fixed_digits(s, 11, 2, h) || s[13] != ':' || !read_fixed_digits(s, 14, 2, mi) || s[16] != ':' ||
      !read_fixed_digits(s, 17, 2, se))
    return std::nullopt;
  if (!is_valid_date(y, mo, d) || h > 23 || mi > 59 || se > 60) return std::nullopt;
  std::size_t at = 19;
  double fraction = 0.0;
  if (at < s.size() && (s[at] == '.' || s[at] == ',')) {
    double scale = 0.1;
    std::size_t k = at + 1;
    for (; k < s.size() && s[k] >= '0' && s[k] <= '9'; ++k, scale /= 10) fraction += (s[k] - '0') * scale;
    if (k == at + 1) return std::nullopt;
    at = k;
  }
  std::int64_t offset_min = 0;
  if (at < s.size()) {
    if (s[at] == 'Z' || s[at] == 'z') {
      ++at;
    } else if (s[at] == '+' || s[at] == '-') {
      int oh, om = 0;
      if (!read_fixed_digits(s, at + 1, 2, oh)) return std::nullopt;
      std::size_t k = at + 3;
      if (k < s.size() && s[k] == ':') ++k;
      if (k < s.size() && !read_fixed_digits(s, k, 2, om)) return std::nullopt;
      if (k < s.size()) k += 2;
      offset_min = (s[at] == '-' ? -1 : 1) * (oh * 60 + om);
      at = k;
    }
  }
  if (at != s.size()) return std::nullopt;
  const std::int64_t seconds = days_from_civil(y, unsigned(mo), unsigned(d)) * 86400 + h * 3600 + mi * 60 + se;
  return (seconds - offset_min * 60) * 1000 + std::int64_t(std::llround(fraction * 1000));
}

std::string_view trim_space(std::string_view s) {
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

std::optional<double> parse_number(std::string_view text) {
  std::string_view s = trim_space(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value, std::chars_format::general);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::string> check_lat_lon(double lat_deg, double lon_deg) {
  std::ostringstream why;
  if (!(lat_deg >= -90.0 && lat_deg <= 90.0))
    why << "latitude must be between -90 and 90, got " << lat_deg;
  else if (!(lon_deg >= -180.0 && lon_deg <= 180.0))
    why << "longitude must be between -180 and 180, got " << lon_deg;
  else
    return std::nullopt;
  return why.str();
}

const char* altitude_choice_name(AltitudeChoice choice) {
  switch (choice) {
    case AltitudeChoice::Auto: return "auto";
    case AltitudeChoice::Gnss: return "gnss";
    case AltitudeChoice::Pressure: return "pressure";
  }
  return "auto";
}

std::optional<AltitudeChoice> parse_altitude_choice(std::string_view name) {
  for (AltitudeChoice c : {AltitudeChoice::Auto, AltitudeChoice::Gnss, AltitudeChoice::Pressure})
    if (name == altitude_choice_name(c)) return c;
  return std::nullopt;
}

TrackReadResult read_track_text(std::string_view text, TrackFormat format, const std::string& file_name,
                                const TrackReadOptions& options) {
  if (text.empty()) {
    TrackReadResult r;
    r.diagnostics.push_back(reader_error(file_name, 0, 0, "file is empty"));
    return r;
  }
  if (std::optional<Diagnostic> not_text = find_not_text(text, file_name)) {
    TrackReadResult r;
    r.diagnostics.push_back(*not_text);
    return r;
  }
  TrackReadResult r;
  switch (format) {
    case TrackFormat::Gpx: r = read_gpx(text, file_name); break;
    case TrackFormat::Kml: r = read_kml(text, file_name); break;
    case TrackFormat::Igc: r = read_igc(text, file_name, options); break;
    case TrackFormat::Acmi: r = read_acmi(text, file_name); break;
    case TrackFormat::Csv: r = read_track_csv(text, file_name); break;
  }
  if (has_errors(r.diagnostics)) return r;
  const int last_line = 1 + int(std::count(text.begin(), text.end(), '\n')) - (text.back() == '\n');
  if (r.fixes.empty() && r.no_gps_fix > 0)
    r.diagnostics.push_back(reader_error(
        file_name, last_line, 0,
        "no fixes: all " + std::to_string(r.no_gps_fix) + " B records have validity V (the recorder had no GPS fix)"));
  else if (r.fixes.empty())
    r.diagnostics.push_back(reader_error(
        file_name, last_line, 0,
        std::string("no fixes: the end of the file came before any timed ") + track_format_name(format) + " position"));
  else if (r.fixes.size() == 1)
    r.diagnostics.push_back(reader_error(file_name, r.fixes[0].line, 0, "only one fix; a flight needs two or more"));
  return r;
}

TrackReadResult read_track_file(const std::string& path, TrackFormat format, const TrackReadOptions& options) {
  TrackReadResult r;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    r.diagnostics.push_back(reader_error(path, 0, 0, std::string("cannot read file: ") + std::strerror(errno)));
    return r;
  }
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, std::size_t(in.gcount()));
    if (text.size() > kMaxTrackFileBytes) {
      r.diagnostics.push_back(reader_error(path, 0, 0, "file is too large for a track (more than 256 MiB)"));
      return r;
    }
  }
  if (in.bad()) {
    r.diagnostics.push_back(reader_error(path, 0, 0, std::string("cannot read file: ") + std::strerror(errno)));
    return r;
  }
  return read_track_text(text, format, path, options);
}

namespace {

// Metres between two fixes: the geodesic on WGS84 and the height between them.
double distance_m(const Fix& a, const Fix& b) {
  double s12_m = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12_m);
  return std::hypot(s12_m, b.altitude_msl_m - a.altitude_msl_m);
}

bool too_fast(const Fix& a, const Fix& b) {
  const double dt_s = double(b.time_unix_ms - a.time_unix_ms) / 1000.0;
  return distance_m(a, b) > kMaxTrackSpeedMps * std::max(dt_s, 1e-3);
}

}  // namespace

CleanTrack clean_track(std::vector<Fix> fixes) {
  CleanTrack out;
  // Time order first: a fix at the time of the one kept before it is a duplicate, an earlier
  // one is time going backwards.
  std::vector<Fix> ordered;
  ordered.reserve(fixes.size());
  for (const Fix& f : fixes) {
    if (!ordered.empty() && f.time_unix_ms == ordered.back().time_unix_ms) {
      ++out.dropped.duplicates;
    } else if (!ordered.empty() && f.time_unix_ms < ordered.back().time_unix_ms) {
      ++out.dropped.time_backwards;
    } else {
      ordered.push_back(f);
    }
  }
  // A spike: impossible to reach from the fix kept before and to leave for the next one.
  out.fixes.reserve(ordered.size());
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    const bool spike = !out.fixes.empty() && too_fast(out.fixes.back(), ordered[i]) &&
                       (i + 1 == ordered.size() || too_fast(ordered[i], ordered[i + 1]));
    if (spike)
      ++out.dropped.impossible_jumps;
    else
      out.fixes.push_back(ordered[i]);
  }
  return out;
}

}  // namespace gyropanel::interop
