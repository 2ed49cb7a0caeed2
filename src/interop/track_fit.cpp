// The fit of a maneuver table to a track. The table's profiles are piecewise linear in time
// (speed, climb rate, heading), so the path is fixed by the rows: each row is the end of one
// maneuver and the start of the next. The fit
//   - first estimates the aircraft's motion at every fix (track_smoothing: a local quadratic
//     through the fixes about each one: position, speed, climb rate, course; the course held
//     on the ground at walking pace);
//   - then walks the track from its first fix and makes each maneuver as long as it can
//     (doubling from the length of the one before, then bisection): a maneuver to fix j takes
//     its end row from the motion at j, corrected a little towards the track (fit_segment),
//     and is kept when the exact scheme's path, flown from the last row's simulated state
//     with the values rounded as the table writes them, passes within the tolerance of every
//     fix (and between sparse fixes stays within the vertical tolerance of them).
// The rows' values are the motion's, so a maneuver ends with the aircraft's own speed and
// heading and the next starts from them: a straight leg is one row, a steady turn one row.
// Drift cannot build up: every maneuver starts from where the simulation is, and its end row
// is pulled towards the track.
#include "gyropanel/interop/track_fit.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/interop/fit_notes.hpp"
#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/fit_segment.hpp"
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

class Fitter {
 public:
  // prefer_averaged: a maneuver takes the averaged speed and climb (fit_segment's end_values)
  // where both hold the tolerance; else the motion's own at its end.
  Fitter(const FitInput& in, bool prefer_averaged) : in_(in), prefer_averaged_(prefer_averaged) {}

  std::vector<Knot> fit() {
    Knot start;
    start.values = fit::rounded(in_.motion.v_hor_mps[0], in_.motion.v_vert_mps[0], in_.motion.course_rad[0]);
    start.wings_level = in_.on_ground(0);
    std::vector<Knot> knots{start};
    const int last = int(in_.fixes.size()) - 1;
    while (knots.back().fix < last) knots.push_back(longest_maneuver(knots.back()));
    return knots;
  }

 private:
  struct Try {
    Knot end;
    bool within = false;
  };

  // The maneuver to fix j with the motion's values at j or with its speed and climb averaged
  // about j: the preferred one where it holds the tolerance, else the other.
  Try try_to(const Knot& a, int j, fit::Correction correction = fit::Correction::Damped) const {
    const Try first = try_with(a, j, correction, prefer_averaged_);
    if (first.within || correction != fit::Correction::Damped) return first;
    const Try second = try_with(a, j, correction, !prefer_averaged_);
    return second.within ? second : first;
  }

  Try try_with(const Knot& a, int j, fit::Correction correction, bool averaged) const {
    Try t;
    t.end.fix = j;
    t.end.t_s = in_.fixes[std::size_t(j)].t_s;
    t.end.values = fit::end_values(in_, a, j, correction, averaged);
    t.end.wings_level = in_.on_ground(j);
    const Segment s = fit::segment_between(a.values, t.end.values, t.end.t_s - a.t_s);
    t.end.position_m = a.position_m + integrate_exact(s).displacement_m;
    t.within = fit::within_tolerance(in_, a, j, s);
    return t;
  }

  Knot longest_maneuver(const Knot& a) {
    const int last = int(in_.fixes.size()) - 1;
    Try best = try_to(a, a.fix + 1);
    if (!best.within) {
      // Even the next fix alone is off: the motion's own values may do better, else values
      // fitted to get back to the track (the last resort, bounded only by what can be flown).
      last_length_ = 1;
      for (const fit::Correction c : {fit::Correction::None, fit::Correction::Free, fit::Correction::FreeOwnFixes}) {
        const Try other = try_to(a, a.fix + 1, c);
        if (other.within || c == fit::Correction::FreeOwnFixes) return other.end;
      }
    }
    int good = a.fix + 1;
    int bad = -1;
    // Start from the length of the maneuver before: neighbours are alike.
    for (int step = std::max(2, last_length_); good < last; step *= 2) {
      const int j = std::min(a.fix + step, last);
      const Try t = try_to(a, j);
      if (!t.within) {
        bad = j;
        break;
      }
      best = t;
      good = j;
    }
    while (bad > good + 1) {
      const int mid = good + (bad - good) / 2;
      const Try t = try_to(a, mid);
      if (t.within) {
        best = t;
        good = mid;
      } else {
        bad = mid;
      }
    }
    last_length_ = good - a.fix;
    return best.end;
  }

  const FitInput& in_;
  bool prefer_averaged_;
  int last_length_ = 2;
};

}  // namespace

FlightPlan fit_local_track(const std::vector<LocalFix>& fixes, const FitTolerance& tolerance) {
  fit::SmoothedVelocity motion = fit::smooth_velocity(fixes);
  fit::hold_ground_courses(fixes, motion);
  const FitInput in(fixes, motion, tolerance);
  // Two walks, each preferring one way of taking a row's values (the local motion follows
  // changes closely, the average takes out a long leg's noise): the one with fewer rows.
  const std::vector<Knot> local = Fitter(in, false).fit();
  const std::vector<Knot> averaged = Fitter(in, true).fit();
  return fit::plan_of(averaged.size() < local.size() ? averaged : local);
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
  const double still_elevation_m = fit::field_elevation_m(fixes, fit::smooth_velocity(fit.fixes), fit.fixes);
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
