// The trace's rows and the simulation behind them, shared by `trace` and `export`.
#include "gyropanel/cli/trace_rows.hpp"

#include <cstdarg>
#include <cstdio>

#include "gyropanel/model/units.hpp"

namespace gyropanel::cli {
namespace {

// printf into a std::string, whatever the length.
__attribute__((format(printf, 2, 3))) void append_format(std::string& out, const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  if (n > 0) {
    const std::size_t at = out.size();
    out.resize(at + std::size_t(n) + 1);
    std::vsnprintf(out.data() + at, std::size_t(n) + 1, format, again);
    out.resize(at + std::size_t(n));
  }
  va_end(again);
}

}  // namespace

// The columns of today's trace (the flight's state and the seed's ideal readings), then what
// the instruments show in the chosen mode, in the order the command-line contract gives;
// with --instruments ideal each appended column equals its counterpart, digits included.
const char* const kTraceColumns =
    "t_s,maneuver,x_m,y_m,z_m,v_hor_kmh,v_vert_kmh,heading_deg,compass_deg,pitch_deg,"
    "roll_deg,turn_rate_dps,slip_ball,rpm,airspeed_kt,vsi_fpm,altitude_ft,mach,oat_c,"
    "pressure_hpa,fuel_kg,"
    "ias_kt,tas_kt,altimeter_ft,kollsman_hpa,vsi_ind_fpm,compass_ind_deg,heading_ind_deg,ai_pitch_deg,"
    "ai_roll_deg,turn_ind_dps,ball_ind,oat_ind_c,rpm_ind,fuel_flow_kgph,fuel_ind_kg,failures";

std::string trace_row(const FlightState& s, const Readings& r, const RealReadings& ind) {
  double fuel_kg = 0.0;
  for (int i = 0; i < r.tank_count; ++i) fuel_kg += r.fuel_kg[std::size_t(i)];
  std::string row;
  append_format(row, "%.3f,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.3f,%.6f,%.3f,%.3f,%.6f,%.4f,%.4f,%.6f,",
                s.t_s, s.maneuver, s.position.x, s.position.y, s.position.z,
                units::mps_to_kmh(s.v_hor_mps), units::mps_to_kmh(s.v_vert_mps), s.heading_deg,
                r.compass.heading_deg, r.attitude.pitch_deg, r.attitude.roll_deg, s.turn_rate_dps,
                r.turn_slip.ball, r.rpm, r.airspeed_kt, r.vsi_fpm, r.altimeter.altitude_ft, r.mach,
                r.oat_c, r.pressure_hpa, fuel_kg);
  append_format(row, "%.6f,%.6f,%.3f,%.2f,%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.3f,%.4f,%.6f,%s", ind.ias_kt,
                ind.tas_kt, ind.altimeter_ft, ind.kollsman_hpa, ind.vsi_ind_fpm, ind.compass_ind_deg,
                ind.heading_ind_deg, ind.ai_pitch_deg, ind.ai_roll_deg, ind.turn_ind_dps, ind.ball_ind, ind.oat_ind_c,
                ind.rpm_ind, ind.fuel_flow_kgph, ind.fuel_ind_kg, ind.failure_names().c_str());
  return row;
}

std::optional<SimulatedFlight> simulate_for(const std::string& command, const std::string& flight_path,
                                            const SimulationFlags& sim, const EnvironmentFlags& environment,
                                            int& exit_status) {
  auto inputs = load_inputs(flight_path, sim.aircraft_path);
  if (!inputs) {
    exit_status = kExitBadInput;
    return std::nullopt;
  }
  std::string error;
  std::optional<FlightSettings> settings = environment.settings_for(inputs->plan.settings, error);
  if (!settings) {
    std::fprintf(stderr, "gyropanel %s: %s\n", command.c_str(), error.c_str());
    exit_status = kExitUsage;
    return std::nullopt;
  }
  const SimOptions options = sim.options();
  const long long samples = (long long)inputs->plan.maneuver_count() * options.steps_per_maneuver;
  if (samples > kMaxStoredSamples) {
    std::fprintf(stderr,
                 "gyropanel %s: %d maneuvers x %d steps = %lld samples is more than the %lld %s "
                 "%s keeps in memory; use fewer --steps\n",
                 command.c_str(), inputs->plan.maneuver_count(), options.steps_per_maneuver, samples,
                 kMaxStoredSamples, command == "export" ? "an" : "a", command.c_str());
    exit_status = kExitUsage;
    return std::nullopt;
  }
  SimulatedFlight flight;
  flight.settings = *settings;
  flight.trajectory = std::make_shared<const Trajectory>(std::move(inputs->plan), std::move(inputs->profile), options);
  flight.instruments = std::make_unique<RealInstruments>(flight.trajectory, flight.settings.environment,
                                                         flight.trajectory->profile().instrument_params, environment.mode());
  if (flight.instruments->fell_back_to_ideal())
    std::fprintf(stderr, "gyropanel %s: warning: the flight lasts more than %.0f hours, the longest the real "
                 "instruments are run for; the instrument columns are the ideal ones\n", command.c_str(),
                 kMaxRealInstrumentsFlightS / 3600.0);
  return flight;
}

}  // namespace gyropanel::cli
