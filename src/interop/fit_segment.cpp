// One maneuver of the track fit: its end values from the motion and the check of its path.
#include "gyropanel/interop/fit_segment.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/table_writer.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

constexpr double kTwoPi = 2.0 * units::kPi;
constexpr int kMaxFittedFixes = 24;  // fixes a correction's least squares uses (evenly spread)
// The pull towards the motion. A change of an end value by d moves the maneuver's end by
// about d times half its duration: the prior weighs that displacement, times this factor,
// against the residual at each fitted fix. Below 1 a correction takes back only part of an
// error, so that rows do not overshoot one another (a correction of all of it makes the next
// row start from a speed or heading off by as much, and rows ring from side to side).
constexpr double kPriorFactor = 0.5;
constexpr double kClimbPriorFactor = 0.5;
// Where a maneuver to the next fix alone cannot get back within the tolerance: a weak pull.
constexpr double kFreePriorFactor = 0.05;
// A fitted end row (Correction::Fitted): as weak a pull on its speed and heading too, within
// the same bounds.
constexpr double kFittedPriorFactor = 0.05;
constexpr double kOwnFixesPriorFactor = 0.005;  // the last resort: nearly through its own fix
// The largest correction: of speed, the larger of a part of it and a few m/s; of heading.
constexpr double kMaxSpeedCorrection = 0.25;
constexpr double kMaxSpeedCorrectionMps = 1.5;
constexpr double kMaxHeadingCorrectionDeg = 20.0;
constexpr double kMaxClimbCorrectionMps = 3.0;
constexpr double kOffGrowth = 0.2;    // of the tolerance, per maneuver that starts off
constexpr int kLookAheadDivisor = 4;  // the look-ahead is this part of the maneuver
constexpr double kSparseGapS = 2.0;   // fixes further apart have the path between them checked
constexpr long kGapSamples = 3600;    // at most this many checks between two fixes
// A maneuver's end speed and climb are the motion averaged over this part of its length either
// side of its end, up to kMaxMeanHalfS (s).
constexpr double kMeanDivisor = 4.0;
constexpr double kMaxMeanHalfS = 300.0;
// The steps of the numerical derivatives of the residuals.
constexpr double kSpeedStepMps = 1e-4;
constexpr double kHeadingStepRad = 1e-6;

std::vector<int> fitted_fixes(int from, int to) {
  std::vector<int> idx;
  const int count = to - from;
  const int used = std::min(count, kMaxFittedFixes);
  for (int k = 1; k <= used; ++k) idx.push_back(from + int(std::lround(double(k) * count / used)));
  return idx;
}

struct Horizontal {
  double speed_mps, heading_rad;
};

// What a correction of the row at fix j after row a looks at: the fixes of its maneuver, and a
// quarter as many after it, flown on from the row to the motion there. Without those it would
// take back an error inside its own maneuver by starting the next one off (a row's speed and
// heading go on into the next maneuver): that is how rows come to ring from side to side.
struct Reach {
  Reach(const FitInput& in, const Knot& a, int j, double branch_rad, bool look_ahead);
  const Knot& a;
  double t_end_s, duration_s, ahead_s = 0;  // the maneuver's end and length, the look-ahead's
  std::vector<int> idx, ahead;
  Horizontal horizon{0, 0};  // the motion at the end of the look-ahead
  double horizon_vz_mps = 0;
  // What the path is fitted to: the motion's positions, or (the last resort) the fixes'.
  bool to_fixes = false;
  const Vec3& target(const FitInput& in, int i) const {
    return to_fixes ? in.fixes[std::size_t(i)].position_m : in.motion.position_m[std::size_t(i)];
  }
};

Reach::Reach(const FitInput& in, const Knot& a_, int j, double branch_rad, bool look_ahead) : a(a_) {
  const int last = int(in.fixes.size()) - 1;
  const int h = look_ahead ? std::min(last, j + std::max(1, (j - a.fix) / kLookAheadDivisor)) : j;
  t_end_s = in.fixes[std::size_t(j)].t_s;
  duration_s = t_end_s - a.t_s;
  idx = fitted_fixes(a.fix, j);
  if (h > j) {
    ahead = fitted_fixes(j, h);
    ahead_s = in.fixes[std::size_t(h)].t_s - t_end_s;
    horizon = {in.motion.v_hor_mps[std::size_t(h)], in.motion.course_rad[std::size_t(h)] + branch_rad};
    horizon_vz_mps = in.motion.v_vert_mps[std::size_t(h)];
  }
}

// Residuals (north, east) of the path from a with end values e against the motion's positions,
// and (into `faster`) those with the end speed faster by kSpeedStepMps: the same headings, so
// the same angles' functions (displacements_after), the same bits as each on its own.
void residuals(const FitInput& in, const Reach& r, const Horizontal& e, std::vector<double>& out,
               std::vector<double>& faster) {
  const Knot& a = r.a;
  const double a_heading_rad = units::deg_to_rad(a.values.heading_deg);
  const double v_mps = e.speed_mps + kSpeedStepMps;
  const Segment s{a.values.v_hor_mps, e.speed_mps, 0.0, 0.0, a_heading_rad, e.heading_rad, r.duration_s};
  const Segment sv{a.values.v_hor_mps, v_mps, 0.0, 0.0, a_heading_rad, e.heading_rad, r.duration_s};
  std::size_t n = 0;
  const auto add = [&](int i, const Vec3& p, const Vec3& pv) {
    out[2 * n] = p.x - r.target(in, i).x;
    out[2 * n + 1] = p.y - r.target(in, i).y;
    faster[2 * n] = pv.x - r.target(in, i).x;
    faster[2 * n + 1] = pv.y - r.target(in, i).y;
    ++n;
  };
  for (const int i : r.idx) {
    const auto [d, dv] = displacements_after(s, sv, in.fixes[std::size_t(i)].t_s - a.t_s);
    add(i, a.position_m + d, a.position_m + dv);
  }
  if (r.ahead.empty()) return;
  const auto [end, end_v] = exact_displacements(s, sv);
  const Vec3 end_m = a.position_m + end, end_v_m = a.position_m + end_v;
  const Segment next{e.speed_mps, r.horizon.speed_mps, 0.0, 0.0, e.heading_rad, r.horizon.heading_rad, r.ahead_s};
  const Segment next_v{v_mps, r.horizon.speed_mps, 0.0, 0.0, e.heading_rad, r.horizon.heading_rad, r.ahead_s};
  for (const int i : r.ahead) {
    const auto [d, dv] = displacements_after(next, next_v, in.fixes[std::size_t(i)].t_s - r.t_end_s);
    add(i, end_m + d, end_v_m + dv);
  }
}

// The residuals alone (for the heading's derivative).
void residuals(const FitInput& in, const Reach& r, const Horizontal& e, std::vector<double>& out) {
  const Knot& a = r.a;
  const Segment s{a.values.v_hor_mps, e.speed_mps, 0.0, 0.0, units::deg_to_rad(a.values.heading_deg),
                  e.heading_rad,      r.duration_s};
  std::size_t n = 0;
  const auto add = [&](int i, const Vec3& p) {
    out[2 * n] = p.x - r.target(in, i).x;
    out[2 * n + 1] = p.y - r.target(in, i).y;
    ++n;
  };
  for (const int i : r.idx) add(i, a.position_m + displacement_after(s, in.fixes[std::size_t(i)].t_s - a.t_s));
  if (r.ahead.empty()) return;
  const Vec3 end_m = a.position_m + exact_displacement(s);
  const Segment next{e.speed_mps, r.horizon.speed_mps, 0.0, 0.0, e.heading_rad, r.horizon.heading_rad, r.ahead_s};
  for (const int i : r.ahead) add(i, end_m + displacement_after(next, in.fixes[std::size_t(i)].t_s - r.t_end_s));
}

// Gauss-Newton on the end speed and heading, each pulled towards the motion's.
Horizontal correct_horizontal(const FitInput& in, const Reach& r, Horizontal prior, double prior_factor) {
  const std::size_t count = r.idx.size() + r.ahead.size();
  const double arm_m = prior_factor * r.duration_s / 2.0;  // metres per m/s
  const double wv = arm_m * arm_m * double(count);
  const double wh = std::pow(arm_m * std::max(prior.speed_mps, 1.0), 2) * double(count);
  Horizontal p = prior;
  std::vector<double> r0(2 * count), rv(r0.size()), rh(r0.size());
  for (int iteration = 0; iteration < 4; ++iteration) {
    residuals(in, r, p, r0, rv);
    residuals(in, r, {p.speed_mps, p.heading_rad + kHeadingStepRad}, rh);
    double avv = wv, avh = 0, ahh = wh;
    double gv = wv * (p.speed_mps - prior.speed_mps), gh = wh * (p.heading_rad - prior.heading_rad);
    for (std::size_t n = 0; n < r0.size(); ++n) {
      const double jv = (rv[n] - r0[n]) / kSpeedStepMps, jh = (rh[n] - r0[n]) / kHeadingStepRad;
      avv += jv * jv;
      avh += jv * jh;
      ahh += jh * jh;
      gv += jv * r0[n];
      gh += jh * r0[n];
    }
    const double det = avv * ahh - avh * avh;
    if (!(det > 0)) break;
    const double dv = (ahh * gv - avh * gh) / det, dh = (avv * gh - avh * gv) / det;
    if (!std::isfinite(dv) || !std::isfinite(dh)) break;
    p.speed_mps = std::max(0.0, p.speed_mps - dv);
    p.heading_rad -= std::clamp(dh, -0.5, 0.5);
    if (std::abs(dv) < 1e-4 && std::abs(dh) < 1e-7) break;
  }
  // A correction, not a new value: the aircraft's speed and heading stay near the motion's.
  const double dv_max = std::max(kMaxSpeedCorrectionMps, kMaxSpeedCorrection * prior.speed_mps);
  p.speed_mps = std::clamp(p.speed_mps, std::max(0.0, prior.speed_mps - dv_max), prior.speed_mps + dv_max);
  const double dh_max = units::deg_to_rad(kMaxHeadingCorrectionDeg);
  p.heading_rad = std::clamp(p.heading_rad, prior.heading_rad - dh_max, prior.heading_rad + dh_max);
  return p;
}

// The end climb rate: z is linear in it (over the look-ahead too), so least squares in closed form.
double correct_vertical(const FitInput& in, const Reach& r, double prior_mps, Correction correction) {
  const bool free = correction == Correction::Free || correction == Correction::FreeOwnFixes;
  const Knot& a = r.a;
  const double factor = correction == Correction::FreeOwnFixes     ? kOwnFixesPriorFactor
                        : free || correction == Correction::Fitted ? kFreePriorFactor
                                                                   : kClimbPriorFactor;
  const double arm_m = factor * r.duration_s / 2.0;
  const double w_sq = arm_m * arm_m * double(r.idx.size() + r.ahead.size());
  double sgg = w_sq, sgr = w_sq * prior_mps;
  const double c = a.values.v_vert_mps;
  const auto add = [&](int i, double g, double base_m) {  // z_i = base + g vz_end
    sgg += g * g;
    sgr += g * (r.target(in, i).z - base_m);
  };
  for (const int i : r.idx) {
    const double tau = in.fixes[std::size_t(i)].t_s - a.t_s, g = tau * tau / (2.0 * r.duration_s);
    add(i, g, a.position_m.z + c * tau - c * g);
  }
  const double end_base_m = a.position_m.z + c * r.duration_s / 2.0;  // z at the end = this + vz_end T / 2
  for (const int i : r.ahead) {
    const double tau = in.fixes[std::size_t(i)].t_s - r.t_end_s, q = tau * tau / (2.0 * r.ahead_s);
    add(i, r.duration_s / 2.0 + tau - q, end_base_m + r.horizon_vz_mps * q);
  }
  const double vz = sgr / sgg;
  if (free) return std::isfinite(vz) ? vz : prior_mps;
  return std::isfinite(vz) ? std::clamp(vz, prior_mps - kMaxClimbCorrectionMps, prior_mps + kMaxClimbCorrectionMps)
                           : prior_mps;
}

}  // namespace

FitInput::FitInput(const std::vector<LocalFix>& f, const SmoothedVelocity& m, const FitTolerance& t)
    : fixes(f), motion(m), tolerance(t), ground_before(f.size() + 1, 0) {
  speed_sum.assign(f.size() + 1, 0.0);
  climb_sum.assign(f.size() + 1, 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    ground_before[i + 1] = ground_before[i] + (m.on_ground[i] ? 1 : 0);
    speed_sum[i + 1] = speed_sum[i] + m.v_hor_mps[i];
    climb_sum[i + 1] = climb_sum[i] + m.v_vert_mps[i];
  }
}

RowValues FitInput::mean_motion(int j, double half_s) const {
  const double t_s = fixes[std::size_t(j)].t_s;
  half_s = std::min({half_s, t_s - fixes.front().t_s, fixes.back().t_s - t_s});
  const auto lo_it =
      std::lower_bound(fixes.begin(), fixes.end(), t_s - half_s, [](const LocalFix& f, double t) { return f.t_s < t; });
  const auto hi_it =
      std::upper_bound(fixes.begin(), fixes.end(), t_s + half_s, [](double t, const LocalFix& f) { return t < f.t_s; });
  const std::size_t lo = std::size_t(lo_it - fixes.begin()), hi = std::size_t(hi_it - fixes.begin());
  const double n = double(hi - lo);
  return RowValues{(speed_sum[hi] - speed_sum[lo]) / n, (climb_sum[hi] - climb_sum[lo]) / n, 0.0};
}

double max_turn_rad(double v_a_mps, double v_b_mps, double duration_s, Ground ground) {
  double rate_rps = units::deg_to_rad(kMaxTurnRateDps);
  const double v_mps = std::max(v_a_mps, v_b_mps);
  if (ground == Ground::Banked && v_mps > 0)
    rate_rps = std::min(rate_rps, isa::kG0_mps2 * std::tan(units::deg_to_rad(kMaxGroundBankDeg)) / v_mps);
  if (ground == Ground::WingsLevel && v_mps > 0) rate_rps = std::min(rate_rps, kMaxTaxiLateralMps2 / v_mps);
  return rate_rps * duration_s;
}

Ground ground_of(const FitInput& in, const Knot& a, int j) {
  return a.wings_level && in.all_ground(a.fix, j) ? Ground::WingsLevel
         : in.ground_between(a.fix, j)            ? Ground::Banked
                                                  : Ground::None;
}

namespace {
double mean_half_s(double duration_s) { return std::min(kMaxMeanHalfS, duration_s / kMeanDivisor); }
}  // namespace

bool averaged_differs(const FitInput& in, const Knot& a, int j) {
  return mean_half_s(in.fixes[std::size_t(j)].t_s - a.t_s) > kMotionHalfWindowS;
}

RowValues end_values(const FitInput& in, const Knot& a, int j, Correction correction, bool averaged) {
  const std::size_t k = std::size_t(a.fix), e = std::size_t(j);
  const double duration_s = in.fixes[e].t_s - a.t_s;
  const double a_heading_rad = units::deg_to_rad(a.values.heading_deg);
  // The motion's course on the branch the table's heading is on.
  const double branch = kTwoPi * std::round((a_heading_rad - in.motion.course_rad[k]) / kTwoPi);
  Horizontal h{in.motion.v_hor_mps[e], in.motion.course_rad[e] + branch};
  double vz_mps = in.motion.v_vert_mps[e];
  // A long maneuver's end speed and climb from the motion averaged over a part of its length.
  if (averaged && averaged_differs(in, a, j)) {
    const RowValues mean = in.mean_motion(j, mean_half_s(duration_s));
    h.speed_mps = mean.v_hor_mps;
    vz_mps = mean.v_vert_mps;
  }
  if (correction != Correction::None) {
    Reach reach(in, a, j, branch, correction != Correction::FreeOwnFixes);
    reach.to_fixes = correction == Correction::FreeOwnFixes;
    // Even as a last resort bounded as a damped one: free turns would ring.
    h = correct_horizontal(in, reach, h, correction == Correction::Fitted ? kFittedPriorFactor : kPriorFactor);
    vz_mps = correct_vertical(in, reach, vz_mps, correction);
  }
  RowValues end = rounded(h.speed_mps, vz_mps, h.heading_rad);
  const Ground ground = ground_of(in, a, j);
  const double limit_deg = units::rad_to_deg(max_turn_rad(a.values.v_hor_mps, end.v_hor_mps, duration_s, ground));
  const double turn_deg = end.heading_deg - a.values.heading_deg;
  // Just inside the limit once rounded to the table's 0.001 degree.
  if (std::abs(turn_deg) > limit_deg)
    end.heading_deg = round_to_3_decimals(a.values.heading_deg + std::copysign(limit_deg * 0.999, turn_deg));
  return end;
}

namespace {

// A maneuver that starts off by more than the tolerance (where the aircraft's limits kept the
// path from following: a turn onto the runway sharper than wings level allow) may end up a
// little further off, up to twice the tolerance, so that it is not cut into one-fix rows.
FitTolerance maneuver_tolerance(const FitInput& in, const Knot& a) {
  const Vec3 start_off_m = a.position_m - in.fixes[std::size_t(a.fix)].position_m;
  FitTolerance tol = in.tolerance;
  const double off_h_m = std::hypot(start_off_m.x, start_off_m.y), off_v_m = std::abs(start_off_m.z);
  if (off_h_m > tol.horizontal_m)
    tol.horizontal_m = std::min(off_h_m + kOffGrowth * tol.horizontal_m, 2.0 * tol.horizontal_m);
  tol.vertical_m = std::max(tol.vertical_m, off_v_m);  // the climb has no such limit: no further off
  return tol;
}

// hypot(dx, dy) <= limit_m, as std::hypot decides it: by the squares where they are clearly
// either side (a part in 10^12 is thousands of times their rounding), by std::hypot near it.
bool within_distance(double dx_m, double dy_m, double limit_m) {
  if (!(limit_m > 0.0)) return std::hypot(dx_m, dy_m) <= limit_m;
  const double sq = dx_m * dx_m + dy_m * dy_m, limit_sq = limit_m * limit_m;
  if (sq < limit_sq * (1.0 - 1e-12)) return true;
  if (sq > limit_sq * (1.0 + 1e-12)) return false;
  return std::hypot(dx_m, dy_m) <= limit_m;
}

bool fix_within(const FitTolerance& tol, const Knot& a, const Segment& s, const LocalFix& f) {
  const Vec3 at_m = a.position_m + displacement_after(s, f.t_s - a.t_s);
  return std::abs(at_m.z - f.position_m.z) <= tol.vertical_m &&
         within_distance(at_m.x - f.position_m.x, at_m.y - f.position_m.y, tol.horizontal_m);
}

// Between two fixes more than kSparseGapS apart the path stays within the vertical tolerance of
// them: checked every second, but at most kGapSamples times (a gap of years, a mistyped date,
// would otherwise be checked for ever).
bool gap_within(const FitTolerance& tol, const Knot& a, const Segment& s, double t0_s, double z0_m, const LocalFix& f) {
  const double lo_m = std::min(z0_m, f.position_m.z) - tol.vertical_m;
  const double hi_m = std::max(z0_m, f.position_m.z) + tol.vertical_m;
  const double gap_s = f.t_s - t0_s;
  const bool every_second = gap_s <= double(kGapSamples);
  const long samples = every_second ? long(std::ceil(gap_s)) - 1 : kGapSamples;
  for (long k = 1; k <= samples; ++k) {
    const double t = every_second ? t0_s + double(k) : t0_s + gap_s * double(k) / double(samples + 1);
    const double z_m = a.position_m.z + displacement_after(s, t - a.t_s).z;
    if (z_m < lo_m || z_m > hi_m) return false;
  }
  return true;
}

}  // namespace

bool within_tolerance(const FitInput& in, const Knot& a, int j, const Segment& s) {
  const FitTolerance tol = maneuver_tolerance(in, a);
  // The last fix first, where a path that drifts is furthest off: a miss there is found at once
  // (the answer is the same: every fix must be within).
  if (j > a.fix && !fix_within(tol, a, s, in.fixes[std::size_t(j)])) return false;
  double z_before_m = in.fixes[std::size_t(a.fix)].position_m.z;
  double t_before_s = a.t_s;
  for (int i = a.fix + 1; i <= j; ++i) {
    const LocalFix& f = in.fixes[std::size_t(i)];
    if (!fix_within(tol, a, s, f)) return false;
    if (f.t_s - t_before_s > kSparseGapS && !gap_within(tol, a, s, t_before_s, z_before_m, f)) return false;
    z_before_m = f.position_m.z;
    t_before_s = f.t_s;
  }
  return true;
}

bool within_tolerance_sampled(const FitInput& in, const Knot& a, int j, const Segment& s, int stride) {
  const FitTolerance tol = maneuver_tolerance(in, a);
  if (!fix_within(tol, a, s, in.fixes[std::size_t(j)])) return false;  // where a path that drifts is furthest off
  for (int i = j - stride; i > a.fix; i -= stride)
    if (!fix_within(tol, a, s, in.fixes[std::size_t(i)])) return false;
  return true;
}

}  // namespace gyropanel::interop::fit
