// The fit of a maneuver table to a track. The table's profiles are piecewise linear in time
// (speed, climb rate, heading), so the path is fixed by the rows: each row is the end of one
// maneuver and the start of the next. The fit walks the track from its first fix and makes
// each maneuver as long as it can:
//   - a maneuver from the last row to fix j gets the end values that fit the fixes in between
//     best, refitting the last row's values with it (least squares over both maneuvers, with
//     the end fix weighted up so that the next maneuver starts near the track, and a weak
//     pull towards the track's smoothed velocity so that short maneuvers over noise do not
//     swing);
//   - it is kept when the exact scheme's path, flown from the last row's simulated state with
//     the values rounded as the table writes them, passes within the tolerance of every fix;
//   - the longest such maneuver is found by doubling, then bisection.
// Drift cannot build up: every maneuver starts from where the simulation is, not from the
// track, and its end is fitted to the track.
#include "gyropanel/interop/track_fit.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/interop/fit_notes.hpp"
#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/local_frame.hpp"
#include "gyropanel/interop/track_smoothing.hpp"
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/table_writer.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop {
namespace {

using fit::displacement_after;
using fit::Knot;
using fit::rounded;
using fit::segment_between;
using fit::SmoothedVelocity;

constexpr double kTwoPi = 2.0 * units::kPi;
constexpr int kMaxFittedFixes = 24;  // fixes per maneuver a least-squares fit uses (evenly spread)
// The new row's own fix counts this much more (in the residual): the next window starts from
// that row, and starting near the track lets it reach further (the glider: 544 maneuvers, 669
// without).
constexpr double kEndWeight = 3.0;
constexpr double kPriorSpeedWeight = 2.0;       // metres of residual per m/s off the smoothed speed
constexpr double kPriorHeadingWeight = 5.0;     // metres per radian
constexpr double kPriorClimbWeight = 2.0;       // metres per m/s
constexpr double kMinFieldElevationM = -500.0;  // validate_environment's range
constexpr double kMaxFieldElevationM = 9000.0;
constexpr double kPinWeight = 1e6;  // a prior this strong holds a value where it is

// The window the fit works on: the last row that stays as it is (none at the start of the
// track), the row after it, whose values are fitted again, and the new row at fix `end_fix`.
// Refitting the middle row lets each row's values serve both of its maneuvers, so the end of
// one maneuver is never left where the next one cannot start from (that would ring).
struct Window {
  const Knot* fixed = nullptr;  // row k-1
  Knot middle;                  // row k: its values are refitted, its position follows
  int end_fix = 0;              // row k+1 is at this fix
};

// The fitted values of rows k and k+1, in SI units, not yet rounded.
struct WindowValues {
  double v_mid_mps, h_mid_rad, vz_mid_mps;
  double v_end_mps, h_end_rad, vz_end_mps;
};

class Fitter {
 public:
  Fitter(const std::vector<LocalFix>& fixes, const FitTolerance& tolerance)
      : fixes_(fixes), tolerance_(tolerance), prior_(fit::smooth_velocity(fixes)) {}

  std::vector<Knot> fit() {
    std::vector<Knot> knots{start_knot()};
    const int last = int(fixes_.size()) - 1;
    while (knots.back().fix < last) {
      const Knot* fixed = knots.size() >= 2 ? &knots[knots.size() - 2] : nullptr;
      auto [middle, end] = longest_maneuver(fixed, knots.back());
      knots.back() = middle;
      knots.push_back(end);
    }
    return knots;
  }

 private:
  struct Try {
    Knot middle, end;
    bool within = false;
  };

  Knot start_knot() const {
    Knot k;
    k.values = rounded(prior_.v_hor_mps[0], prior_.v_vert_mps[0], prior_.course_rad[0]);
    return k;
  }

  std::pair<Knot, Knot> longest_maneuver(const Knot* fixed, const Knot& middle) {
    const int last = int(fixes_.size()) - 1;
    Try best = try_window({fixed, middle, middle.fix + 1}, 1.0);
    if (!best.within) {
      // Even the next fix alone is off: keep the middle row as it was (its maneuver was
      // within) and fit the next fix without the pull to the smoothed velocity.
      const Try pinned = try_window({fixed, middle, middle.fix + 1}, 0.01, true);
      return pinned.within ? std::pair{pinned.middle, pinned.end} : std::pair{best.middle, best.end};
    }
    int good = middle.fix + 1;
    int bad = -1;
    // Start from the length of the maneuver before: neighbours are alike.
    int step = std::max(2, fixed ? middle.fix - fixed->fix : 2);
    for (; good < last; step *= 2) {
      const int j = std::min(middle.fix + step, last);
      Try t = try_window({fixed, middle, j}, 1.0);
      if (!t.within) {
        bad = j;
        break;
      }
      best = t;
      good = j;
    }
    while (bad > good + 1) {
      const int mid = good + (bad - good) / 2;
      Try t = try_window({fixed, middle, mid}, 1.0);
      if (t.within) {
        best = t;
        good = mid;
      } else {
        bad = mid;
      }
    }
    return {best.middle, best.end};
  }

  // The fixes a least-squares fit of (from, to] uses: all, or kMaxFittedFixes spread evenly.
  void add_fitted_fixes(int from, int to, std::vector<int>& idx) const {
    const int count = to - from;
    const int used = std::min(count, kMaxFittedFixes);
    for (int k = 1; k <= used; ++k) idx.push_back(from + int(std::lround(double(k) * count / used)));
  }

  double first_s(const Window& w) const { return w.fixed ? w.fixed->t_s : 0.0; }

  Try try_window(const Window& w, double prior_scale, bool pin_middle = false) const {
    const WindowValues v = fit_values(w, prior_scale, pin_middle);
    Try t;
    t.middle = w.middle;
    t.middle.values = rounded(v.v_mid_mps, v.vz_mid_mps, v.h_mid_rad);
    t.end.fix = w.end_fix;
    t.end.t_s = fixes_[std::size_t(w.end_fix)].t_s;
    t.end.values = rounded(v.v_end_mps, v.vz_end_mps, v.h_end_rad);
    bool within = true;
    if (pin_middle) t.middle.values = w.middle.values;
    if (w.fixed) {
      const Segment a = segment_between(w.fixed->values, t.middle.values, w.middle.t_s - w.fixed->t_s);
      t.middle.position_m = w.fixed->position_m + integrate_exact(a).displacement_m;
      within = within_tolerance(*w.fixed, w.middle.fix, a);
    }
    const Segment b = segment_between(t.middle.values, t.end.values, t.end.t_s - w.middle.t_s);
    t.end.position_m = t.middle.position_m + integrate_exact(b).displacement_m;
    t.within = within && within_tolerance(t.middle, w.end_fix, b);
    return t;
  }

  WindowValues fit_values(const Window& w, double prior_scale, bool pin_middle) const {
    const std::size_t k = std::size_t(w.middle.fix);
    const std::size_t j = std::size_t(w.end_fix);
    WindowValues v;
    v.v_mid_mps = prior_.v_hor_mps[k];
    v.h_mid_rad = units::deg_to_rad(w.middle.values.heading_deg);
    v.h_mid_rad += std::remainder(prior_.course_rad[k] - v.h_mid_rad, kTwoPi);  // the branch it is on
    v.v_end_mps = prior_.v_hor_mps[j];
    v.h_end_rad = v.h_mid_rad + prior_.course_rad[j] - prior_.course_rad[k];
    if (pin_middle) {
      v.v_mid_mps = w.middle.values.v_hor_mps;
      v.h_mid_rad = units::deg_to_rad(w.middle.values.heading_deg);
      v.vz_mid_mps = w.middle.values.v_vert_mps;
    }
    std::vector<int> before, after;
    if (w.fixed) add_fitted_fixes(w.fixed->fix, w.middle.fix, before);
    add_fitted_fixes(w.middle.fix, w.end_fix, after);
    fit_horizontal(w, before, after, prior_scale, pin_middle, v);
    fit_vertical(w, before, after, prior_scale, pin_middle, v);
    return v;
  }

  // Where the simulation is at fix i, horizontally, for the window's values p = (v_mid, h_mid,
  // v_end, h_end); fixes before the middle row lie in the maneuver from the fixed row.
  struct Horizontal {
    double x, y;  // metres north and east
  };
  Horizontal horizontal_at(const Window& w, const double p[4], int i, const Horizontal& middle_xy) const {
    const LocalFix& f = fixes_[std::size_t(i)];
    if (i <= w.middle.fix) {
      const Segment a{w.fixed->values.v_hor_mps,  p[0], 0.0, 0.0, units::deg_to_rad(w.fixed->values.heading_deg), p[1],
                      w.middle.t_s - w.fixed->t_s};
      const Vec3 d = displacement_after(a, f.t_s - w.fixed->t_s).displacement_m;
      return {w.fixed->position_m.x + d.x, w.fixed->position_m.y + d.y};
    }
    const Segment b{p[0], p[2], 0.0, 0.0, p[1], p[3], fixes_[std::size_t(w.end_fix)].t_s - w.middle.t_s};
    const Vec3 d = displacement_after(b, f.t_s - w.middle.t_s).displacement_m;
    return {middle_xy.x + d.x, middle_xy.y + d.y};
  }

  Horizontal middle_at(const Window& w, const double p[4]) const {
    if (!w.fixed) return {0.0, 0.0};
    const Segment a{w.fixed->values.v_hor_mps,  p[0], 0.0, 0.0, units::deg_to_rad(w.fixed->values.heading_deg), p[1],
                    w.middle.t_s - w.fixed->t_s};
    const Vec3 d = integrate_exact(a).displacement_m;
    return {w.fixed->position_m.x + d.x, w.fixed->position_m.y + d.y};
  }

  // The fixes a horizontal fit uses, before and after the middle row, and their residuals
  // (metres north and east, the end fix weighted up) for the window's values p.
  void horizontal_residuals(const Window& w, const std::vector<int>& idx, const double p[4],
                            std::vector<double>& r) const {
    const Horizontal m = middle_at(w, p);
    for (std::size_t n = 0; n < idx.size(); ++n) {
      const Horizontal h = horizontal_at(w, p, idx[n], m);
      const double sw = idx[n] == w.end_fix ? kEndWeight : 1.0;
      r[2 * n] = sw * (h.x - fixes_[std::size_t(idx[n])].position_m.x);
      r[2 * n + 1] = sw * (h.y - fixes_[std::size_t(idx[n])].position_m.y);
    }
  }

  // One Gauss-Newton step's normal equations a delta = g, from the Jacobian's columns and the
  // residuals r0, with the prior's pull towards `prior`.
  static void normal_equations(const std::vector<double>& jac, const std::vector<double>& r0, const double weight[4],
                               const double p[4], const double prior[4], double a[4][4], double g[4]) {
    for (int c = 0; c < 4; ++c) {
      const double* jc = &jac[std::size_t(c) * r0.size()];
      for (int e = c; e < 4; ++e) {
        const double* je = &jac[std::size_t(e) * r0.size()];
        double sum = 0;
        for (std::size_t n = 0; n < r0.size(); ++n) sum += jc[n] * je[n];
        a[c][e] = sum;
        a[e][c] = sum;
      }
      double sum = 0;
      for (std::size_t n = 0; n < r0.size(); ++n) sum += jc[n] * r0[n];
      g[c] = sum + weight[c] * weight[c] * (p[c] - prior[c]);
      a[c][c] += weight[c] * weight[c] + 1e-9;
    }
  }

  // Gauss-Newton on the two rows' speeds and headings (Jacobian by differences), from the
  // track's smoothed values, which a weak prior also pulls towards.
  void fit_horizontal(const Window& w, const std::vector<int>& before, const std::vector<int>& after,
                      double prior_scale, bool pin_middle, WindowValues& v) const {
    double p[4] = {v.v_mid_mps, v.h_mid_rad, v.v_end_mps, v.h_end_rad};
    const double prior[4] = {p[0], p[1], p[2], p[3]};
    const double mid_scale = pin_middle ? kPinWeight : prior_scale;
    const double weight[4] = {kPriorSpeedWeight * mid_scale, kPriorHeadingWeight * mid_scale,
                              kPriorSpeedWeight * prior_scale, kPriorHeadingWeight * prior_scale};
    const double step[4] = {1e-4, 1e-6, 1e-4, 1e-6};
    std::vector<int> idx = before;
    idx.insert(idx.end(), after.begin(), after.end());
    std::vector<double> r0(2 * idx.size()), r1(2 * idx.size()), jac(4 * 2 * idx.size());
    for (int iteration = 0; iteration < 6; ++iteration) {
      horizontal_residuals(w, idx, p, r0);
      for (int c = 0; c < 4; ++c) {
        double q[4] = {p[0], p[1], p[2], p[3]};
        q[c] += step[c];
        horizontal_residuals(w, idx, q, r1);
        for (std::size_t n = 0; n < r0.size(); ++n) jac[std::size_t(c) * r0.size() + n] = (r1[n] - r0[n]) / step[c];
      }
      double a[4][4] = {};
      double g[4] = {};
      normal_equations(jac, r0, weight, p, prior, a, g);
      double delta[4];
      if (!solve4(a, g, delta)) break;
      // A step is at most a quarter turn: the linearisation holds no further.
      const double turn = std::max(std::abs(delta[1]), std::abs(delta[3]));
      const double scale = turn > units::kPi / 2 ? (units::kPi / 2) / turn : 1.0;
      for (int c = 0; c < 4; ++c) p[c] -= delta[c] * scale;
      p[0] = std::max(0.0, p[0]);
      p[2] = std::max(0.0, p[2]);
      if (std::abs(delta[0]) + std::abs(delta[2]) < 1e-4 && std::abs(delta[1]) + std::abs(delta[3]) < 1e-7) break;
    }
    for (const double value : p)
      if (!std::isfinite(value)) return;  // diverged: keep the track's own values
    v.v_mid_mps = p[0];
    v.h_mid_rad = p[1];
    v.v_end_mps = p[2];
    v.h_end_rad = p[3];
  }

  // Gaussian elimination with partial pivoting on a 4x4 system a x = b.
  static bool solve4(double a[4][4], double b[4], double x[4]) {
    for (int c = 0; c < 4; ++c) {
      int pivot = c;
      for (int r = c + 1; r < 4; ++r)
        if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
      if (!(std::abs(a[pivot][c]) > 0)) return false;
      std::swap(a[c], a[pivot]);
      std::swap(b[c], b[pivot]);
      for (int r = c + 1; r < 4; ++r) {
        const double f = a[r][c] / a[c][c];
        for (int e = c; e < 4; ++e) a[r][e] -= f * a[c][e];
        b[r] -= f * b[c];
      }
    }
    for (int c = 3; c >= 0; --c) {
      double sum = b[c];
      for (int e = c + 1; e < 4; ++e) sum -= a[c][e] * x[e];
      x[c] = sum / a[c][c];
    }
    return true;
  }

  // The climb rates of the two rows: z is linear in them, so least squares in closed form.
  void fit_vertical(const Window& w, const std::vector<int>& before, const std::vector<int>& after, double prior_scale,
                    bool pin_middle, WindowValues& v) const {
    const double wz = kPriorClimbWeight * prior_scale;
    const double wz_mid = kPriorClimbWeight * (pin_middle ? kPinWeight : prior_scale);
    const double prior_mid = pin_middle ? w.middle.values.v_vert_mps : prior_.v_vert_mps[std::size_t(w.middle.fix)];
    const double prior_end = prior_.v_vert_mps[std::size_t(w.end_fix)];
    // Normal equations of rows z_i - base = c_mid vz_mid + c_end vz_end.
    double s11 = wz_mid * wz_mid, s12 = 0, s22 = wz * wz, b1 = wz_mid * wz_mid * prior_mid, b2 = wz * wz * prior_end;
    const auto add = [&](double c1, double c2, double rest) {
      s11 += c1 * c1;
      s12 += c1 * c2;
      s22 += c2 * c2;
      b1 += c1 * rest;
      b2 += c2 * rest;
    };
    const double t_b = fixes_[std::size_t(w.end_fix)].t_s - w.middle.t_s;
    double base_mid = 0.0, c_mid_of_mid = 0.0;  // z of the middle row = base_mid + c_mid_of_mid vz_mid
    if (w.fixed) {
      const double t_a = w.middle.t_s - w.fixed->t_s, c = w.fixed->values.v_vert_mps;
      for (int i : before) {
        const double tau = fixes_[std::size_t(i)].t_s - w.fixed->t_s, g = tau * tau / (2.0 * t_a);
        add(g, 0.0, fixes_[std::size_t(i)].position_m.z - (w.fixed->position_m.z + c * tau - c * g));
      }
      base_mid = w.fixed->position_m.z + c * t_a / 2.0;
      c_mid_of_mid = t_a / 2.0;
    }
    for (int i : after) {
      const double tau = fixes_[std::size_t(i)].t_s - w.middle.t_s, g = tau * tau / (2.0 * t_b);
      const double sw = i == w.end_fix ? kEndWeight : 1.0;
      add(sw * (c_mid_of_mid + tau - g), sw * g, sw * (fixes_[std::size_t(i)].position_m.z - base_mid));
    }
    const double det = s11 * s22 - s12 * s12;
    const double vz_mid = (b1 * s22 - b2 * s12) / det, vz_end = (s11 * b2 - s12 * b1) / det;
    // Singular in all but name (fixes centuries apart): keep the track's own rates.
    const bool usable = det > 1e-12 * s11 * s22 && std::isfinite(vz_mid) && std::isfinite(vz_end);
    v.vz_mid_mps = usable ? vz_mid : prior_mid;
    v.vz_end_mps = usable ? vz_end : prior_end;
  }

  bool within_tolerance(const Knot& a, int j, const Segment& s) const {
    for (int i = a.fix + 1; i <= j; ++i) {
      const LocalFix& f = fixes_[std::size_t(i)];
      const Vec3 at_m = a.position_m + displacement_after(s, f.t_s - a.t_s).displacement_m;
      if (std::abs(at_m.z - f.position_m.z) > tolerance_.vertical_m) return false;
      if (std::hypot(at_m.x - f.position_m.x, at_m.y - f.position_m.y) > tolerance_.horizontal_m) return false;
    }
    return true;
  }

  const std::vector<LocalFix>& fixes_;
  FitTolerance tolerance_;
  SmoothedVelocity prior_;
};

}  // namespace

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
  const double elevation_m = std::clamp(still_elevation_m, kMinFieldElevationM, kMaxFieldElevationM);
  for (std::size_t i = 0; i < fixes.size(); ++i) fit.fixes[i].position_m.z = fixes[i].altitude_msl_m - elevation_m;

  fit.plan = fit::plan_of(Fitter(fit.fixes, tolerance).fit());
  fit.plan.settings.environment.origin_lat_deg = first.lat_deg;
  fit.plan.settings.environment.origin_lon_deg = first.lon_deg;
  fit.plan.settings.environment.field_elevation_m = round_to_3_decimals(elevation_m);
  fit.plan.settings.start_time_unix_ms = first.time_unix_ms;
  // The fixes measured against the field elevation the table says.
  for (std::size_t i = 0; i < fixes.size(); ++i)
    fit.fixes[i].position_m.z = fixes[i].altitude_msl_m - fit.plan.settings.environment.field_elevation_m;
  fit.deviation = measure_deviation(fit.plan, fit.fixes, tolerance);
  return fit;
}

}  // namespace gyropanel::interop
