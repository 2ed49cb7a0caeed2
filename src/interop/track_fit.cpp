// The fit of a maneuver table to a track. The table's profiles are piecewise linear in time
// (speed, climb rate, heading), so the path is fixed by the rows: each row is the end of one
// maneuver and the start of the next. The fit
//   - first estimates the aircraft's motion at every fix (track_smoothing: a local quadratic
//     through the fixes about each one: position, speed, climb rate, course; the course held
//     on the ground at walking pace);
//   - then chooses the rows globally (fit_search): the fewest maneuvers from the first fix to
//     the last, each ending at a candidate fix (fit_breaks: where the motion's course, speed
//     or climb rate changes its rate), each flown from the state the one before ends in; a
//     maneuver to fix j takes its end row from the motion at j, corrected towards the track
//     (fit_segment), and is kept when the exact scheme's path, flown from the last row's
//     simulated state with the values rounded as the table writes them, passes within the
//     tolerance of every fix (and between sparse fixes stays within the vertical tolerance);
//   - also walks the track as the fit before did (fit_walk: each maneuver as long as it can
//     be), which is all it does on tracks beyond the search's bounds;
//   - merges rows the tolerance does not need (fit_merge), and keeps the table with the
//     fewest rows;
//   - adjusts that table's rows (fit_adjust): takes out each row whose neighbours, their values
//     fitted together to the fixes by least squares, hold the tolerance without it.
// The rows' values are the motion's, so a maneuver ends with the aircraft's own speed and
// heading and the next starts from them: a straight leg is one row, a steady turn one row.
// Drift cannot build up: every maneuver starts from where the simulation is.
#include "gyropanel/interop/track_fit.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/interop/fit_adjust.hpp"
#include "gyropanel/interop/fit_cancel.hpp"
#include "gyropanel/interop/fit_merge.hpp"
#include "gyropanel/interop/fit_notes.hpp"
#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/fit_search.hpp"
#include "gyropanel/interop/fit_segment.hpp"
#include "gyropanel/interop/fit_walk.hpp"
#include "gyropanel/interop/local_frame.hpp"
#include "gyropanel/interop/track_smoothing.hpp"
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/table_writer.hpp"

namespace gyropanel::interop {
namespace {

using fit::FitInput;
using fit::Knot;

constexpr double kMinFieldElevationM = -500.0;  // validate_environment's range
constexpr double kMaxFieldElevationM = 9000.0;

// The rows of a walk from the first fix, each maneuver the longest from the last (fit_walk).
std::vector<Knot> walk_rows(const FitInput& in, bool prefer_averaged) {
  std::vector<Knot> knots{fit::start_knot(in)};
  int length_hint = 2;
  const int last = int(in.fixes.size()) - 1;
  while (knots.back().fix < last) {
    throw_if_cancelled();  // the window's import stopped (fit_cancel.hpp)
    knots.push_back(fit::longest_maneuver(in, knots.back(), prefer_averaged, length_hint));
  }
  return knots;
}

}  // namespace

FlightPlan fit_local_track(const std::vector<LocalFix>& fixes, const FitTolerance& tolerance) {
  fit::SmoothedVelocity motion = fit::smooth_velocity(fixes);
  fit::hold_ground_courses(fixes, motion);
  const FitInput in(fixes, motion, tolerance);
  // The search, and (where it does worse) the two walks of the fit before it, each preferring
  // one way of taking a row's values: the table with the fewest rows.
  std::vector<Knot> rows;
  const auto keep_fewer = [&](std::vector<Knot> other) {
    if (other.empty()) return;  // a search beyond its bounds
    fit::merge_rows(in, other);
    if (rows.empty() || other.size() < rows.size()) rows = std::move(other);
  };
  keep_fewer(fit::search_rows(in, false));
  keep_fewer(fit::search_rows(in, true));
  for (const bool prefer_averaged : {false, true}) keep_fewer(walk_rows(in, prefer_averaged));
  fit::adjust_rows(in, rows);
  return fit::plan_of(rows);
}

TrackFit fit_track(const std::vector<Fix>& fixes, const FitTolerance& tolerance) {
  TrackFit fit;
  const Fix& first = fixes.front();
  const LocalFrame frame(first.lat_deg, first.lon_deg);
  fit.fixes.reserve(fixes.size());
  for (const Fix& f : fixes) {
    const LocalPoint p = frame.to_local(f.lat_deg, f.lon_deg);
    const Vec3 position_m{p.x_north_m, p.y_east_m, f.altitude_msl_m - first.altitude_msl_m};
    fit.fixes.push_back(LocalFix{double(f.time_unix_ms - first.time_unix_ms) / 1000.0, position_m, f.line});
  }
  // Within the range a table's field_elevation_m may have: a track that starts higher (in
  // flight above 9 000 m) starts that much below its first fix.
  const double still_elevation_m = fit::field_elevation_m(fixes, fit.fixes);
  const double elevation_m =
      round_to_3_decimals(std::clamp(still_elevation_m, kMinFieldElevationM, kMaxFieldElevationM));
  // The fixes measured against the field elevation the table says.
  for (std::size_t i = 0; i < fixes.size(); ++i) fit.fixes[i].position_m.z = fixes[i].altitude_msl_m - elevation_m;

  fit.plan = fit_local_track(fit.fixes, tolerance);
  fit.plan.settings.environment.origin_lat_deg = first.lat_deg;
  fit.plan.settings.environment.origin_lon_deg = first.lon_deg;
  fit.plan.settings.environment.field_elevation_m = elevation_m;
  fit.plan.settings.start_time_unix_ms = first.time_unix_ms;
  fit.deviation = measure_deviation(fit.plan, fit.fixes, tolerance);
  return fit;
}

}  // namespace gyropanel::interop
