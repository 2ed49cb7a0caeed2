// Track formats, reading a track file, the shared text helpers and the cleaning of fixes.
#include "gyropanel/interop/track.hpp"

#include <algorithm>
#include <cctype>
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

namespace {

// The text's lines from the start, a line at a time (CR, LF or CRLF), blank lines skipped.
class HeadLines {
 public:
  explicit HeadLines(std::string_view text) : rest_(text) {}
  std::optional<std::string_view> next() {
    while (!rest_.empty()) {
      std::size_t end = 0;
      while (end < rest_.size() && !is_break(rest_[end])) ++end;
      const std::string_view line = trim_space(rest_.substr(0, end));
      rest_.remove_prefix(end);
      while (!rest_.empty() && is_break(rest_.front())) rest_.remove_prefix(1);
      if (!line.empty()) return line;
    }
    return std::nullopt;
  }

 private:
  std::string_view rest_;
};

// The root element of an XML text: the first tag that is not the prologue, a comment or a
// declaration, lower-cased ("gpx", "kml"); "" when the head has none.
std::string xml_root(std::string_view text) {
  std::size_t at = 0;
  while ((at = text.find('<', at)) != std::string_view::npos) {
    const std::string_view tag = text.substr(at + 1);
    if (tag.rfind("!--", 0) == 0) {
      at = text.find("-->", at);
      if (at == std::string_view::npos) return "";
      continue;
    }
    if (!tag.empty() && (tag.front() == '?' || tag.front() == '!')) {
      ++at;
      continue;
    }
    std::size_t end = 0;
    while (end < tag.size() && tag[end] != '>' && tag[end] != '/' && !std::isspace((unsigned char)tag[end])) ++end;
    return lower(tag.substr(0, end));
  }
  return "";
}

// An IGC record of `type` whose next `code` characters are upper-case letters or digits: "AXXX",
// "HFDTE" (a CSV header that starts with an A or an H has lower-case names or commas there).
bool is_igc_record(std::string_view line, char type, std::size_t code) {
  if (line.size() <= code || line.front() != type) return false;
  for (std::size_t k = 1; k <= code; ++k)
    if (!std::isupper((unsigned char)line[k]) && !std::isdigit((unsigned char)line[k])) return false;
  return true;
}

std::vector<std::string> csv_names(std::string_view line) {
  std::vector<std::string> names;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= line.size(); ++k)
    if (k == line.size() || line[k] == ',') {
      std::string_view name = trim_space(line.substr(start, k - start));
      if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
      names.emplace_back(name);
      start = k + 1;
    }
  return names;
}

}  // namespace

std::optional<TrackFormat> sniff_track_format(std::string_view head) {
  if (head.rfind(kUtf8Bom, 0) == 0) head.remove_prefix(kUtf8Bom.size());
  HeadLines lines(head);
  const std::optional<std::string_view> first = lines.next();
  if (!first) return std::nullopt;
  if (first->front() == '<') {
    const std::string root = xml_root(head);
    if (root == "gpx") return TrackFormat::Gpx;
    if (root == "kml" || root == "kml:kml") return TrackFormat::Kml;
    return std::nullopt;
  }
  if (first->rfind("FileType=text/acmi/tacview", 0) == 0) return TrackFormat::Acmi;
  if (is_igc_record(*first, 'A', 3)) {  // IGC: the A record (its logger's maker), then H records
    const std::optional<std::string_view> second = lines.next();
    if (second && is_igc_record(*second, 'H', 4) &&
        std::string_view("FOP").find((*second)[1]) != std::string_view::npos)
      return TrackFormat::Igc;
  }
  std::optional<std::string_view> header = first;
  while (header && header->front() == '#') header = lines.next();  // a table's comments and settings
  if (header && csv_header_names_fixes(csv_names(*header))) return TrackFormat::Csv;
  return std::nullopt;
}

std::optional<TrackFormat> track_format_of_file(const std::string& path) {
  const std::optional<TrackFormat> by_name = track_format_of_path(path);
  const std::optional<TrackFormat> not_a_table = by_name == TrackFormat::Csv ? std::nullopt : by_name;
  std::ifstream in(path, std::ios::binary);
  if (!in) return not_a_table;  // unreadable: the name says what it was meant to be
  std::string head(kTrackSniffBytes, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  if (in.bad()) return not_a_table;
  if (const std::optional<TrackFormat> by_content = sniff_track_format(head)) return by_content;
  return not_a_table;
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
