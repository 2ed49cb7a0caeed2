// The trace's rows and the simulation behind them, shared by `trace` and `export`.
#include "gyropanel/cli/trace_rows.hpp"

#include <cstdio>

#include "gyropanel/cli/lesson_inputs.hpp"
#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::cli {
namespace {

using interop::ColumnFormat;
constexpr ColumnFormat kFixed = ColumnFormat::Fixed;
using S = TraceSample;

// The columns of today's trace (the flight's state and the seed's ideal readings), then what
// the instruments show in the chosen mode, in the order the command-line contract gives;
// with --instruments ideal each appended column equals its counterpart, digits included.
constexpr TraceColumn kTraceColumns[] = {
    {"t_s", "s", kFixed, 3, [](const S& s) { return s.state.t_s; }},
    {"maneuver", "", ColumnFormat::Integer, 0, [](const S& s) { return double(s.state.maneuver); }},
    {"x_m", "m", kFixed, 6, [](const S& s) { return s.state.position.x; }},
    {"y_m", "m", kFixed, 6, [](const S& s) { return s.state.position.y; }},
    {"z_m", "m", kFixed, 6, [](const S& s) { return s.state.position.z; }},
    {"v_hor_kmh", "km/h", kFixed, 6, [](const S& s) { return units::mps_to_kmh(s.state.v_hor_mps); }},
    {"v_vert_kmh", "km/h", kFixed, 6, [](const S& s) { return units::mps_to_kmh(s.state.v_vert_mps); }},
    {"heading_deg", "deg", kFixed, 6, [](const S& s) { return wrap_360(s.state.heading_deg); }},
    {"compass_deg", "deg", kFixed, 6, [](const S& s) { return s.ideal.compass_ind_deg; }},
    {"pitch_deg", "deg", kFixed, 6, [](const S& s) { return s.ideal.ai_pitch_deg; }},
    {"roll_deg", "deg", kFixed, 6, [](const S& s) { return s.ideal.ai_roll_deg; }},
    {"turn_rate_dps", "deg/s", kFixed, 6, [](const S& s) { return s.state.turn_rate_dps; }},
    {"slip_ball", "", kFixed, 6, [](const S& s) { return s.ideal.ball_ind; }},
    {"rpm", "rpm", kFixed, 3, [](const S& s) { return s.ideal.rpm_ind; }},
    {"airspeed_kt", "kt", kFixed, 6, [](const S& s) { return s.ideal.ias_kt; }},
    {"vsi_fpm", "ft/min", kFixed, 3, [](const S& s) { return s.ideal.vsi_ind_fpm; }},
    {"altitude_ft", "ft", kFixed, 3, [](const S& s) { return s.ideal.altimeter_ft; }},
    {"mach", "", kFixed, 6, [](const S& s) { return s.ideal.mach; }},
    {"oat_c", "degC", kFixed, 4, [](const S& s) { return s.ideal.oat_ind_c; }},
    {"pressure_hpa", "hPa", kFixed, 4, [](const S& s) { return s.ideal.static_pressure_hpa; }},
    {"fuel_kg", "kg", kFixed, 6, [](const S& s) { return s.ideal.fuel_ind_kg; }},
    {"ias_kt", "kt", kFixed, 6, [](const S& s) { return s.shown.ias_kt; }},
    {"tas_kt", "kt", kFixed, 6, [](const S& s) { return s.shown.tas_kt; }},
    {"altimeter_ft", "ft", kFixed, 3, [](const S& s) { return s.shown.altimeter_ft; }},
    {"kollsman_hpa", "hPa", kFixed, 2, [](const S& s) { return s.shown.kollsman_hpa; }},
    {"vsi_ind_fpm", "ft/min", kFixed, 3, [](const S& s) { return s.shown.vsi_ind_fpm; }},
    {"compass_ind_deg", "deg", kFixed, 6, [](const S& s) { return s.shown.compass_ind_deg; }},
    {"heading_ind_deg", "deg", kFixed, 6, [](const S& s) { return s.shown.heading_ind_deg; }},
    {"ai_pitch_deg", "deg", kFixed, 6, [](const S& s) { return s.shown.ai_pitch_deg; }},
    {"ai_roll_deg", "deg", kFixed, 6, [](const S& s) { return s.shown.ai_roll_deg; }},
    {"turn_ind_dps", "deg/s", kFixed, 6, [](const S& s) { return s.shown.turn_ind_dps; }},
    {"ball_ind", "", kFixed, 6, [](const S& s) { return s.shown.ball_ind; }},
    {"oat_ind_c", "degC", kFixed, 4, [](const S& s) { return s.shown.oat_ind_c; }},
    {"rpm_ind", "rpm", kFixed, 3, [](const S& s) { return s.shown.rpm_ind; }},
    {"fuel_flow_kgph", "kg/h", kFixed, 4, [](const S& s) { return s.shown.fuel_flow_kgph; }},
    {"fuel_ind_kg", "kg", kFixed, 6, [](const S& s) { return s.shown.fuel_ind_kg; }},
    {"failures", "", ColumnFormat::Text, 0, nullptr, [](const S& s) { return s.shown.failure_names(); }},
    // The ground's velocity and the wind at the aircraft (the rows are the air's).
    {"gs_kt", "kt", kFixed, 6, [](const S& s) { return units::mps_to_kt(s.state.ground_speed_mps()); }},
    {"track_deg", "deg", kFixed, 6, [](const S& s) { return s.state.track_deg(); }},
    {"drift_deg", "deg", kFixed, 6, [](const S& s) { return wrap_180(s.state.track_deg() - s.state.heading_deg); }},
    {"wind_from_deg", "deg", kFixed, 6, [](const S& s) { return wind_from_deg(s.state.wind); }},
    {"wind_kt", "kt", kFixed, 6, [](const S& s) { return wind_speed_kt(s.state.wind); }},
    // The turbulence's gusts (MIL-F-8785C Dryden), 0 without turbulence.
    {"gust_u_mps", "m/s", kFixed, 6, [](const S& s) { return s.gust.u_mps; }},
    {"gust_v_mps", "m/s", kFixed, 6, [](const S& s) { return s.gust.v_mps; }},
    {"gust_w_mps", "m/s", kFixed, 6, [](const S& s) { return s.gust.w_mps; }},
};

constexpr TraceColumn kGeoColumns[] = {
    {"latitude_deg", "deg", kFixed, 8, [](const S& s) { return s.geo.lat_deg; }},
    {"longitude_deg", "deg", kFixed, 8, [](const S& s) { return s.geo.lon_deg; }},
    {"altitude_msl_m", "m", kFixed, 3, [](const S& s) { return s.geo.altitude_msl_m; }},
};

}  // namespace

std::span<const TraceColumn> trace_columns() { return kTraceColumns; }
std::span<const TraceColumn> geo_columns() { return kGeoColumns; }

std::string trace_header() { return interop::column_header<TraceSample>({trace_columns()}); }
std::string trace_row(const TraceSample& sample) { return interop::column_row<TraceSample>({trace_columns()}, sample); }

TraceSample trace_sample(const SimulatedFlight& flight, double t_s) {
  TraceSample s;
  s.state = flight.trajectory->state_at(t_s);
  const RealInstruments& instruments = *flight.instruments;
  s.ideal = ideal_readings(*flight.trajectory, instruments.environment(), t_s);
  // In ideal mode the instruments read exactly these (ideal_readings): not computed twice.
  s.shown = instruments.mode() == InstrumentMode::Ideal ? s.ideal : flight.instruments->readings_at(t_s);
  s.gust = flight.gusts.at(t_s);
  return s;
}

std::optional<SimulatedFlight> simulate_for(const std::string& command, const std::string& flight_path,
                                            const SimulationFlags& sim, const EnvironmentFlags& environment,
                                            int& exit_status) {
  std::optional<FlightInputs> read = load_flight_or_lesson(flight_path, sim.aircraft_path);
  if (!read) {
    exit_status = kExitBadInput;
    return std::nullopt;
  }
  const InstrumentMode mode = instrument_mode_for(environment.mode(), *read);
  LoadedInputs* inputs = &read->inputs;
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
                 command.c_str(), inputs->plan.maneuver_count(), options.steps_per_maneuver, samples, kMaxStoredSamples,
                 command == "export" ? "an" : "a", command.c_str());
    exit_status = kExitUsage;
    return std::nullopt;
  }
  inputs->plan.settings.environment.wind = settings->environment.wind;  // the path flies in the wind given
  SimulatedFlight flight;
  flight.settings = *settings;
  flight.trajectory = std::make_shared<const Trajectory>(std::move(inputs->plan), std::move(inputs->profile), options);
  flight.instruments = std::make_unique<RealInstruments>(flight.trajectory, flight.settings.environment,
                                                         flight.trajectory->profile().instrument_params, mode);
  const FlightEnvironment& env = flight.settings.environment;
  flight.gusts = GustSeries(*flight.trajectory, parse_turbulence_level(env.turbulence).value_or(TurbulenceLevel::None),
                            std::uint64_t(env.turbulence_seed), flight.trajectory->profile().instrument_params.step_s);
  if (flight.instruments->fell_back_to_ideal())
    std::fprintf(stderr,
                 "gyropanel %s: warning: the flight lasts more than %.0f hours, the longest the real "
                 "instruments are run for; the instrument columns are the ideal ones\n",
                 command.c_str(), kMaxRealInstrumentsFlightS / 3600.0);
  return flight;
}

}  // namespace gyropanel::cli
