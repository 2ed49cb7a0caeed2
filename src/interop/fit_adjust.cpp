// The rows' final adjustment and the merges it allows (fit_adjust.hpp). A window of rows is
// fitted at once: their speeds, headings and climb rates, by Levenberg-Marquardt on the
// residuals of the path (flown by the exact scheme from the row before the window) at the fixes
// of their maneuvers, in tolerances, and on where the path reaches the row after the window
// (weighed heavily: the rest of the table then flies as it did).
#include "gyropanel/interop/fit_adjust.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/interop/fit_merge.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

constexpr int kMaxFixesPerManeuver = 24;  // fitted (evenly spread); every fix is checked after
constexpr int kIterations = 10;
constexpr int kDampingTries = 6;
// The row after the window: its position off by a tolerance weighs as this many fixes off by one.
constexpr double kPinWeight = 30.0;
constexpr double kBarrierAt = 0.9;  // of the tolerance
// Forward differences: speed (m/s), heading (rad), climb rate (m/s).
constexpr double kSteps[3] = {1e-4, 1e-7, 1e-4};

// The rows a window flies: the one before it (unless the window starts at the first row), the
// free rows, and the row after it (unless the window ends at the last row), whose position the
// path must reach.
struct Window {
  std::vector<Knot> knots;
  std::size_t first_free = 0, last_free = 0;  // in knots
  bool pinned = false;
  std::vector<std::vector<int>> fitted;  // per maneuver (knots[m - 1] to knots[m]), its fixes fitted
};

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
  return w;
}

std::vector<double> params_of(const Window& w) {
  std::vector<double> x;
  for (std::size_t k = w.first_free; k <= w.last_free; ++k) {
    const RowValues& v = w.knots[k].values;
    x.insert(x.end(), {v.v_hor_mps, units::deg_to_rad(v.heading_deg), v.v_vert_mps});
  }
  return x;
}

void set_params(Window& w, const std::vector<double>& x) {
  for (std::size_t k = w.first_free, n = 0; k <= w.last_free; ++k, n += 3)
    w.knots[k].values = RowValues{std::max(0.0, x[n]), x[n + 2], units::rad_to_deg(x[n + 1])};
}

// A residual of n tolerances (n_sq its square) is weighed by this: about 1 well inside the
// tolerance, and steeply more from kBarrierAt on (its square is n^2 + (n / kBarrierAt)^8), so
// that the least squares keep every fix inside (the tolerance is on the farthest fix).
double barrier(double n_sq) {
  const double u = n_sq / (kBarrierAt * kBarrierAt);
  return std::sqrt(1.0 + u * u * u);
}

// The residuals of the path with the free rows' values x, in tolerances.
void residuals(const FitInput& in, Window& w, const std::vector<double>& x, std::vector<double>& r) {
  set_params(w, x);
  r.clear();
  const double h = std::max(in.tolerance.horizontal_m, 1e-6), v = std::max(in.tolerance.vertical_m, 1e-6);
  Vec3 at_m = w.knots.front().position_m;
  for (std::size_t m = 1; m < w.knots.size(); ++m) {
    const Knot& a = w.knots[m - 1];
    const Segment s = segment_between(a.values, w.knots[m].values, w.knots[m].t_s - a.t_s);
    for (const int i : w.fitted[m]) {
      const LocalFix& f = in.fixes[std::size_t(i)];
      const Vec3 d = at_m + displacement_after(s, f.t_s - a.t_s).displacement_m - f.position_m;
      const double gh = barrier((d.x * d.x + d.y * d.y) / (h * h)), gv = barrier(d.z * d.z / (v * v));
      r.insert(r.end(), {gh * d.x / h, gh * d.y / h, gv * d.z / v});
    }
    at_m += integrate_exact(s).displacement_m;
  }
  if (!w.pinned) return;
  const Vec3 d = (at_m - w.knots.back().position_m) * kPinWeight;
  r.insert(r.end(), {d.x / h, d.y / h, d.z / v});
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
void normal_equations(const FitInput& in, Window& w, const std::vector<double>& x, const std::vector<double>& r,
                      std::vector<double>& jtj, std::vector<double>& g) {
  const std::size_t n = x.size(), m = r.size();
  std::vector<double> jac(n * m), rp;
  for (std::size_t p = 0; p < n; ++p) {
    std::vector<double> xp = x;
    xp[p] += kSteps[p % 3];
    residuals(in, w, xp, rp);
    for (std::size_t e = 0; e < m; ++e) jac[p * m + e] = (rp[e] - r[e]) / kSteps[p % 3];
  }
  jtj.assign(n * n, 0.0);
  g.assign(n, 0.0);
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t q = 0; q <= p; ++q) {
      double s = 0;
      for (std::size_t e = 0; e < m; ++e) s += jac[p * m + e] * jac[q * m + e];
      jtj[p * n + q] = jtj[q * n + p] = s;
    }
    for (std::size_t e = 0; e < m; ++e) g[p] -= jac[p * m + e] * r[e];
  }
}

// Levenberg-Marquardt from the window's values; the window left with the best found.
void fit_window(const FitInput& in, Window& w) {
  std::vector<double> x = params_of(w), r, jtj, g, trial_r;
  residuals(in, w, x, r);
  double cost = sum_of_squares(r), lambda = 1e-3;
  const std::size_t n = x.size();
  for (int it = 0; it < kIterations; ++it) {
    normal_equations(in, w, x, r, jtj, g);
    bool better = false;
    for (int tries = 0; tries < kDampingTries && !better; ++tries, lambda *= 10) {
      std::vector<double> a = jtj, step = g;
      for (std::size_t p = 0; p < n; ++p) a[p * n + p] += lambda * jtj[p * n + p] + 1e-12;
      if (!solve_spd(a, step, n)) continue;
      std::vector<double> trial = x;
      for (std::size_t p = 0; p < n; ++p) trial[p] += step[p];
      residuals(in, w, trial, trial_r);
      const double c = sum_of_squares(trial_r);
      if (!(c < cost)) continue;
      better = true;
      const bool converged = cost - c < 1e-9 * cost;
      x = trial, r = trial_r, cost = c;
      lambda = std::max(1e-9, lambda / 100);
      if (converged) it = kIterations;
    }
    if (!better) break;
  }
  set_params(w, x);
}

// The window's free rows, rounded as the table writes them, put in `knots` (a copy), flown
// again; true when every maneuver from the window's first holds.
bool apply(const FitInput& in, const Window& w, std::vector<Knot>& knots, std::size_t first) {
  for (std::size_t k = w.first_free; k <= w.last_free; ++k) {
    const RowValues& v = w.knots[k].values;
    knots[first + k - w.first_free].values = rounded(v.v_hor_mps, v.v_vert_mps, units::deg_to_rad(v.heading_deg));
  }
  const std::size_t from = first == 0 ? 0 : first - 1;
  const std::size_t to = std::min(first + (w.last_free - w.first_free) + 1, knots.size() - 1);
  for (std::size_t k = from + 1; k <= to; ++k)
    if (!turn_allowed(in, knots[k - 1], knots[k])) return false;
  return fly_from(in, knots, from);
}

// Takes out row k (0 < k < size - 1) when the rows about it, adjusted, do without it.
bool try_take_out(const FitInput& in, std::vector<Knot>& knots, std::size_t k) {
  std::vector<Knot> fewer(knots.begin(), knots.begin() + std::ptrdiff_t(k));
  fewer.insert(fewer.end(), knots.begin() + std::ptrdiff_t(k + 1), knots.end());
  const std::size_t side = std::size_t(kAdjustedRowsEachSide);
  const std::size_t first = k > side ? k - side : 0, last = std::min(k + side - 1, fewer.size() - 1);
  Window w = window_of(fewer, first, last);
  fit_window(in, w);
  if (!apply(in, w, fewer, first)) return false;
  knots = std::move(fewer);
  return true;
}

}  // namespace

void adjust_rows(const FitInput& in, std::vector<Knot>& knots) {
  if (in.fixes.size() > kMaxMergeFixes) return;
  for (int pass = 0; pass < kAdjustPasses; ++pass) {
    bool merged = false;
    for (std::size_t k = 1; k + 1 < knots.size();)
      if (try_take_out(in, knots, k))
        merged = true;
      else
        ++k;
    if (!merged) return;
  }
}

}  // namespace gyropanel::interop::fit
