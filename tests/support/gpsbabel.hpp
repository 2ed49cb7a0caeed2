#pragma once
// Reads a GPS file back with gpsbabel (an independent reader), converting it to GPX and
// picking out its waypoints and track points (with the name of the track each is in).
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace gyropanel::test {

struct BabelPoint {
  std::string track;  // "" for a waypoint
  double lat_deg = 0.0, lon_deg = 0.0;
  std::optional<double> ele_m;
  std::string time;  // as gpsbabel writes it ("2026-05-01T23:50:00Z", "...:00.500Z"), "" when none
  std::string name;  // waypoints
};

struct BabelRead {
  std::vector<BabelPoint> waypoints;
  std::vector<BabelPoint> track_points;
};

inline bool have_gpsbabel() { return std::system("gpsbabel -V >/dev/null 2>&1") == 0; }

namespace babel_detail {
inline std::string attribute(const std::string& tag, const std::string& name) {
  const auto at = tag.find(name + "=\"");
  if (at == std::string::npos) return "";
  const auto from = at + name.size() + 2;
  return tag.substr(from, tag.find('"', from) - from);
}
inline std::string element(const std::string& body, const std::string& name) {
  const auto at = body.find("<" + name + ">");
  if (at == std::string::npos) return "";
  const auto from = at + name.size() + 2;
  return body.substr(from, body.find("</" + name + ">", from) - from);
}
inline BabelPoint point(const std::string& xml, std::size_t open, std::size_t end, const std::string& track) {
  const std::string tag = xml.substr(open, xml.find('>', open) - open);
  const std::string body = xml.substr(open, end - open);
  BabelPoint p;
  p.track = track;
  p.lat_deg = std::stod(attribute(tag, "lat"));
  p.lon_deg = std::stod(attribute(tag, "lon"));
  if (const std::string e = element(body, "ele"); !e.empty()) p.ele_m = std::stod(e);
  p.time = element(body, "time");
  p.name = element(body, "name");
  return p;
}
}  // namespace babel_detail

// format: gpsbabel's input format name (gpx, kml, igc). Nothing when gpsbabel fails.
inline std::optional<BabelRead> read_with_gpsbabel(const std::string& format, const std::string& path) {
  const std::string out = path + ".babel.gpx";
  const std::string cmd = "gpsbabel -w -t -i " + format + " -f '" + path + "' -o gpx -F '" + out + "' 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) return std::nullopt;
  const std::string xml = read_bytes(out);
  std::filesystem::remove(out);
  BabelRead read;
  for (std::size_t at = xml.find("<wpt "); at != std::string::npos; at = xml.find("<wpt ", at + 1))
    read.waypoints.push_back(babel_detail::point(xml, at, xml.find("</wpt>", at), ""));
  for (std::size_t trk = xml.find("<trk>"); trk != std::string::npos; trk = xml.find("<trk>", trk + 1)) {
    const std::size_t trk_end = xml.find("</trk>", trk);
    const std::string name = babel_detail::element(xml.substr(trk, xml.find("<trkseg>", trk) - trk), "name");
    for (std::size_t at = xml.find("<trkpt ", trk); at != std::string::npos && at < trk_end;
         at = xml.find("<trkpt ", at + 1))
      read.track_points.push_back(babel_detail::point(xml, at, xml.find("</trkpt>", at), name));
  }
  return read;
}

}  // namespace gyropanel::test
