// Tacview ACMI 2.2, text (https://www.tacview.net/documentation/acmi/en/): the header, the
// reference time and point, one aircraft object moved once per sample with
// T=Longitude|Latitude|Altitude|Roll|Pitch|Yaw (longitude and latitude relative to the
// reference point, altitude m MSL, roll + to the right, pitch + nose up, yaw = true heading
// clockwise from north), its airspeeds (m/s), Mach, engine RPM and fuel (kg, kg/h), and a
// bookmark event at each maneuver start.
#include <cmath>

#include "gyropanel/interop/export_flight.hpp"
#include "gyropanel/interop/sample_columns.hpp"
#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop {
namespace {

constexpr const char* kAircraftId = "1";  // object ids are hexadecimal; 0 is the global object

// Text property values end at an unescaped comma; a line break needs a backslash before it.
std::string acmi_text(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == ',' || c == '\n') out += '\\';
    if (c != '\r') out += c;
  }
  return out;
}

// The reference time is the start's whole second; frames are offsets from it in seconds,
// written from the millisecond the other formats use, so that every time is the same.
std::int64_t reference_ms(const FlightSettings& settings) {
  const std::int64_t start_ms = settings.start_or_default_unix_ms();
  return start_ms - ((start_ms % 1000) + 1000) % 1000;
}

std::string frame_line(const FlightSettings& settings, double t_s) {
  const std::int64_t offset_ms = utc_ms_of(settings, t_s) - reference_ms(settings);
  std::string line = "#";  // appended, not "#" + string: GCC 12 warns falsely (-Wrestrict) on that
  line += number_text(double(offset_ms) / 1000.0, 3);
  return line + "\n";
}

// What one object line is written from: the sample, its place on the Earth and the reference point.
struct AcmiSample {
  const ExportSample* sample;
  GeoSample geo;
  GeoSample reference;
};
using AcmiColumn = Column<AcmiSample>;
constexpr ColumnFormat kTrimmed = ColumnFormat::Trimmed;

// T=Longitude|Latitude|Altitude|Roll|Pitch|Yaw, then the named properties.
constexpr AcmiColumn kTransform[] = {
    {"Longitude", "deg", kTrimmed, 8, [](const AcmiSample& a) { return a.geo.lon_deg - a.reference.lon_deg; }},
    {"Latitude", "deg", kTrimmed, 8, [](const AcmiSample& a) { return a.geo.lat_deg - a.reference.lat_deg; }},
    {"Altitude", "m", kTrimmed, 3, [](const AcmiSample& a) { return a.geo.altitude_msl_m; }},
    {"Roll", "deg", kTrimmed, 3, [](const AcmiSample& a) { return a.sample->roll_deg; }},
    {"Pitch", "deg", kTrimmed, 3, [](const AcmiSample& a) { return a.sample->pitch_deg; }},
    {"Yaw", "deg", kTrimmed, 3, [](const AcmiSample& a) { return wrap_360(a.sample->heading_true_deg); }},
};
constexpr AcmiColumn kProperties[] = {
    {"IAS", "m/s", kTrimmed, 3, [](const AcmiSample& a) { return units::kt_to_mps(a.sample->readings.ias_kt); }},
    {"TAS", "m/s", kTrimmed, 3, [](const AcmiSample& a) { return units::kt_to_mps(a.sample->readings.tas_kt); }},
    {"Mach", "", kTrimmed, 4, [](const AcmiSample& a) { return a.sample->readings.mach; }},
    {"EngineRPM", "rpm", kTrimmed, 1, [](const AcmiSample& a) { return a.sample->readings.rpm_ind; }},
    {"FuelWeight", "kg", kTrimmed, 3, [](const AcmiSample& a) { return a.sample->readings.fuel_ind_kg; }},
    {"FuelFlowWeight", "kg/h", kTrimmed, 3, [](const AcmiSample& a) { return a.sample->readings.fuel_flow_kgph; }},
};

std::string object_line(const AcmiSample& a) {
  std::string line = kAircraftId;
  line += ",T=";
  line += column_row<AcmiSample>({kTransform}, a, '|');
  for (const AcmiColumn& c : kProperties) {
    line += ',';
    line += c.name;
    line += '=';
    append_cell(line, c, a);
  }
  return line;
}

}  // namespace

std::string write_acmi(const ExportFlight& flight) {
  const LocalFrame frame = frame_of(flight.settings);
  // The reference point is the origin, in whole degrees (the format's example); longitudes and
  // latitudes are written as offsets from it.
  const GeoSample reference{std::floor(flight.settings.environment.origin_lat_deg),
                            std::floor(flight.settings.environment.origin_lon_deg), 0.0};
  std::string out = "FileType=text/acmi/tacview\nFileVersion=2.2\n";
  out += "0,ReferenceTime=" + format_utc_iso(reference_ms(flight.settings)) + "\n";
  out += "0,ReferenceLongitude=" + number_text(reference.lon_deg, 0) + "\n";
  out += "0,ReferenceLatitude=" + number_text(reference.lat_deg, 0) + "\n";
  out += "0,DataSource=gyropanel\n0,DataRecorder=gyropanel export\n";
  out += "0,Title=" + acmi_text(flight.name) + "\n";
  std::size_t next_start = 0;
  for (std::size_t i = 0; i < flight.samples.size(); ++i) {
    const ExportSample& s = flight.samples[i];
    out += frame_line(flight.settings, s.t_s);
    out += object_line({&s, geo_of(frame, flight.settings, s), reference});
    if (i == 0) out += ",Type=Air+FixedWing,Name=" + acmi_text(flight.aircraft_name);
    out += "\n";
    // Bookmarks at the frame of their own time, between the samples around them.
    while (next_start < flight.maneuver_starts.size()) {
      const ManeuverStart& m = flight.maneuver_starts[next_start];
      const bool before_next = i + 1 == flight.samples.size() || m.at.t_s < flight.samples[i + 1].t_s;
      if (!before_next) break;
      if (m.at.t_s != s.t_s) out += frame_line(flight.settings, m.at.t_s);
      out += "0,Event=Bookmark|Maneuver " + std::to_string(m.maneuver) + (m.note.empty() ? "" : ": ") +
             acmi_text(m.note) + "\n";
      ++next_start;
    }
  }
  return out;
}

}  // namespace gyropanel::interop
