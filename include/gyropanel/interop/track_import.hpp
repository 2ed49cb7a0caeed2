#pragma once
// A recorded track turned into a maneuver table: read, cleaned, fitted, written as table text
// and read back (what is reported is the table as it reads back). What `gyropanel import`
// and a track dropped on the window both do (docs/interop.md).
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/interop/track_wind.hpp"
#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/flight_plan.hpp"

namespace gyropanel::interop {

struct TrackImport {
  enum class Failure {
    None,
    ReadErrors,   // the reader's diagnostics hold errors (FILE:LINE: error: ...)
    TooFewFixes,  // fewer than two fixes once cleaned
    NoReadBack,   // the fitted table does not read back (diagnostics hold why)
    Cancelled,    // *cancel was set before the import ended (fit_cancel.hpp)
  };
  Failure failure = Failure::None;
  std::vector<Diagnostic> diagnostics;  // the reader's (warnings too), or the read-back's
  std::size_t fixes_read = 0;
  std::string altitude_source;  // as the reader says it ("GPS altitude", ...)
  DroppedFixes dropped;
  std::size_t fixes_kept = 0;  // once cleaned
  std::string table_text;      // the fitted table, with its `#! track` line
  FlightPlan plan;             // the table as it reads back
  FitDeviation deviation;      // of `plan` from the kept fixes
  double table_turn_deg = 0;   // how much `plan` turns (fit_turning)
  double track_turn_deg = 0;   // and the kept fixes
  ImportedWind wind;           // the table's wind and how it was found
  bool ok() const { return failure == Failure::None; }
};

// Reads `track_path` as `format` and fits a table to it within `tolerance`. The table's
// `#! track` setting is `track_setting` (the path as the table should name it), its first
// comment says it was imported by `importer`, and `table_name` names it in read-back messages.
// Its `#! aircraft` setting is `aircraft` when given (a bundled name, or a profile path as the
// table should name it), else default_import_aircraft(format); the trainer gets no line. The
// fit is done in the wind `wind` gives (fit_track_in_wind; by default estimated from circling),
// and the table gets its `#! wind` line when there is one. Once `cancel` (when given) is set,
// from any thread, the import stops at the fit's next check and reports Failure::Cancelled.
TrackImport import_track(const std::string& track_path, TrackFormat format, const FitTolerance& tolerance,
                         const std::string& track_setting, const std::string& table_name, const std::string& importer,
                         const TrackReadOptions& options = {},
                         const std::optional<std::string>& aircraft = std::nullopt, const ImportWindChoice& wind = {},
                         const std::atomic<bool>* cancel = nullptr);

// The aircraft an imported track flies unless told: "glider" for IGC (the format of gliding),
// else "trainer".
std::string default_import_aircraft(TrackFormat format);

// "none dropped", "8 dropped: no GPS fix (validity V)", or "3 dropped (1 duplicates, 2 with the
// time going backwards, 0 impossible jumps)" (with the fixes without a GPS fix first, if any).
std::string dropped_text(const DroppedFixes& dropped);

// FILE: error: only N fix left once ...; a flight needs two or more.
std::string too_few_fixes_text(const std::string& track_path, const TrackImport& import);

}  // namespace gyropanel::interop
