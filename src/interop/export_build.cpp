#include "gyropanel/interop/export_build.hpp"

#include <cctype>
#include <filesystem>

namespace gyropanel::interop {

ExportSample export_sample(const FlightState& s, const RealReadings& r) {
  ExportSample e;
  e.t_s = s.t_s;
  e.maneuver = s.maneuver;
  e.position_m = s.position;
  e.heading_true_deg = s.heading_deg;
  e.roll_deg = s.roll_deg;
  e.pitch_deg = s.pitch_deg;
  e.readings = r;
  return e;
}

std::vector<ManeuverStart> maneuver_starts(const Trajectory& t, RealInstruments& instruments) {
  std::vector<ManeuverStart> starts;
  const std::vector<Maneuver>& maneuvers = t.plan().maneuvers;
  double start_s = 0.0;
  for (std::size_t n = 1; n < maneuvers.size(); ++n) {
    ManeuverStart m;
    m.maneuver = int(n);
    m.note = maneuvers[n].note;
    m.at = export_sample(t.state_at(start_s), instruments.readings_at(start_s));
    m.at.maneuver = int(n);  // at the boundary the state may still name the one before
    starts.push_back(std::move(m));
    start_s += maneuvers[n].duration_s;
  }
  return starts;
}

ExportFlight build_export_flight(const Trajectory& t, RealInstruments& instruments, const FlightSettings& settings,
                                 const std::vector<double>& times) {
  ExportFlight e;
  e.name = std::filesystem::path(t.plan().name).filename().string();  // "flight1.csv", as the window titles it
  e.aircraft_name = t.profile().name;
  e.settings = settings;
  e.samples.reserve(times.size());
  for (const double t_s : times) e.samples.push_back(export_sample(t.state_at(t_s), instruments.readings_at(t_s)));
  e.maneuver_starts = maneuver_starts(t, instruments);
  return e;
}

std::vector<double> export_sample_times(std::string_view format, const FlightSettings& settings, double duration_s,
                                        double every_s) {
  return format == "igc" ? igc_sample_times(settings, duration_s) : grid_sample_times(duration_s, every_s);
}

std::optional<std::string> export_text(std::string_view format, const ExportFlight& flight) {
  if (format == "gpx") return write_gpx(flight);
  if (format == "kml") return write_kml(flight);
  if (format == "igc") return write_igc(flight);
  if (format == "acmi") return write_acmi(flight);
  return std::nullopt;
}

std::string export_format_of_path(std::string_view path) {
  std::string ext = std::filesystem::path(std::string(path)).extension().string();
  if (ext.empty()) return "";
  ext.erase(0, 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  for (const char* f : {"kml", "gpx", "igc", "acmi", "csv"})
    if (ext == f) return ext;
  return "";
}

}  // namespace gyropanel::interop
