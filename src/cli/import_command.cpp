// gyropanel import: a recorded track (GPX, IGC, KML, Tacview ACMI, CSV) fitted to a maneuver
// table, written atomically (the document layer's save), with what was read, dropped and
// fitted said on stdout. docs/interop.md describes the fit.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/output.hpp"
#include "gyropanel/document/atomic_file.hpp"
#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_import.hpp"
#include "gyropanel/model/aircraft_profile.hpp"

namespace gyropanel::cli {
namespace {

namespace fs = std::filesystem;
using namespace gyropanel::interop;

struct ImportArgs {
  std::string track;
  std::string out;
  std::string tolerance;
  std::string format;
  std::string altitude = "auto";
  std::string aircraft;  // --aircraft: the table's aircraft setting ("" = by the format)
  std::string wind = "auto";
};

// "H" or "H,V" in metres; one value keeps the default ratio of vertical to horizontal.
std::optional<FitTolerance> parse_tolerance(const std::string& text) {
  FitTolerance t;
  if (text.empty()) return t;
  const std::size_t comma = text.find(',');
  char* end = nullptr;
  const double h = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !(h > 0) || !std::isfinite(h)) return std::nullopt;
  if (comma == std::string::npos) {
    if (*end != '\0') return std::nullopt;
    t.vertical_m = t.vertical_m / t.horizontal_m * h;
    t.horizontal_m = h;
    return t;
  }
  if (end != text.c_str() + comma) return std::nullopt;
  const char* v_text = text.c_str() + comma + 1;
  const double v = std::strtod(v_text, &end);
  if (end == v_text || *end != '\0' || !(v > 0) || !std::isfinite(v)) return std::nullopt;
  t.horizontal_m = h;
  t.vertical_m = v;
  return t;
}

// The track's path as the table's `track` setting: relative to the table's folder.
std::string track_relative_to(const std::string& track, const std::string& table) {
  std::error_code ec;
  const fs::path track_abs = fs::weakly_canonical(fs::absolute(track, ec), ec);
  const fs::path table_dir = fs::weakly_canonical(fs::absolute(table, ec), ec).parent_path();
  const fs::path rel = track_abs.lexically_relative(table_dir);
  return rel.empty() ? track_abs.generic_string() : rel.generic_string();
}

void print_import_report(const ImportArgs& args, TrackFormat format, const TrackImport& r, const FitTolerance& tol) {
  const FlightPlan& plan = r.plan;
  const FitDeviation& d = r.deviation;
  std::printf("%s: %zu fixes read (%s, %s), %s\n", args.track.c_str(), r.fixes_read, track_format_name(format),
              r.altitude_source.c_str(), dropped_text(r.dropped).c_str());
  std::printf("%s: %d maneuvers written, %s of flight from %s; turns %.0f deg; the track turns %.0f deg\n",
              args.out.c_str(), plan.maneuver_count(), clock_text(plan.total_duration_s()).c_str(),
              format_utc_iso(plan.settings.start_or_default_unix_ms()).c_str(), r.table_turn_deg, r.track_turn_deg);
  if (args.wind != "none" || r.wind.wind) std::printf("%s: %s\n", args.out.c_str(), r.wind.how.c_str());
  std::printf(
      "deviation from the %zu fixes: horizontal max %.1f m (line %d), RMS %.1f m; vertical max %.1f m "
      "(line %d), RMS %.1f m; tolerance %g m and %g m\n",
      r.fixes_kept, d.max_horizontal_m, d.worst_horizontal_line, d.rms_horizontal_m, d.max_vertical_m,
      d.worst_vertical_line, d.rms_vertical_m, tol.horizontal_m, tol.vertical_m);
  if (d.fixes_outside > 0)
    std::fprintf(stderr,
                 "%s: warning: %d fixes are beyond the tolerance (the track turns or climbs faster than a maneuver "
                 "can follow, or turns faster than the aircraft may: 30 deg/s, wings level on the ground)\n",
                 args.track.c_str(), d.fixes_outside);
}

// Why --out must not be written (nothing is): it is the track being imported, or another
// recorded track. An existing maneuver table is replaced, as an import is meant to.
std::optional<std::string> out_refusal(const ImportArgs& args) {
  std::error_code ec;
  if (fs::exists(args.out, ec) && fs::equivalent(args.out, args.track, ec))
    return "--out " + args.out + " is the track being imported; write the table to a new .csv";
  if (!fs::is_regular_file(args.out, ec)) return std::nullopt;
  if (const std::optional<TrackFormat> f = track_format_of_file(args.out))
    return "--out " + args.out + " is a recorded track (" + track_format_name(*f) +
           "), not a maneuver table; write the table to a new .csv";
  return std::nullopt;
}

int run_import(const ImportArgs& args) {
  const std::optional<FitTolerance> tolerance = parse_tolerance(args.tolerance);
  if (!tolerance) {
    std::fprintf(stderr, "gyropanel import: --tolerance must be H or H,V in metres (both > 0), got \"%s\"\n",
                 args.tolerance.c_str());
    return kExitUsage;
  }
  // By the file's content (the sniffing the window's File -> Open uses), else its name (a
  // trace's CSV, which has a maneuver table's v_hor_kmh as well as positions, goes by its name).
  std::optional<TrackFormat> format = parse_track_format(args.format);
  if (args.format.empty()) format = track_format_of_file(args.track);
  if (args.format.empty() && !format) format = track_format_of_path(args.track);
  if (!format) {
    std::fprintf(stderr,
                 "gyropanel import: cannot tell the format of %s from its content or its extension; "
                 "give --format gpx|igc|kml|acmi|csv\n",
                 args.track.c_str());
    return kExitUsage;
  }
  if (const std::optional<std::string> refusal = out_refusal(args)) {
    std::fprintf(stderr, "gyropanel import: %s\n", refusal->c_str());
    return kExitUsage;
  }
  std::string wind_error;
  const std::optional<ImportWindChoice> wind = parse_import_wind(args.wind, &wind_error);
  if (!wind) {
    std::fprintf(stderr, "gyropanel import: --wind: %s, got \"%s\"\n", wind_error.c_str(), args.wind.c_str());
    return kExitUsage;
  }
  const TrackReadOptions options{parse_altitude_choice(args.altitude).value_or(AltitudeChoice::Auto)};
  // A profile file is named relative to the table, as the track is.
  std::optional<std::string> aircraft;
  if (!args.aircraft.empty())
    aircraft = bundled_aircraft_profile(args.aircraft) ? args.aircraft : track_relative_to(args.aircraft, args.out);
  const TrackImport r = import_track(args.track, *format, *tolerance, track_relative_to(args.track, args.out), args.out,
                                     "gyropanel import", options, aircraft, *wind);
  print_diagnostics(r.diagnostics);
  switch (r.failure) {
    case TrackImport::Failure::None: break;
    case TrackImport::Failure::ReadErrors: return kExitBadInput;
    case TrackImport::Failure::TooFewFixes:
      std::fprintf(stderr, "%s\n", too_few_fixes_text(args.track, r).c_str());
      return kExitBadInput;
    case TrackImport::Failure::NoReadBack:
      std::fprintf(stderr, "gyropanel import: internal error: the fitted table does not read back\n");
      return kExitBadInput;
    case TrackImport::Failure::Cancelled: return kExitBadInput;  // never: the command gives no flag
  }
  // The document layer's save: a temporary file synced and renamed over TABLE, the folder synced.
  const SaveResult saved = save_file_atomically(args.out, r.table_text, {.keep_backup = false});
  if (!saved.ok) {
    std::fprintf(stderr, "%s: error: cannot write the table: %s\n", args.out.c_str(),
                 std::strerror(saved.error_number));
    return kExitBadInput;
  }
  print_import_report(args, *format, r, *tolerance);
  return kExitOk;
}

}  // namespace

CommandRegistrar import_command() {
  return {"import", "Fit a maneuver table to a recorded track (GPX, IGC, KML, ACMI, CSV)", [](CommandBuilder& cmd) {
            auto args = std::make_shared<ImportArgs>();
            cmd.option("TRACK", args->track, "The recorded track (.gpx, .igc, .kml, .acmi or .csv)").required();
            cmd.option("--out", args->out, "The maneuver table to write (CSV); replaced only when the import succeeds")
                .required();
            cmd.option("--tolerance", args->tolerance,
                       "H[,V]: how far the table's path may pass from any fix, metres horizontally and vertically "
                       "(default 25,12; H alone scales V with it)");
            cmd.option("--format", args->format, "The track's format when its extension does not say")
                .one_of({"gpx", "igc", "kml", "acmi", "csv"});
            cmd.option("--altitude", args->altitude,
                       "IGC: the GNSS or the pressure altitude (auto: GNSS where the recorder wrote it)")
                .one_of({"auto", "gnss", "pressure"});
            cmd.option("--aircraft", args->aircraft,
                       "The table's '#! aircraft': trainer, glider, fast-trainer or a profile file "
                       "(default: glider for IGC, else trainer)")
                .aircraft_name_or_file();
            cmd.option("--wind", args->wind,
                       "auto|none|FROM_DEG@KT: the wind the table flies in (default auto: estimated from the "
                       "drift of the track's circles when it has two full circles or more, else none)");
            cmd.on_run([args]() -> int { return run_import(*args); });
          }};
}

}  // namespace gyropanel::cli
