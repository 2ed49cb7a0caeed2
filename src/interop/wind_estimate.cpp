// The wind from the drift of a track's circles (wind_estimate.hpp).
#include "gyropanel/interop/wind_estimate.hpp"

#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop {
namespace {

constexpr double kMinCourseSpeedMps = 2.0;  // slower, the course between two fixes is noise
constexpr double kMaxFixGapS = 10.0;        // a longer gap ends a circling phase

// The course between two fixes, at the middle of their interval.
struct Leg {
  double t_mid_s = 0.0, course_deg = 0.0;
  std::size_t from = 0;  // the first fix
};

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

std::vector<Leg> legs_of(const std::vector<LocalFix>& f) {
  std::vector<Leg> legs;
  for (std::size_t i = 0; i + 1 < f.size(); ++i) {
    const double dt = f[i + 1].t_s - f[i].t_s;
    const double dn = f[i + 1].position_m.x - f[i].position_m.x, de = f[i + 1].position_m.y - f[i].position_m.y;
    if (!(dt > 0.0) || std::hypot(dn, de) < kMinCourseSpeedMps * dt) {
      legs.push_back(Leg{f[i].t_s + 0.5 * dt, std::nan(""), i});  // breaks a phase
      continue;
    }
    legs.push_back(Leg{f[i].t_s + 0.5 * dt, units::rad_to_deg(std::atan2(de, dn)), i});
  }
  return legs;
}

// The full circles of one circling phase, legs [first, last]: the instants its unwrapped
// course has turned through 360, 720, ... degrees.
void add_circles(const std::vector<LocalFix>& f, const std::vector<Leg>& legs, std::size_t first, std::size_t last,
                 std::vector<Centre>& out) {
  std::vector<double> turned{0.0};  // at each leg's middle, unsigned
  for (std::size_t j = first + 1; j <= last; ++j)
    turned.push_back(turned.back() + std::abs(wrap_180(legs[j].course_deg - legs[j - 1].course_deg)));
  const auto time_at = [&](double deg) -> double {  // the instant `turned` reaches deg
    for (std::size_t k = 1; k < turned.size(); ++k)
      if (turned[k] >= deg) {
        const double t0 = legs[first + k - 1].t_mid_s, t1 = legs[first + k].t_mid_s;
        return t0 + (t1 - t0) * (deg - turned[k - 1]) / (turned[k] - turned[k - 1]);
      }
    return NAN;
  };
  for (int k = 0;; ++k) {
    const double a = time_at(360.0 * k), b = time_at(360.0 * (k + 1));
    if (!std::isfinite(b)) break;
    if (b - a <= kMaxCircleS) out.push_back(mean_position(f, legs[first].from, a, b));
  }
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
  const std::vector<Leg> legs = legs_of(fixes);
  DriftSums sums;
  std::size_t first = 0;
  int sign = 0;
  for (std::size_t j = 1; j <= legs.size(); ++j) {
    bool goes_on = j < legs.size() && std::isfinite(legs[j].course_deg) && std::isfinite(legs[j - 1].course_deg);
    if (goes_on) {
      const double dt = legs[j].t_mid_s - legs[j - 1].t_mid_s;
      const double turn = wrap_180(legs[j].course_deg - legs[j - 1].course_deg);
      const int s = turn > 0.0 ? 1 : -1;
      goes_on = dt <= kMaxFixGapS && std::abs(turn) >= kMinCirclingRateDps * dt && (sign == 0 || s == sign);
      if (goes_on) sign = s;
    }
    if (goes_on) continue;
    if (j - 1 > first) {
      std::vector<Centre> circles;
      add_circles(fixes, legs, first, j - 1, circles);
      sums.add(circles);
    }
    first = j;
    sign = 0;
  }
  CirclingWind out;
  if (sums.circles < 2 || !(sums.tt > 0.0)) return out;
  out.wind = WindVector{sums.tn / sums.tt, sums.te / sums.tt};
  out.circles = sums.circles;
  return out;
}

}  // namespace gyropanel::interop
