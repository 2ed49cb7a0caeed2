// The fixes where a fitted row may end (fit_breaks.hpp).
#include "gyropanel/interop/fit_breaks.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

// The simplification starts from pieces of at most this many fixes, so that a noisy track,
// split at nearly every fix, costs at most this many times its length (the pieces' ends are
// candidates too).
constexpr int kMaxPieceFixes = 512;
// Fixes this far (s) either side of a break are candidates too.
constexpr double kNeighbourOffsetsS[] = {-4.0, -2.0, 2.0, 4.0};

struct Thresholds {
  double course_rad, speed_mps, climb_mps;
};

// The fix in (lo, hi) farthest from the straight lines between lo and hi, in thresholds; 0
// when every fix is within them.
std::pair<int, double> farthest(const FitInput& in, const Thresholds& th, int lo, int hi) {
  const SmoothedVelocity& m = in.motion;
  const double t0 = in.fixes[std::size_t(lo)].t_s, span_s = in.fixes[std::size_t(hi)].t_s - t0;
  std::pair<int, double> worst{0, 1.0};
  for (int k = lo + 1; k < hi; ++k) {
    const double u = span_s > 0 ? (in.fixes[std::size_t(k)].t_s - t0) / span_s : 0.5;
    const auto off = [&](const std::vector<double>& v) {
      return std::abs(v[std::size_t(k)] - (v[std::size_t(lo)] + u * (v[std::size_t(hi)] - v[std::size_t(lo)])));
    };
    const double e = std::max(
        {off(m.course_rad) / th.course_rad, off(m.v_hor_mps) / th.speed_mps, off(m.v_vert_mps) / th.climb_mps});
    if (e > worst.second) worst = {k, e};
  }
  return worst;
}

void simplify(const FitInput& in, const Thresholds& th, int lo, int hi, std::vector<int>& out) {
  std::vector<std::pair<int, int>> pending{{lo, hi}};
  while (!pending.empty()) {
    const auto [a, b] = pending.back();
    pending.pop_back();
    const int k = farthest(in, th, a, b).first;
    if (k == 0) continue;
    out.push_back(k);
    pending.push_back({a, k});
    pending.push_back({k, b});
  }
}

int nearest_fix(const std::vector<LocalFix>& fixes, double t_s) {
  const auto it =
      std::lower_bound(fixes.begin(), fixes.end(), t_s, [](const LocalFix& f, double t) { return f.t_s < t; });
  if (it == fixes.end()) return int(fixes.size()) - 1;
  if (it == fixes.begin()) return 0;
  return t_s - std::prev(it)->t_s < it->t_s - t_s ? int(it - fixes.begin()) - 1 : int(it - fixes.begin());
}

}  // namespace

std::vector<int> break_candidates(const FitInput& in) {
  const int last = int(in.fixes.size()) - 1;
  const double h = std::max(0.01, in.tolerance.horizontal_m / FitTolerance{}.horizontal_m);
  const double v = std::max(0.01, in.tolerance.vertical_m / FitTolerance{}.vertical_m);
  const Thresholds th{units::deg_to_rad(kBreakCourseDeg) * h, kBreakSpeedMps * h, kBreakClimbMps * v};
  std::vector<int> breaks{0, last};
  for (int lo = 0; lo < last; lo += kMaxPieceFixes) {
    const int hi = std::min(last, lo + kMaxPieceFixes);
    breaks.push_back(hi);
    simplify(in, th, lo, hi, breaks);
  }
  std::vector<int> out = breaks;
  for (const int b : breaks)
    for (const double offset_s : kNeighbourOffsetsS)
      out.push_back(nearest_fix(in.fixes, in.fixes[std::size_t(b)].t_s + offset_s));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace gyropanel::interop::fit
