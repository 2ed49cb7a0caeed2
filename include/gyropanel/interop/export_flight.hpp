#pragma once
// A computed flight as the exporters see it: plain samples in the local frame (x north, y east,
// z up from the field) with the instruments' readings, the maneuver starts, and
// the settings that place it on the Earth and in time. Built by `gyropanel export` (and the
// window's File -> Export); each format's writer is a pure function of it (docs/interop.md).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/interop/local_frame.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/instrument_readings.hpp"
#include "gyropanel/model/vec3.hpp"

namespace gyropanel::interop {

struct ExportSample {
  double t_s = 0.0;  // flight time from the start
  int maneuver = 0;
  Vec3 position_m;                // x north, y east, z up above the field
  double heading_true_deg = 0.0;  // clockwise from true north, not wrapped
  double roll_deg = 0.0;          // + right wing down
  double pitch_deg = 0.0;         // + nose up
  RealReadings readings;          // what the instruments show, in the chosen mode
};

// Where maneuver `maneuver` (1-based, as in the table) begins, with the table's note.
struct ManeuverStart {
  int maneuver = 1;
  std::string note;
  ExportSample at;
};

struct ExportFlight {
  std::string name;           // the flight's name (its file name)
  std::string aircraft_name;  // the aircraft profile's name
  FlightSettings settings;    // origin, field elevation, start time, the day
  std::vector<ExportSample> samples;
  std::vector<ManeuverStart> maneuver_starts;
};

// A sample on the ellipsoid: WGS84 latitude and longitude, and the height written by every
// format, metres above mean sea level (field elevation + z).
struct GeoSample {
  double lat_deg = 0.0, lon_deg = 0.0, altitude_msl_m = 0.0;
};
GeoSample geo_of(const LocalFrame& frame, const FlightSettings& settings, const ExportSample& sample);
LocalFrame frame_of(const FlightSettings& settings);

// The UTC time of a flight time, in milliseconds since 1970 (rounded to the millisecond).
std::int64_t utc_ms_of(const FlightSettings& settings, double t_s);
// "2026-05-01T09:30:00Z", or with ".250" when the time is not on a whole second.
std::string utc_text_of(const FlightSettings& settings, double t_s);

// Text for XML character data and attribute values: & < > " ' escaped, and the control
// characters XML 1.0 forbids replaced by spaces.
std::string xml_escape(std::string_view text);

// The formats, each a pure function of the flight (docs/interop.md has what each writes).
std::string write_gpx(const ExportFlight& flight);
std::string write_kml(const ExportFlight& flight);
// One B record per sample whose UTC time is a whole second (later duplicates of a second are
// left out): build the samples at whole UTC seconds (igc_sample_times).
std::string write_igc(const ExportFlight& flight);
std::string write_acmi(const ExportFlight& flight);

// The flight times of the samples: 0, every_s, 2 every_s, ... (multiplied, not accumulated),
// and the end when it is not on that grid.
std::vector<double> grid_sample_times(double duration_s, double every_s);
// The flight times that fall on whole UTC seconds, from the first at or after the start to
// the last at or before the end: what an IGC logger records once a second.
std::vector<double> igc_sample_times(const FlightSettings& settings, double duration_s);

}  // namespace gyropanel::interop
