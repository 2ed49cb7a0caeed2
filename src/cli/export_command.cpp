// gyropanel export: the flight as GPX, KML, IGC, Tacview ACMI or CSV with positions, written
// atomically (the document layer's save: a temporary file synced and renamed over FILE).

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/trace_rows.hpp"
#include "gyropanel/document/atomic_file.hpp"
#include "gyropanel/interop/export_build.hpp"

namespace gyropanel::cli {
namespace {

struct ExportArgs {
  std::string flight;
  std::string format;
  std::string out;
  double every_s = 1.0;
  std::string start;
  SimulationFlags sim;
  EnvironmentFlags environment;
};

std::string csv_text(const SimulatedFlight& flight, const std::vector<double>& times) {
  const interop::LocalFrame frame = interop::frame_of(flight.settings);
  const auto tables = {trace_columns(), geo_columns()};
  std::string out = interop::column_header<TraceSample>(tables) + "\n";
  for (const double t_s : times) {
    TraceSample s = trace_sample(flight, t_s);
    s.geo = interop::geo_of(frame, flight.settings, interop::export_sample(s.state, s.shown));
    out += interop::column_row<TraceSample>(tables, s) + "\n";
  }
  return out;
}

std::string export_text(const std::string& format, const SimulatedFlight& flight, const std::vector<double>& times) {
  const Trajectory& t = *flight.trajectory;
  if (format == "csv") return csv_text(flight, times);
  return *interop::export_text(format, interop::build_export_flight(t, *flight.instruments, flight.settings, times));
}

// Times are written to the millisecond, so an interval must be a whole number of them.
bool whole_milliseconds(double seconds) {
  const double ms = seconds * 1000.0;
  return std::fabs(ms - std::round(ms)) <= 1e-6 * std::max(1.0, ms);
}

int run_export(const ExportArgs& a) {
  // A name that says another format than --format would hold text its readers refuse.
  const std::string format_of_name = interop::export_format_of_path(a.out);
  if (!format_of_name.empty() && format_of_name != a.format) {
    std::fprintf(stderr,
                 "gyropanel export: --format %s does not match --out %s (a .%s name); give --format %s, or a name "
                 "ending in .%s; nothing was written\n",
                 a.format.c_str(), a.out.c_str(), format_of_name.c_str(), format_of_name.c_str(), a.format.c_str());
    return kExitUsage;
  }
  if (!whole_milliseconds(a.every_s)) {
    std::fprintf(stderr, "gyropanel export: --every %g is not a whole number of milliseconds\n", a.every_s);
    return kExitUsage;
  }
  std::optional<std::int64_t> start_ms;
  if (!a.start.empty() && !(start_ms = parse_utc_iso(a.start))) {
    std::fprintf(stderr, "gyropanel export: --start '%s' is not a UTC time YYYY-MM-DDTHH:MM:SSZ\n", a.start.c_str());
    return kExitUsage;
  }
  int status = kExitOk;
  std::optional<SimulatedFlight> flight = simulate_for("export", a.flight, a.sim, a.environment, status);
  if (!flight) return status;
  if (start_ms) flight->settings.start_time_unix_ms = start_ms;
  const double duration_s = flight->trajectory->duration_s();
  const long long rows = (long long)std::floor(duration_s / (a.format == "igc" ? 1.0 : a.every_s) + 1e-9);
  if (rows > kMaxTraceRows) {
    std::fprintf(stderr, "gyropanel export: --every %g gives %lld samples; use a larger interval\n", a.every_s, rows);
    return kExitUsage;
  }
  const std::vector<double> times = interop::export_sample_times(a.format, flight->settings, duration_s, a.every_s);
  // The document layer's save: a temporary file synced and renamed over FILE, the folder synced.
  const SaveResult saved = save_file_atomically(a.out, export_text(a.format, *flight, times), {.keep_backup = false});
  if (!saved.ok) {
    std::fprintf(stderr, "gyropanel export: cannot write %s: %s; nothing was written (an existing file is unchanged)\n",
                 a.out.c_str(), std::strerror(saved.error_number));
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

CommandRegistrar export_command() {
  return {"export", "The flight as GPX, KML, IGC, Tacview ACMI or CSV with positions", [](CommandBuilder& cmd) {
            auto args = std::make_shared<ExportArgs>();
            cmd.option("FLIGHT", args->flight, "Maneuver table (CSV), or a lesson (TOML) to fly its flight").required();
            cmd.option("--format", args->format,
                       "kml, gpx, igc, acmi (Tacview ACMI 2.2 text) or csv (the trace's columns plus latitude_deg, "
                       "longitude_deg, altitude_msl_m)")
                .one_of({"kml", "gpx", "igc", "acmi", "csv"})
                .required();
            cmd.option("--out", args->out,
                       "The file to write (replaced atomically); a name ending in .kml, .gpx, .igc, .acmi or .csv must "
                       "be of --format")
                .required();
            cmd.option("--every", args->every_s,
                       "Seconds between samples, a whole number of milliseconds (plus one at the end); IGC has a "
                       "B record once per second whatever it is")
                .positive()
                .show_default();
            cmd.option("--start", args->start,
                       "YYYY-MM-DDTHH:MM:SSZ: the UTC start time (default: the table's start_time_utc setting, else "
                       "2000-01-01T00:00:00Z)");
            args->sim.add_to(cmd);
            args->environment.add_to(cmd);
            cmd.on_run([args]() -> int { return run_export(*args); });
          }};
}

}  // namespace gyropanel::cli
