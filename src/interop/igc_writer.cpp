// IGC (FAI/IGC, Technical Specification for IGC-approved GNSS flight recorders, Appendix A):
// the A record, the H records of the flight and a B record per whole UTC second with the fix,
// the pressure altitude and the GNSS altitude. Not a signed file of an approved recorder.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyropanel/interop/export_flight.hpp"
#include "gyropanel/model/real_air_data.hpp"

namespace gyropanel::interop {
namespace {

// DDMMmmmN / DDDMMmmmE: degrees, minutes and thousandths of a minute (about 1.9 m).
std::string igc_angle(double deg, int degree_digits, char positive, char negative) {
  const long long thousandths = std::llround(std::fabs(deg) * 60000.0);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*lld%05lld%c", degree_digits, thousandths / 60000, thousandths % 60000,
                deg < 0 ? negative : positive);
  return buf;
}

// Five characters, metres; negative values as "-0012" (the specification's form).
std::string igc_altitude(double altitude_m) {
  const long long m = std::clamp(std::llround(altitude_m), -9999LL, 99999LL);
  char buf[24];  // room for any long long, though m has at most five digits
  if (m < 0)
    std::snprintf(buf, sizeof buf, "-%04lld", -m);
  else
    std::snprintf(buf, sizeof buf, "%05lld", m);
  return buf;
}

// What a logger's barometric sensor gives: the ambient pressure of the day at the aircraft,
// turned into ISA pressure altitude (1013.25 hPa datum).
double pressure_altitude_m(const air::DayAtmosphere& day, double altitude_msl_m) {
  return air::standard_pressure_altitude_m(day.at_geometric(altitude_msl_m).pressure_pa);
}

// "2026-05-01T09:30:00Z" -> the parts IGC writes.
std::string ddmmyy(const std::string& iso) { return iso.substr(8, 2) + iso.substr(5, 2) + iso.substr(2, 2); }
std::string hhmmss(const std::string& iso) { return iso.substr(11, 2) + iso.substr(14, 2) + iso.substr(17, 2); }

// H record values are free text up to the line's end: no line breaks inside them.
std::string one_line(std::string text) {
  std::replace_if(
      text.begin(), text.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return text;
}

std::string header(const ExportFlight& flight, std::int64_t first_fix_ms) {
  const std::string date = ddmmyy(format_utc_iso(first_fix_ms));
  std::string out = "AXXXGYP gyropanel export, simulated flight, not an IGC-approved flight recorder\r\n";
  out += "HFDTEDATE:" + date + ",01\r\n";
  out += "HFPLTPILOTINCHARGE:unknown\r\n";
  out += "HFGTYGLIDERTYPE:" + one_line(flight.aircraft_name) + "\r\n";
  out += "HFGIDGLIDERID:\r\n";
  out += "HFDTMGPSDATUM:WGS84\r\n";
  out += "HFFTYFRTYPE:gyropanel,export\r\n";
  out += "HFALGALTGPS:GEO\r\n";       // GNSS altitude above mean sea level (the geoid)
  out += "HFALPALTPRESSURE:ISA\r\n";  // pressure altitude of the ISA, 1013.25 hPa
  out += "LXXXflight " + one_line(flight.name) + "\r\n";
  return out;
}

}  // namespace

std::string write_igc(const ExportFlight& flight) {
  const LocalFrame frame = frame_of(flight.settings);
  const air::DayAtmosphere day(flight.settings.environment.qnh_hpa, flight.settings.environment.isa_dev_c);
  std::string records;
  std::int64_t first_fix_ms = flight.settings.start_or_default_unix_ms(), last_second = INT64_MIN;
  for (const ExportSample& s : flight.samples) {
    const std::int64_t ms = utc_ms_of(flight.settings, s.t_s);
    if (ms % 1000 != 0 || ms / 1000 == last_second) continue;  // whole seconds, once each
    if (last_second == INT64_MIN) first_fix_ms = ms;
    last_second = ms / 1000;
    const GeoSample g = geo_of(frame, flight.settings, s);
    records += 'B';
    records += hhmmss(format_utc_iso(ms)) + igc_angle(g.lat_deg, 2, 'N', 'S') + igc_angle(g.lon_deg, 3, 'E', 'W') +
               "A" + igc_altitude(pressure_altitude_m(day, g.altitude_msl_m)) + igc_altitude(g.altitude_msl_m) + "\r\n";
  }
  return header(flight, first_fix_ms) + records;
}

}  // namespace gyropanel::interop
