// The wind from the drift of a track's circles (wind_estimate.hpp).
#include "gyropanel/interop/wind_estimate.hpp"

#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop {
namespace {

constexpr double kMinCourseSpeedMps = 2.0;  // slower, the course between two fixes is noise
constexpr double kMaxFixGapS = 10.0;        // a longer gap ends a circling phase
// A fix's course is that of the chord between the fixes this long before and after it (on a
// circle, the tangent at the arc's middle), so that GPS jitter of a few metres over a chord of
// a hundred metres or more moves it by a degree or two, not by the up to 20 degrees 3 m of it
// moves a course between two fixes a second apart at 45 kt (23 m).
constexpr double kCourseHalfSpanS = 4.0;
// A fix is circling when its course turns one way at kMinCirclingRateDps or more over this span
// about it.
constexpr double kRateSpanS = 10.0;

// A circle's time-mean position (the fixes joined by straight lines) and its middle instant.
struct Centre {
  double t_s = 0.0, north_m = 0.0, east_m = 0.0;
};

// The integral of the track's north and east positions over [a, b] (piecewise linear between
// fixes), from fix `from` on.
Centre mean_position(const std::vector<LocalFix>& f, std::size_t from, double a, double b) {
  Centre c{0.5 * (a + b), 0.0, 0.0};
  for (std::size_t i = from; i + 1 < f.size() && f[i].t_s < b; ++i) {
    const double t0 = f[i].t_s, t1 = f[i + 1].t_s;
    const double lo = std::max(a, t0), hi = std::min(b, t1);
    if (!(hi > lo) || !(t1 > t0)) continue;
    const auto at = [&](double t, double Vec3::*axis) {
      return f[i].position_m.*axis + (f[i + 1].position_m.*axis - f[i].position_m.*axis) * (t - t0) / (t1 - t0);
    };
    c.north_m += 0.5 * (at(lo, &Vec3::x) + at(hi, &Vec3::x)) * (hi - lo);
    c.east_m += 0.5 * (at(lo, &Vec3::y) + at(hi, &Vec3::y)) * (hi - lo);
  }
  c.north_m /= (b - a);
  c.east_m /= (b - a);
  return c;
}

// The course at each fix (kCourseHalfSpanS), unwrapped along runs of fixes without a gap of
// more than kMaxFixGapS: NaN where the chord is slower than kMinCourseSpeedMps (it breaks a run).
std::vector<double> courses_of(const std::vector<LocalFix>& f) {
  std::vector<double> u(f.size(), NAN);
  std::size_t run = 0, a = 0, b = 0;  // the run's first fix; the chord's ends
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (i > 0 && !(f[i].t_s - f[i - 1].t_s <= kMaxFixGapS)) run = a = i;
    a = std::max(a, run);
    while (f[a].t_s < f[i].t_s - kCourseHalfSpanS) ++a;
    b = std::max(b, i);
    while (b + 1 < f.size() && f[b + 1].t_s <= f[i].t_s + kCourseHalfSpanS && f[b + 1].t_s - f[b].t_s <= kMaxFixGapS)
      ++b;
    const double dt = f[b].t_s - f[a].t_s;
    const double dn = f[b].position_m.x - f[a].position_m.x, de = f[b].position_m.y - f[a].position_m.y;
    if (!(dt > 0.0) || std::hypot(dn, de) < kMinCourseSpeedMps * dt) continue;
    const double c = units::rad_to_deg(std::atan2(de, dn));
    u[i] = i > run && std::isfinite(u[i - 1]) ? u[i - 1] + wrap_180(c - u[i - 1]) : c;
  }
  return u;
}

// The full circles of one circling phase, fixes [first, last] turning the way `sign` says: the
// instants its course has turned through another 360 degrees from its first fix's.
void add_circles(const std::vector<LocalFix>& f, const std::vector<double>& u, std::size_t first, std::size_t last,
                 int sign, std::vector<Centre>& out) {
  std::vector<double> ends{f[first].t_s};
  for (std::size_t i = first + 1; i <= last; ++i) {
    const double before = sign * (u[i - 1] - u[first]), turned = sign * (u[i] - u[first]);
    const double next = 360.0 * double(ends.size());
    if (turned >= next && before < next)
      ends.push_back(f[i - 1].t_s + (f[i].t_s - f[i - 1].t_s) * (next - before) / (turned - before));
  }
  for (std::size_t k = 0; k + 1 < ends.size(); ++k)
    if (ends[k + 1] - ends[k] <= kMaxCircleS) out.push_back(mean_position(f, first, ends[k], ends[k + 1]));
}

// The way each fix turns: +1 right, -1 left, at kMinCirclingRateDps or more over kRateSpanS
// about it (within its run of courses), else 0.
std::vector<int> turn_signs(const std::vector<LocalFix>& f, const std::vector<double>& u) {
  std::vector<int> sign(f.size(), 0);
  std::size_t first = 0, a = 0, b = 0;      // the run's first fix; the span's ends
  const auto joined = [&](std::size_t j) {  // fix j + 1 goes on the run of fix j
    return std::isfinite(u[j + 1]) && f[j + 1].t_s - f[j].t_s <= kMaxFixGapS;
  };
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!std::isfinite(u[i])) continue;
    if (i == 0 || !joined(i - 1)) first = i;
    a = std::max(a, first);
    while (f[a].t_s < f[i].t_s - 0.5 * kRateSpanS) ++a;
    b = std::max(b, i);
    while (b + 1 < f.size() && joined(b) && f[b + 1].t_s <= f[i].t_s + 0.5 * kRateSpanS) ++b;
    if (!(f[b].t_s > f[a].t_s)) continue;
    const double rate_dps = (u[b] - u[a]) / (f[b].t_s - f[a].t_s);
    sign[i] = rate_dps >= kMinCirclingRateDps ? 1 : (rate_dps <= -kMinCirclingRateDps ? -1 : 0);
  }
  return sign;
}

// Sums of the centres' drift within each phase, about the phase's mean (pooled least squares).
struct DriftSums {
  double tt = 0.0, tn = 0.0, te = 0.0;
  int circles = 0;
  void add(const std::vector<Centre>& c) {
    if (c.size() < 2) return;
    double t = 0.0, n = 0.0, e = 0.0;
    for (const Centre& x : c) t += x.t_s, n += x.north_m, e += x.east_m;
    t /= double(c.size()), n /= double(c.size()), e /= double(c.size());
    for (const Centre& x : c) {
      tt += (x.t_s - t) * (x.t_s - t);
      tn += (x.t_s - t) * (x.north_m - n);
      te += (x.t_s - t) * (x.east_m - e);
    }
    circles += int(c.size());
  }
};

}  // namespace

CirclingWind estimate_wind_from_circling(const std::vector<LocalFix>& fixes) {
  const std::vector<double> u = courses_of(fixes);
  const std::vector<int> sign = turn_signs(fixes, u);
  DriftSums sums;
  for (std::size_t first = 0; first < fixes.size();) {
    std::size_t last = first;
    while (sign[first] != 0 && last + 1 < fixes.size() && sign[last + 1] == sign[first] &&
           fixes[last + 1].t_s - fixes[last].t_s <= kMaxFixGapS)
      ++last;
    if (last > first) {
      std::vector<Centre> circles;
      add_circles(fixes, u, first, last, sign[first], circles);
      sums.add(circles);
    }
    first = last + 1;
  }
  CirclingWind out;
  if (sums.circles < 2 || !(sums.tt > 0.0)) return out;
  out.wind = WindVector{sums.tn / sums.tt, sums.te / sums.tt};
  out.circles = sums.circles;
  return out;
}

}  // namespace gyropanel::interop
