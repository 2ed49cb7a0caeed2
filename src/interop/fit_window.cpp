// One window of the track fit's final adjustment (fit_window.hpp): the rows' speeds, headings
// and climb rates fitted at once by Levenberg-Marquardt on the residuals of the path (flown by
// the exact scheme from the row before the window) at the fixes of their maneuvers, in
// tolerances, and on where the path reaches the row after the window (weighed heavily: the
// rest of the table then flies as it did).
#include "gyropanel/interop/fit_window.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

constexpr int kMaxFixesPerManeuver = 24;  // fitted (evenly spread); every fix is checked after
constexpr int kIterations = 16;
constexpr int kDampingTries = 6;
// The row after the window: its position off by a tolerance weighs as this many fixes off by one.
constexpr double kPinWeight = 30.0;
constexpr double kBarrierAt = 0.9;  // of the tolerance
// A pull towards the rows' values before the adjustment: a change by these (speed m/s, heading
// rad, climb rate m/s) weighs as one fix a tolerance off, the heading's scaled up with the
// row's speed beyond kPriorSpeedMps. It keeps the values that the fixes hardly fix where they
// were (the heading of a row standing still, whose speed is 0).
constexpr double kPriorScale[3] = {100.0, 10.0 * units::kPi / 180.0, 50.0};
constexpr double kPriorSpeedMps = 3.0;
// Forward differences: speed (m/s), heading (rad), climb rate (m/s).
constexpr double kSteps[3] = {1e-4, 1e-7, 1e-4};

// The rows a window flies: the one before it (unless the window starts at the first row), the
// free rows, and the row after it (unless the window ends at the last row), whose position the
// path must reach.
struct Window {
  std::vector<Knot> knots;
  std::size_t first_free = 0, last_free = 0;  // in knots
  bool pinned = false;
  std::vector<std::vector<int>> fitted;   // per maneuver (knots[m - 1] to knots[m]), its fixes fitted
  std::vector<std::size_t> first_fitted;  // of maneuver m among all fitted fixes (one more: their count)
  std::vector<double> start;              // the free rows' values before the adjustment
};

std::vector<double> params_of(const Window& w) {
  std::vector<double> x;
  for (std::size_t k = w.first_free; k <= w.last_free; ++k) {
    const RowValues& v = w.knots[k].values;
    x.insert(x.end(), {v.v_hor_mps, units::deg_to_rad(v.heading_deg), v.v_vert_mps});
  }
  return x;
}

Window window_of(const std::vector<Knot>& all, std::size_t first, std::size_t last) {
  Window w;
  const std::size_t from = first == 0 ? 0 : first - 1, to = std::min(last + 1, all.size() - 1);
  w.knots.assign(all.begin() + std::ptrdiff_t(from), all.begin() + std::ptrdiff_t(to) + 1);
  w.first_free = first - from;
  w.last_free = last - from;
  w.pinned = to > last;
  w.fitted.resize(w.knots.size());
  for (std::size_t m = 1; m < w.knots.size(); ++m) {
    const int a = w.knots[m - 1].fix, count = w.knots[m].fix - a, used = std::min(count, kMaxFixesPerManeuver);
    for (int k = 1; k <= used; ++k) w.fitted[m].push_back(a + int(std::lround(double(k) * count / used)));
  }
  w.first_fitted.assign(w.knots.size() + 1, 0);
  for (std::size_t m = 1; m < w.knots.size(); ++m) w.first_fitted[m + 1] = w.first_fitted[m] + w.fitted[m].size();
  w.start = params_of(w);
  return w;
}

void set_params(Window& w, const std::vector<double>& x) {
  for (std::size_t k = w.first_free, n = 0; k <= w.last_free; ++k, n += 3)
    w.knots[k].values = RowValues{std::max(0.0, x[n]), x[n + 2], units::rad_to_deg(x[n + 1])};
}

// A residual of n tolerances (n_sq its square) is weighed by this: about 1 well inside the
// tolerance, and steeply more from kBarrierAt on (its square is n^2 (1 + (n / kBarrierAt)^6)), so
// that the least squares keep every fix inside (the tolerance is on the farthest fix).
double barrier(double n_sq) {
  const double u = n_sq / (kBarrierAt * kBarrierAt);
  return std::sqrt(1.0 + u * u * u);
}

// Where the path of a window is: at each of its rows, and against each fitted fix (path - fix),
// with the moments of the headings it was flown with to each (model/segment.hpp).
struct Flight {
  std::vector<Vec3> at_m;
  std::vector<Vec3> off_m;                     // maneuver by maneuver, from Window::first_fitted
  std::vector<HeadingMoments> moments, whole;  // to each fitted fix; of each maneuver
};

// What changed since the flight before: anything, a speed alone (the headings' moments are the
// same), or a climb rate alone (the horizontal path is the same).
enum class Change { Any, Speed, Climb };

// Flies maneuvers m0 .. m1 of the window (from the path at row m0 - 1), as its rows' values are.
void fly(const FitInput& in, const Window& w, std::size_t m0, std::size_t m1, Flight& f, Change change = Change::Any) {
  for (std::size_t m = m0; m <= m1; ++m) {
    const Knot& a = w.knots[m - 1];
    const Segment s = segment_between(a.values, w.knots[m].values, w.knots[m].t_s - a.t_s);
    for (std::size_t k = 0, n = w.first_fitted[m]; k < w.fitted[m].size(); ++k, ++n) {
      const LocalFix& fix = in.fixes[std::size_t(w.fitted[m][k])];
      const Segment part = first_part(s, fix.t_s - a.t_s);
      if (change == Change::Any) f.moments[n] = heading_moments(part);
      const Vec3 at_m = f.at_m[m - 1] + exact_displacement(part, f.moments[n]);
      if (change == Change::Climb)
        f.off_m[n].z = at_m.z - fix.position_m.z;
      else
        f.off_m[n] = at_m - fix.position_m;
    }
    if (change == Change::Any) f.whole[m] = heading_moments(s);
    const Vec3 end_m = f.at_m[m - 1] + exact_displacement(s, f.whole[m]);
    if (change == Change::Climb)
      f.at_m[m].z = end_m.z;
    else
      f.at_m[m] = end_m;
  }
}

Flight flight_of(const FitInput& in, const Window& w) {
  const std::size_t fitted = w.first_fitted.back();
  Flight f{std::vector<Vec3>(w.knots.size()), std::vector<Vec3>(fitted), std::vector<HeadingMoments>(fitted),
           std::vector<HeadingMoments>(w.knots.size())};
  f.at_m[0] = w.knots[0].position_m;
  if (w.knots.size() > 1) fly(in, w, 1, w.knots.size() - 1, f);
  return f;
}

// The flight with the free row k's values changed (in w.knots; `change` says which): the
// maneuvers to and from it flown again, and those after it moved with where the second of them
// ends (their shapes are the same).
Flight flight_changed_at(const FitInput& in, const Window& w, const Flight& before, std::size_t k, Change change) {
  Flight f = before;
  const std::size_t m0 = std::max<std::size_t>(k, 1), m1 = std::min(k + 1, w.knots.size() - 1);
  fly(in, w, m0, m1, f, change);
  const Vec3 moved_m = f.at_m[m1] - before.at_m[m1];
  for (std::size_t m = m1 + 1; m < w.knots.size(); ++m) f.at_m[m] += moved_m;
  for (std::size_t n = w.first_fitted[m1 + 1]; n < f.off_m.size(); ++n) f.off_m[n] += moved_m;
  return f;
}

// The residuals, in tolerances: the flight's at the fitted fixes (weighed by the barrier), the
// pull towards the rows' values before (x: the free rows'), and the pinned row's position.
// `same` (when given): the residuals of a flight whose first `same_fixes` fitted fixes are where
// they are in f, taken from it as they are.
void window_residuals(const FitInput& in, const Window& w, const Flight& f, const std::vector<double>& x,
                      std::vector<double>& r, const std::vector<double>* same = nullptr, std::size_t same_fixes = 0) {
  r.clear();
  if (same) r.assign(same->begin(), same->begin() + std::ptrdiff_t(3 * same_fixes));
  const double h = std::max(in.tolerance.horizontal_m, 1e-6), v = std::max(in.tolerance.vertical_m, 1e-6);
  for (std::size_t n = same ? same_fixes : 0; n < f.off_m.size(); ++n) {
    const Vec3& d = f.off_m[n];
    const double gh = barrier((d.x * d.x + d.y * d.y) / (h * h)), gv = barrier(d.z * d.z / (v * v));
    r.insert(r.end(), {gh * d.x / h, gh * d.y / h, gv * d.z / v});
  }
  for (std::size_t p = 0; p < x.size(); p += 3) {
    const double heading_scale = kPriorScale[1] * std::max(1.0, w.start[p] / kPriorSpeedMps);
    r.insert(r.end(), {(x[p] - w.start[p]) / kPriorScale[0], (x[p + 1] - w.start[p + 1]) / heading_scale,
                       (x[p + 2] - w.start[p + 2]) / kPriorScale[2]});
  }
  if (!w.pinned) return;
  const Vec3 d = (f.at_m.back() - w.knots.back().position_m) * kPinWeight;
  r.insert(r.end(), {d.x / h, d.y / h, d.z / v});
}

// The residuals with the free rows' values x (left in w.knots), and their flight.
Flight window_residuals(const FitInput& in, Window& w, const std::vector<double>& x, std::vector<double>& r) {
  set_params(w, x);
  Flight f = flight_of(in, w);
  window_residuals(in, w, f, x, r);
  return f;
}

double sum_of_squares(const std::vector<double>& r) {
  double s = 0;
  for (const double e : r) s += e * e;
  return s;
}

// Solves a x = b in place (a symmetric positive definite, n x n, row-major) by Cholesky; false
// when it is not.
bool solve_spd(std::vector<double> a, std::vector<double>& b, std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k = 0; k < j; ++k) a[j * n + j] -= a[j * n + k] * a[j * n + k];
    if (!(a[j * n + j] > 0)) return false;
    a[j * n + j] = std::sqrt(a[j * n + j]);
    for (std::size_t i = j + 1; i < n; ++i) {
      for (std::size_t k = 0; k < j; ++k) a[i * n + j] -= a[i * n + k] * a[j * n + k];
      a[i * n + j] /= a[j * n + j];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {  // forward, then back substitution
    for (std::size_t k = 0; k < i; ++k) b[i] -= a[i * n + k] * b[k];
    b[i] /= a[i * n + i];
  }
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t k = i + 1; k < n; ++k) b[i] -= a[k * n + i] * b[k];
    b[i] /= a[i * n + i];
  }
  return true;
}

// The normal equations of the residuals r at x: jt j (n x n) and -jt r.
void normal_equations(const FitInput& in, Window& w, const std::vector<double>& x, const Flight& flight,
                      const std::vector<double>& r, std::vector<double>& jtj, std::vector<double>& g) {
  const std::size_t n = x.size(), m = r.size();
  std::vector<double> jac(n * m), rp;
  for (std::size_t p = 0; p < n; ++p) {
    std::vector<double> xp = x;
    xp[p] += kSteps[p % 3];
    set_params(w, xp);
    const Change change = p % 3 == 0 ? Change::Speed : p % 3 == 2 ? Change::Climb : Change::Any;
    // The fixes before the maneuver to the row changed are where they were.
    const std::size_t k = w.first_free + p / 3, unchanged = w.first_fitted[std::max<std::size_t>(k, 1)];
    window_residuals(in, w, flight_changed_at(in, w, flight, k, change), xp, rp, &r, unchanged);
    for (std::size_t e = 0; e < m; ++e) jac[p * m + e] = (rp[e] - r[e]) / kSteps[p % 3];
  }
  set_params(w, x);
  // A row's values change nothing before the maneuver to it: its column of the Jacobian is 0
  // up to there, and the sums leave those terms out (adding 0 to them changes no bit, while
  // every term is finite).
  const bool finite = std::all_of(jac.begin(), jac.end(), [](double v) { return std::isfinite(v); }) &&
                      std::all_of(r.begin(), r.end(), [](double v) { return std::isfinite(v); });
  std::vector<std::size_t> lo(n, 0);
  for (std::size_t p = 0; p < n && finite; ++p)
    while (lo[p] < m && jac[p * m + lo[p]] == 0.0) ++lo[p];
  jtj.assign(n * n, 0.0);
  g.assign(n, 0.0);
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t q = 0; q <= p; ++q) {
      double s = 0;
      for (std::size_t e = std::max(lo[p], lo[q]); e < m; ++e) s += jac[p * m + e] * jac[q * m + e];
      jtj[p * n + q] = jtj[q * n + p] = s;
    }
    for (std::size_t e = lo[p]; e < m; ++e) g[p] -= jac[p * m + e] * r[e];
  }
}

// Levenberg-Marquardt from the window's values; the window left with the best found. Gives how
// far that is from the fitted fixes, at the farthest, in tolerances.
double fit_window(const FitInput& in, Window& w) {
  std::vector<double> x = params_of(w), r, jtj, g, trial_r;
  Flight flight = window_residuals(in, w, x, r);
  double cost = sum_of_squares(r), lambda = 1e-3;
  const std::size_t n = x.size();
  for (int it = 0; it < kIterations; ++it) {
    normal_equations(in, w, x, flight, r, jtj, g);
    bool better = false;
    for (int tries = 0; tries < kDampingTries && !better; ++tries, lambda *= 10) {
      std::vector<double> a = jtj, step = g;
      for (std::size_t p = 0; p < n; ++p) a[p * n + p] += lambda * jtj[p * n + p] + 1e-12;
      if (!solve_spd(a, step, n)) continue;
      std::vector<double> trial = x;
      for (std::size_t p = 0; p < n; ++p) trial[p] += step[p];
      Flight trial_flight = window_residuals(in, w, trial, trial_r);
      const double c = sum_of_squares(trial_r);
      if (!(c < cost)) continue;
      better = true;
      const bool converged = cost - c < 1e-9 * cost;
      x = trial, r = trial_r, cost = c, flight = std::move(trial_flight);
      lambda = std::max(1e-9, lambda / 100);
      if (converged) it = kIterations;
    }
    if (!better) break;
  }
  set_params(w, x);
  double farthest = 0;
  for (const Vec3& d : flight.off_m)
    farthest = std::max({farthest, std::hypot(d.x, d.y) / std::max(in.tolerance.horizontal_m, 1e-6),
                         std::abs(d.z) / std::max(in.tolerance.vertical_m, 1e-6)});
  return farthest;
}

}  // namespace

WindowFit fit_window_values(const FitInput& in, const std::vector<Knot>& knots, std::size_t first, std::size_t last) {
  Window w = window_of(knots, first, last);
  WindowFit fit;
  fit.farthest = fit_window(in, w);
  for (std::size_t k = w.first_free; k <= w.last_free; ++k) fit.values.push_back(w.knots[k].values);
  return fit;
}

}  // namespace gyropanel::interop::fit
