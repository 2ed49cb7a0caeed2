// KML 2.2 (OGC 07-147r2) with Google's gx extension: the flight as a gx:Track (a time and a
// lon lat alt per sample, heights absolute = m MSL), the same path as a LineString for viewers
// without gx, and a placemark per maneuver start with its note.
#include <cstdio>

#include "gyropanel/interop/export_flight.hpp"

namespace gyropanel::interop {
namespace {

// KML's coordinate order is longitude, latitude, altitude; 8 decimals are about a millimetre.
std::string coordinates(const GeoSample& g, char separator) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.8f%c%.8f%c%.3f", g.lon_deg, separator, g.lat_deg, separator, g.altitude_msl_m);
  return buf;
}

std::string track(const ExportFlight& flight, const LocalFrame& frame) {
  std::string whens, coords;
  for (const ExportSample& s : flight.samples) {
    whens += "      <when>" + utc_text_of(flight.settings, s.t_s) + "</when>\n";
    coords += "      <gx:coord>" + coordinates(geo_of(frame, flight.settings, s), ' ') + "</gx:coord>\n";
  }
  return "  <Placemark><name>" + xml_escape(flight.name) +
         "</name>\n    <gx:Track><altitudeMode>absolute</altitudeMode>\n" + whens + coords +
         "    </gx:Track>\n  </Placemark>\n";
}

std::string line_string(const ExportFlight& flight, const LocalFrame& frame) {
  std::string out = "  <Placemark><name>" + xml_escape(flight.name) +
                    " (path)</name>\n    <LineString><altitudeMode>absolute</altitudeMode><coordinates>\n";
  for (const ExportSample& s : flight.samples)
    out += "      " + coordinates(geo_of(frame, flight.settings, s), ',') + "\n";
  return out + "    </coordinates></LineString>\n  </Placemark>\n";
}

std::string maneuver_placemark(const ExportFlight& flight, const LocalFrame& frame, const ManeuverStart& start) {
  std::string out = "    <Placemark><name>Maneuver " + std::to_string(start.maneuver) + "</name>";
  if (!start.note.empty()) out += "<description>" + xml_escape(start.note) + "</description>";
  out += "<TimeStamp><when>" + utc_text_of(flight.settings, start.at.t_s) + "</when></TimeStamp>";
  return out + "<Point><altitudeMode>absolute</altitudeMode><coordinates>" +
         coordinates(geo_of(frame, flight.settings, start.at), ',') + "</coordinates></Point></Placemark>\n";
}

}  // namespace

std::string write_kml(const ExportFlight& flight) {
  const LocalFrame frame = frame_of(flight.settings);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\" xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n"
      "<Document><name>" +
      xml_escape(flight.name) + "</name><description>" + xml_escape(flight.aircraft_name) + "</description>\n";
  out += track(flight, frame) + line_string(flight, frame);
  out += "  <Folder><name>Maneuvers</name>\n";
  for (const ManeuverStart& start : flight.maneuver_starts) out += maneuver_placemark(flight, frame, start);
  return out + "  </Folder>\n</Document>\n</kml>\n";
}

}  // namespace gyropanel::interop
