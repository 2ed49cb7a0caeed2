#include "gyropanel/interop/track_import.hpp"

#include <filesystem>

#include "gyropanel/interop/fit_cancel.hpp"
#include "gyropanel/interop/fit_turning.hpp"
#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/table_writer.hpp"

namespace gyropanel::interop {

TrackImport import_track(const std::string& track_path, TrackFormat format, const FitTolerance& tolerance,
                         const std::string& track_setting, const std::string& table_name, const std::string& importer,
                         const TrackReadOptions& options, const std::optional<std::string>& aircraft,
                         const ImportWindChoice& wind, const std::atomic<bool>* cancel) {
  TrackImport r;
  const CancelScope scope(cancel);
  TrackReadResult read = read_track_file(track_path, format, options);
  r.diagnostics = std::move(read.diagnostics);
  r.fixes_read = read.fixes.size();
  r.altitude_source = read.altitude_source;
  if (has_errors(r.diagnostics)) {
    r.failure = TrackImport::Failure::ReadErrors;
    return r;
  }
  const CleanTrack clean = clean_track(std::move(read.fixes));
  r.dropped = clean.dropped;
  r.dropped.no_gps_fix = read.no_gps_fix;
  r.fixes_kept = clean.fixes.size();
  if (clean.fixes.size() < 2) {
    r.failure = TrackImport::Failure::TooFewFixes;
    return r;
  }
  TrackFit fit;
  try {
    throw_if_cancelled();
    fit = fit_track_in_wind(clean.fixes, tolerance, wind, r.wind);
    throw_if_cancelled();
  } catch (const ImportCancelled&) {
    r.failure = TrackImport::Failure::Cancelled;
    return r;
  }
  fit.plan.settings.track = track_setting;
  const std::string flies = aircraft.value_or(default_import_aircraft(format));
  fit.plan.settings.aircraft = flies == kDefaultAircraftName ? std::string() : flies;
  std::string comment = "Imported by " + importer + " from " + std::filesystem::path(track_path).filename().string() +
                        " (" + track_format_name(format) + ", " + std::to_string(clean.fixes.size()) + " fixes)";
  if (!read.aircraft.empty()) comment.append(": ").append(read.aircraft);
  // Durations to 5 decimals of a minute; more only when that would take a fix beyond the
  // tolerance that the fit kept within (it uses all of it), the full double as the last resort.
  for (const int decimals : {kDurationDecimals, kDurationDecimals + 2, kExactDurations}) {
    r.table_text = format_table_text(fit.plan, {comment + "."}, decimals);
    TableReadResult back = read_table_text(r.table_text, table_name);
    if (!back.plan) {
      r.diagnostics = std::move(back.diagnostics);
      r.failure = TrackImport::Failure::NoReadBack;
      return r;
    }
    r.plan = std::move(*back.plan);
    r.deviation = measure_deviation(r.plan, fit.fixes, tolerance);
    if (r.deviation.fixes_outside <= fit.deviation.fixes_outside) break;
  }
  r.table_turn_deg = table_turn_deg(r.plan);
  r.track_turn_deg = track_turn_deg(fit.fixes);
  return r;
}

std::string default_import_aircraft(TrackFormat format) {
  return format == TrackFormat::Igc ? "glider" : std::string(kDefaultAircraftName);
}

std::string dropped_text(const DroppedFixes& d) {
  if (d.total() == 0) return "none dropped";
  const std::string no_fix = std::to_string(d.no_gps_fix) + " with no GPS fix (validity V)";
  if (d.total() == d.no_gps_fix) return std::to_string(d.total()) + " dropped: no GPS fix (validity V)";
  return std::to_string(d.total()) + " dropped (" + (d.no_gps_fix ? no_fix + ", " : std::string()) +
         std::to_string(d.duplicates) + " duplicates, " + std::to_string(d.time_backwards) +
         " with the time going backwards, " + std::to_string(d.impossible_jumps) + " impossible jumps)";
}

std::string too_few_fixes_text(const std::string& track_path, const TrackImport& import) {
  return track_path + ": error: only " + std::to_string(import.fixes_kept) + " fix left once " +
         dropped_text(import.dropped) + "; a flight needs two or more";
}

}  // namespace gyropanel::interop
