// What every exporter shares: the flight's samples on the ellipsoid and in UTC, the sample
// times, and the text helpers.
#include "gyropanel/interop/export_flight.hpp"

#include <algorithm>
#include <cmath>

namespace gyropanel::interop {

LocalFrame frame_of(const FlightSettings& settings) {
  return LocalFrame(settings.environment.origin_lat_deg, settings.environment.origin_lon_deg);
}

GeoSample geo_of(const LocalFrame& frame, const FlightSettings& settings, const ExportSample& sample) {
  const GeoPoint p = frame.to_geo(sample.position_m.x, sample.position_m.y);
  return {p.lat_deg, p.lon_deg, settings.environment.field_elevation_m + sample.position_m.z};
}

std::int64_t utc_ms_of(const FlightSettings& settings, double t_s) {
  return settings.start_or_default_unix_ms() + std::int64_t(std::llround(t_s * 1000.0));
}

std::string utc_text_of(const FlightSettings& settings, double t_s) { return format_utc_iso(utc_ms_of(settings, t_s)); }

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 allows no control characters but tab, line feed and carriage return.
        out += (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') ? ' ' : c;
    }
  }
  return out;
}

std::vector<double> grid_sample_times(double duration_s, double every_s) {
  std::vector<double> times;
  const long long steps = (long long)std::floor(duration_s / every_s + 1e-9);
  for (long long i = 0; i <= steps; ++i)  // multiply, never accumulate; 3 x 0.1 > 0.3 is the end
    times.push_back(std::min(double(i) * every_s, duration_s));
  if (times.back() < duration_s - 1e-9) times.push_back(duration_s);
  return times;
}

std::vector<double> igc_sample_times(const FlightSettings& settings, double duration_s) {
  // The first whole UTC second at or after the start, as an offset in milliseconds.
  const std::int64_t start_ms = settings.start_or_default_unix_ms();
  const std::int64_t into_second_ms = ((start_ms % 1000) + 1000) % 1000;
  const std::int64_t first_ms = into_second_ms == 0 ? 0 : 1000 - into_second_ms;
  std::vector<double> times;
  for (std::int64_t ms = first_ms; double(ms) <= duration_s * 1000.0 + 1e-6; ms += 1000)
    times.push_back(double(ms) / 1000.0);
  return times;
}

}  // namespace gyropanel::interop
