// GPX 1.0 and 1.1: the track points (trk/trkseg/trkpt), or, in a file without tracks, the
// route points (rte/rtept), each with lat and lon attributes, <ele> and <time>.
#include <optional>

#include "gyropanel/interop/reader_diagnostics.hpp"
#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_text.hpp"
#include "gyropanel/interop/xml_events.hpp"
#include "gyropanel/model/text_util.hpp"

namespace gyropanel::interop {
namespace {

class GpxHandler : public XmlHandler {
 public:
  explicit GpxHandler(const std::string& file) : issues_(file) {}

  void start(std::string_view name, const std::vector<XmlAttribute>& attributes, int line, int column) override {
    if (depth_++ == 0 && name != "gpx")
      error(line, column, "not a GPX file: the root element is <" + std::string(name) + ">, not <gpx>");
    if (name != "trkpt" && name != "rtept") return;
    point_ = Point{};
    point_->is_route = name == "rtept";
    point_->line = line;
    point_->column = column;
    for (const XmlAttribute& a : attributes) {
      if (a.name == "lat") {
        point_->lat = number(a.value, "lat", line, column);
        point_->lat_seen = true;
      }
      if (a.name == "lon") {
        point_->lon = number(a.value, "lon", line, column);
        point_->lon_seen = true;
      }
    }
  }

  void end(std::string_view name, std::string_view text, int line, int column) override {
    --depth_;
    if (!point_) return;
    if (name == "ele") {
      point_->ele = number(text, "ele", line, column);
      point_->has_ele = true;
    } else if (name == "time") {
      point_->time_ms = parse_iso_time_ms(text);
      if (!point_->time_ms) error(line, column, "time must be an ISO 8601 date and time, got " + quoted(text));
      point_->has_time = true;
    } else if (name == "trkpt" || name == "rtept") {
      finish_point();
    }
  }

  bool should_stop() const override { return issues_.full(); }

  TrackReadResult result() && {
    TrackReadResult r;
    r.fixes = std::move(track_.empty() ? route_ : track_);
    r.diagnostics = issues_.take();
    r.altitude_source = "GPX <ele>";
    return r;
  }
  std::vector<Diagnostic>& diagnostics() { return issues_.list(); }

 private:
  struct Point {
    bool is_route = false;
    int line = 0, column = 0;
    std::optional<double> lat, lon, ele;
    bool lat_seen = false, lon_seen = false, has_ele = false, has_time = false;
    std::optional<std::int64_t> time_ms;
  };

  std::optional<double> number(std::string_view text, const char* what, int line, int column) {
    const std::optional<double> v = parse_number(text);
    if (!v) error(line, column, std::string(what) + " must be a number, got " + quoted(text));
    return v;
  }

  void error(int line, int column, std::string message) { issues_.error(line, column, std::move(message)); }

  void finish_point() {
    Point p = *point_;
    point_.reset();
    const char* what = p.is_route ? "route point" : "track point";
    if (!p.lat_seen || !p.lon_seen) return error(p.line, p.column, std::string(what) + " needs lat and lon attributes");
    if (!p.lat || !p.lon) return;  // reported
    if (const auto why = check_lat_lon(*p.lat, *p.lon)) return error(p.line, p.column, *why);
    if (!p.has_time)
      return error(p.line, p.column, std::string(what) + " has no <time> (a flight needs the time of every fix)");
    if (!p.has_ele)
      return error(p.line, p.column, std::string(what) + " has no <ele> (a flight needs the altitude of every fix)");
    if (!p.time_ms || !p.ele) return;
    (p.is_route ? route_ : track_).push_back(Fix{*p.time_ms, *p.lat, *p.lon, *p.ele, p.line});
  }

  ReaderDiagnostics issues_;
  int depth_ = 0;
  std::optional<Point> point_;
  std::vector<Fix> track_, route_;
};

}  // namespace

TrackReadResult read_gpx(std::string_view text, const std::string& file_name) {
  GpxHandler handler(file_name);
  parse_xml(text, file_name, handler, handler.diagnostics());
  return std::move(handler).result();
}

}  // namespace gyropanel::interop
