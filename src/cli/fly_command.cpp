// gyropanel fly: a control schedule flown by the point-mass aircraft (model/point_mass.hpp)
// from a level start or from a moment of a table's replay, recorded as a maneuver table with
// the import's fit (interop/flown_table.hpp), written atomically; docs/flying.md.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/fly_trace.hpp"
#include "gyropanel/cli/output.hpp"
#include "gyropanel/document/atomic_file.hpp"
#include "gyropanel/interop/flown_table.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::cli {
namespace {

namespace fs = std::filesystem;
using interop::FitTolerance;

struct FlyArgs {
  std::string controls, out, from, at, aircraft, trace, tolerance;
};

// The height above the field a flight without --from starts at.
constexpr double kDefaultStartHeightM = 1000.0;

// "H" or "H,V" in metres, both > 0; H alone scales V with it (5,3).
std::optional<FitTolerance> parse_fly_tolerance(const std::string& text) {
  FitTolerance t = interop::kFlownTolerance;
  if (text.empty()) return t;
  char* end = nullptr;
  const double h = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !(h > 0) || !std::isfinite(h)) return std::nullopt;
  double v = t.vertical_m / t.horizontal_m * h;
  if (*end == ',') {
    const char* v_text = end + 1;
    v = std::strtod(v_text, &end);
    if (end == v_text || !(v > 0) || !std::isfinite(v)) return std::nullopt;
  }
  if (*end != '\0') return std::nullopt;
  return FitTolerance{h, v};
}

// Where and how the flight starts, in the frame and with the settings of the flight it is in.
struct FlyStart {
  AircraftProfile profile;
  FlightSettings settings;
  PointMassState state;
  double offset_s = 0.0;  // the flight time it starts at
};

// The start from the table's replay at `at_s` (the seed's scheme, as the cockpit replays it).
std::optional<FlyStart> start_from_table(const FlyArgs& a, double at_s, double throttle, int& status) {
  std::optional<LoadedInputs> in = load_inputs(a.from, a.aircraft);
  status = kExitBadInput;
  if (!in) return std::nullopt;
  FlyStart start{in->profile, in->plan.settings, {}, at_s};
  const Trajectory trajectory(std::move(in->plan), in->profile, SimOptions{});
  if (!(at_s >= 0.0 && at_s <= trajectory.duration_s())) {
    std::fprintf(stderr, "gyropanel fly: --at %s is beyond the flight (0 to %s)\n", a.at.c_str(),
                 lesson::flight_time_text(trajectory.duration_s()).c_str());
    status = kExitUsage;
    return std::nullopt;
  }
  const FlightState f = trajectory.state_at(at_s);
  const PointMassAircraft aircraft = point_mass_aircraft(start.profile);
  start.state = point_mass_state(aircraft, f.position, f.tas_mps, std::atan2(f.v_vert_mps, f.v_hor_mps),
                                 units::deg_to_rad(f.heading_deg), units::deg_to_rad(f.roll_deg), throttle,
                                 start.settings.environment.field_elevation_m);
  if (!a.aircraft.empty()) start.settings.aircraft = a.aircraft;
  return start;
}

// Level at 1 000 m above the field at the profile's cruise speed, heading 000, trimmed.
std::optional<FlyStart> start_level(const FlyArgs& a) {
  std::optional<AircraftProfile> profile = load_aircraft(a.aircraft, nullptr, "");
  if (!profile) return std::nullopt;
  FlyStart start{*profile, FlightSettings{}, {}, 0.0};
  start.settings.aircraft = a.aircraft;
  start.state = point_mass_trim(point_mass_aircraft(*profile), Vec3{0.0, 0.0, kDefaultStartHeightM},
                                units::kmh_to_mps(profile->cruise_speed_kmh), 0.0, 0.0);
  return start;
}

// The table's `#! aircraft`: a bundled name as it is (none for the trainer), a profile file
// relative to the table's folder.
std::string aircraft_setting(const std::string& aircraft, const std::string& named_from, const std::string& out) {
  if (aircraft.empty() || aircraft == kDefaultAircraftName) return {};
  if (bundled_aircraft_profile(aircraft)) return aircraft;
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(fs::absolute(fs::path(named_from).parent_path() / aircraft, ec), ec);
  const fs::path table_dir = fs::weakly_canonical(fs::absolute(out, ec), ec).parent_path();
  const fs::path rel = file.lexically_relative(table_dir);
  return rel.empty() ? file.generic_string() : rel.generic_string();
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return !a.empty() && !b.empty() && fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

std::optional<int> check_paths(const FlyArgs& a) {
  for (const std::string* input : {&a.controls, &a.from})
    if (same_file(a.out, *input) || same_file(a.trace, *input)) {
      std::fprintf(stderr, "gyropanel fly: %s is an input; --out and --trace must name other files\n", input->c_str());
      return kExitUsage;
    }
  if (!a.trace.empty() && fs::absolute(a.trace).lexically_normal() == fs::absolute(a.out).lexically_normal()) {
    std::fprintf(stderr, "gyropanel fly: --out and --trace name the same file\n");
    return kExitUsage;
  }
  if (a.from.empty() != a.at.empty()) {
    std::fprintf(stderr, "gyropanel fly: --from FLIGHT.csv and --at T go together\n");
    return kExitUsage;
  }
  return std::nullopt;
}

bool write_file(const std::string& path, const std::string& text, const char* what) {
  const SaveResult saved = save_file_atomically(path, text, {.keep_backup = false});
  if (!saved.ok)
    std::fprintf(stderr, "%s: error: cannot write the %s: %s\n", path.c_str(), what, std::strerror(saved.error_number));
  return saved.ok;
}

void print_report(const FlyArgs& a, const FlownPath& path, const interop::FlownTable& t, const FitTolerance& tol) {
  const interop::FitDeviation& d = t.deviation;
  std::printf("%s: %d maneuvers written, %s of flight\n", a.out.c_str(), t.plan.maneuver_count(),
              clock_text(t.plan.total_duration_s()).c_str());
  std::printf(
      "deviation from the %zu flown samples (every 0.1 s): horizontal max %.2f m, RMS %.2f m; vertical max %.2f m, "
      "RMS %.2f m; tolerance %g m and %g m\n",
      t.fixes.size(), d.max_horizontal_m, d.rms_horizontal_m, d.max_vertical_m, d.rms_vertical_m, tol.horizontal_m,
      tol.vertical_m);
  if (path.stalled_samples > 0)
    std::printf("stalled for %.1f s of the flight\n", double(path.stalled_samples) * kFlownSampleS);
  if (d.fixes_outside > 0)
    std::fprintf(stderr, "%s: warning: %d samples are beyond the tolerance\n", a.out.c_str(), d.fixes_outside);
}

int run_fly(const FlyArgs& a) {
  const std::optional<FitTolerance> tolerance = parse_fly_tolerance(a.tolerance);
  if (!tolerance) {
    std::fprintf(stderr, "gyropanel fly: --tolerance must be H or H,V in metres (both > 0), got \"%s\"\n",
                 a.tolerance.c_str());
    return kExitUsage;
  }
  if (const std::optional<int> bad = check_paths(a)) return *bad;
  const std::optional<double> at_s = a.at.empty() ? std::optional<double>(0.0) : lesson::parse_flight_time(a.at);
  if (!at_s) {
    std::fprintf(stderr, "gyropanel fly: --at '%s' is not a time: use SECONDS (90, 12.5) or MM:SS (1:30)\n",
                 a.at.c_str());
    return kExitUsage;
  }
  const ControlReadResult controls = read_control_schedule_file(a.controls);
  print_diagnostics(controls.diagnostics);
  if (!controls.ok) return kExitBadInput;
  int status = kExitBadInput;
  const double throttle = controls.schedule.rows.front().controls.throttle;
  const std::optional<FlyStart> start = a.from.empty() ? start_level(a) : start_from_table(a, *at_s, throttle, status);
  if (!start) return status;
  FlightSettings settings = start->settings;
  settings.aircraft = aircraft_setting(settings.aircraft, a.aircraft.empty() ? a.from : "", a.out);
  const FlownPath path = fly_schedule(point_mass_aircraft(start->profile), start->state, controls.schedule,
                                      settings.environment.field_elevation_m);
  const std::string comment = "Flown by gyropanel fly from " + fs::path(a.controls).filename().string() + ".";
  const interop::FlownTable table =
      interop::record_flown_table(path, settings, start->offset_s, *tolerance, a.out, comment);
  if (!table.ok) {
    print_diagnostics(table.diagnostics);
    std::fprintf(stderr, "gyropanel fly: internal error: the recorded table does not read back\n");
    return kExitBadInput;
  }
  if (!a.trace.empty() && !write_file(a.trace, fly_trace_text(path), "flown path")) return kExitBadInput;
  if (!write_file(a.out, table.table_text, "table")) return kExitBadInput;
  print_report(a, path, table, *tolerance);
  return kExitOk;
}

}  // namespace

CommandRegistrar fly_command() {
  return {"fly", "Fly a control schedule (aileron, elevator, throttle) and record it as a maneuver table",
          [](CommandBuilder& cmd) {
            auto a = std::make_shared<FlyArgs>();
            cmd.option("--controls", a->controls,
                       "CSV t_s,aileron,elevator,throttle (-1..1, -1..1, 0..1; aileron +1 rolls right, elevator +1 "
                       "is nose down), each row held until the next; the flight ends at the last row")
                .required();
            cmd.option("--out", a->out, "The maneuver table to write (CSV); replaced only when the flight succeeds")
                .required();
            cmd.option("--from", a->from,
                       "Start from this table's replay at --at (default: level at 1000 m above "
                       "the field, the profile's cruise speed, heading 000, trimmed)");
            cmd.option("--at", a->at, "With --from: the flight time to start at, SECONDS or MM:SS");
            cmd.option("--aircraft", a->aircraft,
                       "trainer, glider, fast-trainer or a profile file (default: --from's '#! aircraft', else "
                       "trainer)")
                .aircraft_name_or_file();
            cmd.option("--trace", a->trace,
                       "Also write the flown path every 0.1 s: t_s,x_m,y_m,z_m,tas_kt,heading_deg,bank_deg,"
                       "pitch_deg,vs_fpm,throttle");
            cmd.option("--tolerance", a->tolerance,
                       "H[,V]: how far the table's path may pass from the flown path, metres (default 5,3; H alone "
                       "scales V with it)");
            cmd.on_run([a]() -> int { return run_fly(*a); });
          }};
}

}  // namespace gyropanel::cli
