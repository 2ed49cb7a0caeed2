#pragma once
// One maneuver of the track fit (track_fit): the values of its end row, taken from the track's
// motion with a small correction towards the track, within the limits of what the aircraft can
// fly; and whether its path, flown by the exact scheme, stays within the tolerance.
#include <vector>

#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/interop/track_smoothing.hpp"
#include "gyropanel/model/segment.hpp"

namespace gyropanel::interop::fit {

// No replayed turn faster than this (deg/s); on the ground no bank beyond kMaxGroundBankDeg
// (a maneuver from the ground into the air, banked as a coordinated turn) or wings level (a
// maneuver between two fixes on the ground, turned as a taxiing aircraft does, kMaxTaxiLateralMps2).
inline constexpr double kMaxTurnRateDps = 30.0;
inline constexpr double kMaxGroundBankDeg = 5.0;

// What every maneuver of one fit reads: the fixes (heights above the field), their motion,
// the tolerance, and how many fixes before each one are on the ground.
struct FitInput {
  FitInput(const std::vector<LocalFix>& fixes, const SmoothedVelocity& motion, const FitTolerance& tolerance);
  bool ground_between(int a, int b) const { return ground_before[std::size_t(b) + 1] > ground_before[std::size_t(a)]; }
  bool on_ground(int i) const { return motion.on_ground[std::size_t(i)] != 0; }
  bool all_ground(int a, int b) const {
    return ground_before[std::size_t(b) + 1] - ground_before[std::size_t(a)] == b - a + 1;
  }
  // The motion's speed and climb rate at fix j, averaged over the fixes within half_s of it (as
  // far each side: fewer at the track's ends): over a long steady leg that takes out the noise
  // a local fit leaves.
  RowValues mean_motion(int j, double half_s) const;
  const std::vector<LocalFix>& fixes;
  const SmoothedVelocity& motion;
  FitTolerance tolerance;
  std::vector<int> ground_before;            // ground fixes among [0, i)
  std::vector<double> speed_sum, climb_sum;  // of the motion over [0, i)
};

// How the end row's values are taken from the motion: as they are, corrected a little towards
// the track (bounded: a part of the error, a few degrees and m/s), fitted to the track within
// the same bounds (a weak pull towards the motion: for the search, which weighs a row by where
// it leaves the next one), or corrected nearly freely (for a maneuver to the next fix that
// cannot get back within the tolerance otherwise), and nearly freely to its own fixes only,
// with no look-ahead (when even that does not).
enum class Correction { None, Damped, Fitted, Free, FreeOwnFixes };

// The row at fix j after row a: the motion at j, corrected (least squares, pulled towards the
// motion) so that the path from a passes near the track, then limited: turn rate, ground bank.
// With `averaged`, the motion's speed and climb rate are averaged over a part of the maneuver
// about j (FitInput::mean_motion), which takes out the noise of a long steady leg.
RowValues end_values(const FitInput& in, const Knot& a, int j, Correction correction = Correction::Damped,
                     bool averaged = false);
// True when end_values' `averaged` changes them: the maneuver is long enough for its mean.
bool averaged_differs(const FitInput& in, const Knot& a, int j);

// Where a maneuver is: in the air; touching the ground (coordinated, banked at most
// kMaxGroundBankDeg); or from a fix on the ground to another, wings level.
enum class Ground { None, Banked, WingsLevel };
Ground ground_of(const FitInput& in, const Knot& a, int j);

// The heading change a maneuver of `duration_s` from a to b may have: kMaxTurnRateDps, and on
// the ground the rate that banks kMaxGroundBankDeg, or wings level the rate that takes
// kMaxTaxiLateralMps2, at the faster of their speeds.
double max_turn_rad(double v_a_mps, double v_b_mps, double duration_s, Ground ground);

// True when the path of s from row a passes within the tolerance of fixes a+1 .. j, and
// between fixes more than 2 s apart stays within the vertical tolerance of the two.
bool within_tolerance(const FitInput& in, const Knot& a, int j, const Segment& s);

// The fixes a+1 .. j of within_tolerance, only every stride-th one (counted back from j, which
// is always checked) and not the path between them: false only where within_tolerance is false.
bool within_tolerance_sampled(const FitInput& in, const Knot& a, int j, const Segment& s, int stride);

}  // namespace gyropanel::interop::fit
