// The track's motion and the ground it starts from, for the track fit.
#include "gyropanel/interop/track_smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

constexpr double kSmoothingTwoPi = 2.0 * units::kPi;
// fit_segment's limit on the ground, wings level (kMaxTurnRateDps, kMaxTaxiLateralMps2),
// which the motion keeps to there.
constexpr double kGroundCourseMaxRateDps = 30.0;
constexpr double kMinTurnSpeedFactor = 0.5;
constexpr std::size_t kMaxLocalFixes = 32;
constexpr double kStillStartS = 120.0;        // the field elevation is of a still start this long at most
constexpr std::size_t kPrefixExtraFixes = 8;  // beyond the fixes a still start's motion looks at
constexpr std::size_t kMinSideFixes = 2;      // beyond this the turn is too fast for the fixes

// The fixes a local fit about fix i takes: those within half_s of it, and at least `side`
// either side. lo and hi carry the time window from one fix to the next.
struct SmoothingWindow {
  double half_s;
  std::size_t side;
  std::pair<std::size_t, std::size_t> around(const std::vector<LocalFix>& f, std::size_t i, std::size_t& lo,
                                             std::size_t& hi) const {
    const std::size_t n = f.size();
    hi = std::max(hi, i);
    while (f[i].t_s - f[lo].t_s > half_s) ++lo;
    while (hi + 1 < n && f[hi + 1].t_s - f[i].t_s <= half_s) ++hi;
    // At the ends, 2 side + 1 fixes all the same (a line through two would be a chord).
    const std::size_t from = std::min(lo, i >= side ? i - side : 0);
    const std::size_t to = std::max(hi, std::min(i + side, n - 1));
    return {std::min(from, n - 1 >= 2 * side ? std::min(from, n - 1 - 2 * side) : 0),
            std::max(to, std::min(2 * side, n - 1))};
  }
};

struct LocalMotion {
  Vec3 position_m, velocity_mps;
};

// Least squares of p(t_i + u) = p0 + v u + a u^2 over fixes [a, b] (a line through two fixes).
LocalMotion local_quadratic(const std::vector<LocalFix>& f, std::size_t a, std::size_t b, std::size_t i) {
  // The normal equations in u / scale, for their conditioning.
  const double scale = std::max(1e-3, std::max(f[i].t_s - f[a].t_s, f[b].t_s - f[i].t_s));
  const bool quadratic = b - a >= 2;
  double s[5] = {};
  Vec3 m[3];
  // At most about kMaxLocalFixes of them, evenly spread (a dense track has hundreds).
  const std::size_t stride = std::max<std::size_t>(1, (b - a + 1) / kMaxLocalFixes);
  for (std::size_t k = a; k <= b; k += stride) {
    const double u = (f[k].t_s - f[i].t_s) / scale;
    double power = 1.0;
    for (int e = 0; e < 5; ++e, power *= u) {
      s[e] += power;
      if (e < 3) m[e] += power * f[k].position_m;
    }
  }
  double g[3][3] = {{s[0], s[1], s[2]}, {s[1], s[2], s[3]}, {s[2], s[3], s[4]}};
  const int n = quadratic ? 3 : 2;
  Vec3 c[3] = {m[0], m[1], m[2]};
  for (int col = 0; col < n; ++col) {  // Gaussian elimination (the matrix is positive definite)
    for (int r = col + 1; r < n; ++r) {
      const double q = g[r][col] / g[col][col];
      for (int e = col; e < n; ++e) g[r][e] -= q * g[col][e];
      c[r] = c[r] - q * c[col];
    }
  }
  Vec3 x[3];
  for (int r = n - 1; r >= 0; --r) {
    Vec3 sum = c[r];
    for (int e = r + 1; e < n; ++e) sum = sum - g[r][e] * x[e];
    x[r] = sum / g[r][r];
  }
  if (!(std::abs(g[n - 1][n - 1]) > 1e-12 * std::max(1.0, s[0]))) return {f[i].position_m, Vec3{}};
  return {x[0], x[1] / scale};
}

void unwrap_course(SmoothedVelocity& s, double hold_below_mps, const std::vector<char>* ground) {
  const std::size_t n = s.v_hor_mps.size();
  const auto moving = [&](std::size_t i) {
    return s.v_hor_mps[i] >= (ground && (*ground)[i] ? hold_below_mps : kStillSpeedMps);
  };
  std::size_t first_moving = n;
  for (std::size_t i = 0; i < n && first_moving == n; ++i)
    if (moving(i)) first_moving = i;
  double course = first_moving < n ? std::atan2(s.v_east_mps[first_moving], s.v_north_mps[first_moving]) : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (moving(i)) course += std::remainder(std::atan2(s.v_east_mps[i], s.v_north_mps[i]) - course, kSmoothingTwoPi);
    s.course_rad[i] = course;
  }
}

// The fastest a course may turn on the ground between fixes i-1 and i (rad): the taxi limit of
// fit_segment at the faster of their speeds, with a margin for the rounding of the rows.
double ground_turn_rad(const std::vector<LocalFix>& f, const SmoothedVelocity& s, std::size_t i) {
  const double v_mps = std::max({s.v_hor_mps[i], s.v_hor_mps[i - 1], 0.1});
  const double rate_rps = std::min(units::deg_to_rad(kGroundCourseMaxRateDps), 0.9 * kMaxTaxiLateralMps2 / v_mps);
  return rate_rps * (f[i].t_s - f[i - 1].t_s);
}

// The course limited backward: each ground fix within the limit of the one after it, so that
// it leads the track's turns, and keeps the limit between every two ground fixes.
std::vector<double> limited_backward(const std::vector<LocalFix>& f, const SmoothedVelocity& s, std::vector<double> c) {
  for (std::size_t i = f.size() - 1; i >= 1; --i) {
    if (!s.on_ground[i] || !s.on_ground[i - 1]) continue;
    const double d = ground_turn_rad(f, s, i);
    c[i - 1] = std::clamp(c[i - 1], c[i] - d, c[i] + d);
  }
  return c;
}

// On the ground the course turns no faster than the wings-level limit allows, and leads the
// track's turns: the aircraft turns onto the runway before it rolls, at the lower speed, as a
// pilot does (a course that lagged would still be turning at take-off speed, and could not).
void limit_ground_turns(const std::vector<LocalFix>& f, SmoothedVelocity& s) {
  s.course_rad = limited_backward(f, s, s.course_rad);
}

// A local fit's slope through points on a circle turned at omega is the speed times
// sum(u sin(omega u)) / (omega sum(u^2)) over the points' times u about the centre (the
// quadratic term takes the rest): short of the speed in a tight turn (17 % over three fixes
// 60 degrees apart). Each speed is divided by that factor, with omega from the course either side.
void correct_turn_speeds(const std::vector<LocalFix>& f, const std::vector<std::pair<std::size_t, std::size_t>>& span,
                         SmoothedVelocity& s) {
  const std::size_t n = f.size();
  if (n < 3) return;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t p = i > 0 ? i - 1 : 0, q = std::min(i + 1, n - 1);
    const double omega = (s.course_rad[q] - s.course_rad[p]) / (f[q].t_s - f[p].t_s);
    double sum_sin = 0, sum_sq = 0;
    const std::size_t stride = std::max<std::size_t>(1, (span[i].second - span[i].first + 1) / kMaxLocalFixes);
    for (std::size_t k = span[i].first; k <= span[i].second; k += stride) {
      const double u = f[k].t_s - f[i].t_s;
      sum_sin += u * std::sin(omega * u);
      sum_sq += u * u;
    }
    if (!(std::abs(omega) > 1e-6) || !(sum_sq > 0)) continue;
    const double factor = std::clamp(sum_sin / (omega * sum_sq), kMinTurnSpeedFactor, 1.0);
    s.v_hor_mps[i] /= factor;
    s.v_north_mps[i] /= factor;
    s.v_east_mps[i] /= factor;
  }
}

}  // namespace

SmoothedVelocity smooth_velocity(const std::vector<LocalFix>& f) {
  const std::size_t n = f.size();
  SmoothedVelocity s;
  s.v_hor_mps.resize(n);
  s.v_vert_mps.resize(n);
  s.course_rad.resize(n);
  s.position_m.resize(n);
  s.v_north_mps.resize(n);
  s.v_east_mps.resize(n);
  s.on_ground.assign(n, 0);
  std::vector<std::pair<std::size_t, std::size_t>> span(n);
  const SmoothingWindow horizontal{kMotionHalfWindowS, 1}, vertical{kClimbHalfWindowS, 3};
  std::size_t lo_h = 0, hi_h = 0, lo_v = 0, hi_v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    span[i] = horizontal.around(f, i, lo_h, hi_h);
    const LocalMotion m = local_quadratic(f, span[i].first, span[i].second, i);
    const auto [a, b] = vertical.around(f, i, lo_v, hi_v);
    const LocalMotion up = local_quadratic(f, a, b, i);
    s.position_m[i] = Vec3{m.position_m.x, m.position_m.y, up.position_m.z};
    s.v_north_mps[i] = m.velocity_mps.x;
    s.v_east_mps[i] = m.velocity_mps.y;
    s.v_vert_mps[i] = up.velocity_mps.z;
    s.v_hor_mps[i] = std::hypot(m.velocity_mps.x, m.velocity_mps.y);
  }
  unwrap_course(s, kStillSpeedMps, nullptr);
  correct_turn_speeds(f, span, s);
  return s;
}

void hold_ground_courses(const std::vector<LocalFix>& fixes, SmoothedVelocity& s) {
  for (std::size_t i = 0; i < fixes.size(); ++i)
    s.on_ground[i] = fixes[i].position_m.z < kGroundHeightM && s.v_hor_mps[i] < kGroundSpeedMps;
  unwrap_course(s, kGroundHoldSpeedMps, &s.on_ground);
  limit_ground_turns(fixes, s);
}

double field_elevation_m(const std::vector<Fix>& fixes, const std::vector<LocalFix>& local) {
  // The horizontal motion at a fix is that of the fixes within kMotionHalfWindowS of it (at the
  // track's end, of the last few), not of their heights: that of the fixes to a little beyond
  // the still start's end is the same, to the bit, as the whole track's.
  std::size_t end = 0;
  while (end < local.size() && local[end].t_s <= kStillStartS + kMotionHalfWindowS + 1.0) ++end;
  end = std::min(local.size(), end + kPrefixExtraFixes);
  const SmoothedVelocity v = smooth_velocity(std::vector<LocalFix>(local.begin(), local.begin() + std::ptrdiff_t(end)));
  std::vector<double> still;
  for (std::size_t i = 0; i < end && local[i].t_s <= kStillStartS && v.v_hor_mps[i] < 2.0; ++i)
    still.push_back(fixes[i].altitude_msl_m);
  if (still.size() < 2 || local[still.size() - 1].t_s < 10.0) return fixes.front().altitude_msl_m;
  std::nth_element(still.begin(), still.begin() + std::ptrdiff_t(still.size() / 2), still.end());
  return still[still.size() / 2];
}

}  // namespace gyropanel::interop::fit
