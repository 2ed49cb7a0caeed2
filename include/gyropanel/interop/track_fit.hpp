#pragma once
// Fitting a maneuver table to a recorded track: the fewest maneuvers whose path, flown by the
// exact scheme (the closed form of model/segment.hpp), stays within a tolerance of every fix.
// The solver is track_fit.cpp, with the track's smoothing (track_smoothing), the rows' notes
// (fit_notes) and the deviation measure (fit_deviation.cpp); the table's text is written by
// the model's table_writer.
#include <string>
#include <vector>

#include "gyropanel/interop/track.hpp"
#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/vec3.hpp"

namespace gyropanel::interop {

// A fix in the flight's local frame: seconds from the first fix, metres north, east and up
// from the origin (the first fix) at field elevation.
struct LocalFix {
  double t_s = 0.0;
  Vec3 position_m;  // x north, y east, z up
  int line = 0;
};

struct FitTolerance {
  double horizontal_m = 25.0;
  double vertical_m = 12.0;
};

struct FitDeviation {
  double max_horizontal_m = 0.0, rms_horizontal_m = 0.0;
  double max_vertical_m = 0.0, rms_vertical_m = 0.0;
  int worst_horizontal_line = 0, worst_vertical_line = 0;  // the fixes farthest off
  int fixes_outside = 0;  // fixes beyond the tolerance (0 when the fit succeeded everywhere)
};

struct TrackFit {
  FlightPlan plan;              // with its settings: origin, field elevation, start time (track is left empty)
  std::vector<LocalFix> fixes;  // the track in the plan's local frame
  FitDeviation deviation;       // of `plan` from `fixes`
};

// `fixes` must be clean (clean_track) and hold at least two fixes.
TrackFit fit_track(const std::vector<Fix>& fixes, const FitTolerance& tolerance);

// The fit itself, with no file and no geodesy: a table (rows only, settings left empty) whose
// path, flown by the exact scheme from (0, 0, 0) at the first fix's time, passes within
// `tolerance` of every fix. `fixes` are timed positions in a local frame (x north, y east,
// z up above the ground the aircraft stands on), strictly increasing in time, at least two,
// the first at (0, 0, z0); a wind can be taken out of them before.
FlightPlan fit_local_track(const std::vector<LocalFix>& fixes, const FitTolerance& tolerance);

// Flies `plan` with the exact scheme and measures how far it passes from each fix at the
// fix's time (after the end of the flight: from where it ends).
FitDeviation measure_deviation(const FlightPlan& plan, const std::vector<LocalFix>& fixes,
                               const FitTolerance& tolerance);

}  // namespace gyropanel::interop
