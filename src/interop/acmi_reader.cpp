// Tacview ACMI 2.2 text, as `gyropanel export` writes it: the header lines (FileType,
// FileVersion), the global object 0's ReferenceTime, ReferenceLongitude and ReferenceLatitude,
// `#seconds` frames, and `id,T=lon|lat|alt[|...],...` lines whose lon and lat are relative to
// the reference and whose empty fields keep the value before. The first object given a
// position is the aircraft; other objects are skipped.
#include <cmath>
#include <optional>

#include "gyropanel/interop/reader_diagnostics.hpp"
#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_text.hpp"
#include "gyropanel/model/text_util.hpp"

namespace gyropanel::interop {
namespace {

// The properties of an object line, split at commas that are not escaped with a backslash.
std::vector<std::string_view> split_properties(std::string_view line) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\')
      ++i;
    else if (line[i] == ',') {
      parts.push_back(line.substr(start, i - start));
      start = i + 1;
    }
  }
  parts.push_back(line.substr(start));
  return parts;
}

std::vector<std::string_view> split_bars(std::string_view value) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t at; (at = value.find('|', start)) != std::string_view::npos; start = at + 1)
    parts.push_back(value.substr(start, at - start));
  parts.push_back(value.substr(start));
  return parts;
}

class AcmiReader {
 public:
  AcmiReader(std::string_view text, const std::string& file) : text_(text), issues_(file) {}

  TrackReadResult read() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
    int number = 0;
    for (std::size_t at = 0; at < text_.size() && !issues_.full();) {
      // A line ending in a backslash goes on on the next one (multi-line text properties).
      const int first_line = number + 1;
      std::string joined;
      std::size_t end;
      for (;;) {
        end = std::min(text_.find('\n', at), text_.size());
        std::string_view piece = text_.substr(at, end - at);
        if (!piece.empty() && piece.back() == '\r') piece.remove_suffix(1);
        ++number;
        at = end + 1;
        if (!piece.empty() && piece.back() == '\\' && at < text_.size()) {
          joined.append(piece.substr(0, piece.size() - 1)).push_back('\n');
          continue;
        }
        joined.append(piece);
        break;
      }
      line(trim_space(joined), first_line);
    }
    if (!issues_.any() && !saw_type_) error(1, 1, "not a Tacview ACMI text file: no FileType=text/acmi/tacview line");
    r_.diagnostics = issues_.take();
    return std::move(r_);
  }

 private:
  void error(int line, int column, std::string message) { issues_.error(line, column, std::move(message)); }

  void line(std::string_view s, int number) {
    if (s.empty() || s.substr(0, 2) == "//") return;
    if (!saw_type_) {
      if (s != "FileType=text/acmi/tacview") {
        error(number, 1,
              "not a Tacview ACMI text file: the first line must be FileType=text/acmi/tacview, got " + quoted(s));
        issues_.stop();  // one message is enough: nothing after it is ACMI
        return;
      }
      saw_type_ = true;
      return;
    }
    if (s.substr(0, 12) == "FileVersion=") {
      if (s.substr(12, 2) != "2.") error(number, 13, "only ACMI FileVersion 2.x is read, got " + quoted(s.substr(12)));
      return;
    }
    if (s[0] == '#') return frame(s, number);
    if (s[0] == '-') return;  // an object leaves the battlefield
    const std::size_t comma = s.find(',');
    if (comma == std::string_view::npos) return error(number, 1, "expected id,property=value, got " + quoted(s));
    const std::string_view id = s.substr(0, comma);
    const std::vector<std::string_view> properties = split_properties(s.substr(comma + 1));
    if (id == "0") return global(properties, number, int(comma) + 2);
    for (std::string_view p : properties)
      if (p.substr(0, 2) == "T=") object_position(id, p.substr(2), number, int(p.data() - s.data()) + 3);
  }

  void frame(std::string_view s, int number) {
    const auto seconds = parse_number(s.substr(1));
    if (!seconds) return error(number, 2, "a frame's time must be a number of seconds, got " + quoted(s.substr(1)));
    if (std::abs(*seconds) > 1e9) return error(number, 2, "a frame's time must be within 10^9 s of the reference time");
    frame_s_ = *seconds;
  }

  void global(const std::vector<std::string_view>& properties, int number, int column) {
    for (std::string_view p : properties) {
      const std::size_t eq = p.find('=');
      if (eq == std::string_view::npos) continue;
      const std::string_view key = p.substr(0, eq), value = p.substr(eq + 1);
      if (key == "ReferenceTime") {
        reference_ms_ = parse_iso_time_ms(value);
        if (!reference_ms_)
          error(number, column, "ReferenceTime must be an ISO 8601 date and time, got " + quoted(value));
      } else if (key == "ReferenceLongitude" || key == "ReferenceLatitude") {
        const auto v = parse_number(value);
        if (!v)
          error(number, column, std::string(key) + " must be a number, got " + quoted(value));
        else
          (key == "ReferenceLongitude" ? ref_lon_ : ref_lat_) = *v;
      }
    }
  }

  void object_position(std::string_view id, std::string_view value, int number, int column) {
    if (aircraft_.empty()) aircraft_ = std::string(id);
    if (id != aircraft_) return;
    const std::vector<std::string_view> fields = split_bars(value);
    if (fields.size() != 3 && fields.size() != 5 && fields.size() != 6 && fields.size() != 9)
      return error(number, column,
                   "T must have 3, 5, 6 or 9 fields separated by |, got " + std::to_string(fields.size()));
    static const char* names[] = {"longitude", "latitude", "altitude"};
    std::optional<double>* known[] = {&lon_, &lat_, &alt_};
    for (int i = 0; i < 3; ++i) {
      if (trim_space(fields[std::size_t(i)]).empty()) continue;  // unchanged
      const auto v = parse_number(fields[std::size_t(i)]);
      if (!v)
        return error(number, column,
                     std::string("T ") + names[i] + " must be a number, got " + quoted(fields[std::size_t(i)]));
      *known[i] = *v;
    }
    if (!lon_ || !lat_ || !alt_) return;
    if (!reference_ms_) return error(number, 1, "a position before 0,ReferenceTime= (the fixes' time is unknown)");
    const double lat = ref_lat_ + *lat_, lon = ref_lon_ + *lon_;
    if (const auto why = check_lat_lon(lat, lon)) return error(number, column, *why);
    r_.fixes.push_back(Fix{*reference_ms_ + std::int64_t(std::llround(frame_s_ * 1000.0)), lat, lon, *alt_, number});
  }

  std::string_view text_;
  ReaderDiagnostics issues_;
  TrackReadResult r_{{}, {}, "ACMI altitude", 0, {}};
  bool saw_type_ = false;
  std::optional<std::int64_t> reference_ms_;
  double ref_lon_ = 0.0, ref_lat_ = 0.0, frame_s_ = 0.0;
  std::string aircraft_;
  std::optional<double> lon_, lat_, alt_;
};

}  // namespace

TrackReadResult read_acmi(std::string_view text, const std::string& file_name) {
  return AcmiReader(text, file_name).read();
}

}  // namespace gyropanel::interop
