// KML 2.2: the fixes of gx:Track (<when> and <gx:coord> in step), or, in a file without a
// track, the placemarks that have a <TimeStamp><when> and a <Point><coordinates>.
#include <optional>
#include <sstream>

#include "gyropanel/interop/reader_diagnostics.hpp"
#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_text.hpp"
#include "gyropanel/interop/xml_events.hpp"
#include "gyropanel/model/text_util.hpp"

namespace gyropanel::interop {
namespace {

struct Position {
  double lon = 0, lat = 0, alt = 0;
};

class KmlHandler : public XmlHandler {
 public:
  explicit KmlHandler(const std::string& file) : issues_(file) {}

  void start(std::string_view name, const std::vector<XmlAttribute>&, int line, int column) override {
    if (stack_.empty() && name != "kml")
      error(line, column, "not a KML file: the root element is <" + std::string(name) + ">, not <kml>");
    stack_.emplace_back(name);
    if (name == "Track") track_ = Track{line, column, {}, {}};
    if (name == "Placemark") placemark_ = Placemark{};
  }

  void end(std::string_view name, std::string_view text, int line, int column) override {
    stack_.pop_back();
    const std::string_view parent = stack_.empty() ? std::string_view() : std::string_view(stack_.back());
    if (name == "when" && parent == "Track" && track_) {
      track_->times.push_back({time(text, line, column), line});
    } else if (name == "coord" && parent == "Track" && track_) {
      track_->positions.push_back({position(text, ' ', line, column), line, column});
    } else if (name == "Track" && track_) {
      finish_track();
    } else if (name == "when" && parent == "TimeStamp" && placemark_) {
      placemark_->time_ms = time(text, line, column);
      placemark_->has_time = true;
    } else if (name == "coordinates" && parent == "Point" && placemark_) {
      placemark_->position = position(text, ',', line, column);
      placemark_->line = line;
      placemark_->column = column;
    } else if (name == "Placemark" && placemark_) {
      const Placemark p = *placemark_;
      placemark_.reset();
      if (p.has_time && p.time_ms && p.position)
        placemarks_.push_back(Fix{*p.time_ms, p.position->lat, p.position->lon, p.position->alt, p.line});
    }
  }

  bool should_stop() const override { return issues_.full(); }
  std::vector<Diagnostic>& diagnostics() { return issues_.list(); }

  TrackReadResult result() && {
    TrackReadResult r;
    r.fixes = std::move(tracks_.empty() ? placemarks_ : tracks_);
    r.diagnostics = issues_.take();
    r.altitude_source = "KML altitude";
    return r;
  }

 private:
  struct Track {
    int line = 0, column = 0;
    struct When {
      std::optional<std::int64_t> ms;
      int line;
    };
    struct Coord {
      std::optional<Position> p;
      int line, column;
    };
    std::vector<When> times;
    std::vector<Coord> positions;
  };
  struct Placemark {
    bool has_time = false;
    std::optional<std::int64_t> time_ms;
    std::optional<Position> position;
    int line = 0, column = 0;
  };

  void error(int line, int column, std::string message) { issues_.error(line, column, std::move(message)); }

  std::optional<std::int64_t> time(std::string_view text, int line, int column) {
    const auto ms = parse_iso_time_ms(text);
    if (!ms) error(line, column, "when must be an ISO 8601 date and time, got " + quoted(text));
    return ms;
  }

  // "lon lat alt" (gx:coord) or "lon,lat,alt" (coordinates).
  std::optional<Position> position(std::string_view text, char separator, int line, int column) {
    std::vector<std::string_view> parts;
    std::string_view rest = trim_space(text);
    while (!rest.empty()) {
      const std::size_t at = separator == ' ' ? rest.find_first_of(" \t\r\n") : rest.find(separator);
      parts.push_back(trim_space(rest.substr(0, at)));
      if (at == std::string_view::npos) break;
      rest = separator == ' ' ? trim_space(rest.substr(at)) : rest.substr(at + 1);
    }
    if (parts.size() != 3) {
      error(line, column, "a position must be longitude, latitude and altitude, got " + quoted(text));
      return std::nullopt;
    }
    double v[3];
    for (int i = 0; i < 3; ++i) {
      const auto n = parse_number(parts[std::size_t(i)]);
      if (!n) {
        static const char* names[] = {"longitude", "latitude", "altitude"};
        error(line, column, std::string(names[i]) + " must be a number, got " + quoted(parts[std::size_t(i)]));
        return std::nullopt;
      }
      v[i] = *n;
    }
    if (const auto why = check_lat_lon(v[1], v[0])) {
      error(line, column, *why);
      return std::nullopt;
    }
    return Position{v[0], v[1], v[2]};
  }

  void finish_track() {
    const Track t = std::move(*track_);
    track_.reset();
    if (t.times.size() != t.positions.size()) {
      std::ostringstream m;
      m << "gx:Track has " << t.times.size() << " <when> and " << t.positions.size()
        << " <gx:coord>; they must come in pairs";
      return error(t.line, t.column, m.str());
    }
    for (std::size_t i = 0; i < t.times.size(); ++i)
      if (t.times[i].ms && t.positions[i].p)
        tracks_.push_back(Fix{*t.times[i].ms, t.positions[i].p->lat, t.positions[i].p->lon, t.positions[i].p->alt,
                              t.positions[i].line});
  }

  ReaderDiagnostics issues_;
  std::vector<std::string> stack_;
  std::optional<Track> track_;
  std::optional<Placemark> placemark_;
  std::vector<Fix> tracks_, placemarks_;
};

}  // namespace

TrackReadResult read_kml(std::string_view text, const std::string& file_name) {
  KmlHandler handler(file_name);
  parse_xml(text, file_name, handler, handler.diagnostics());
  return std::move(handler).result();
}

}  // namespace gyropanel::interop
