// The track's smoothed velocity and the ground it starts from, for the track fit.
#include "gyropanel/interop/track_smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

constexpr double kTwoPi = 2.0 * units::kPi;
constexpr double kVelocityHalfWindowS = 4.0;  // smoothing of the velocity the fit leans on

// The least-squares slope of position against time over fixes [a, b], per axis (0 when the
// fixes share one time).
Vec3 regression_velocity(const std::vector<LocalFix>& f, std::size_t a, std::size_t b) {
  double tm = 0;
  Vec3 mean_m;
  for (std::size_t k = a; k <= b; ++k) {
    tm += f[k].t_s;
    mean_m += f[k].position_m;
  }
  const double count = double(b - a + 1);
  tm /= count;
  mean_m = mean_m / count;
  double stt = 0;
  Vec3 st;
  for (std::size_t k = a; k <= b; ++k) {
    const double dt = f[k].t_s - tm;
    stt += dt * dt;
    st += dt * (f[k].position_m - mean_m);
  }
  return stt > 0 ? st / stt : Vec3{};
}

// The course along the track, unwrapped; held while (nearly) still, the first moving course
// back to the start.
void unwrap_course(const std::vector<double>& vx, const std::vector<double>& vy, SmoothedVelocity& s) {
  const std::size_t n = vx.size();
  std::size_t first_moving = n;
  for (std::size_t i = 0; i < n && first_moving == n; ++i)
    if (s.v_hor_mps[i] >= kStillSpeedMps) first_moving = i;
  double course = first_moving < n ? std::atan2(vy[first_moving], vx[first_moving]) : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.v_hor_mps[i] >= kStillSpeedMps) course += std::remainder(std::atan2(vy[i], vx[i]) - course, kTwoPi);
    s.course_rad[i] = course;
  }
}

}  // namespace

SmoothedVelocity smooth_velocity(const std::vector<LocalFix>& f) {
  const std::size_t n = f.size();
  SmoothedVelocity s;
  s.v_hor_mps.resize(n);
  s.v_vert_mps.resize(n);
  s.course_rad.resize(n);
  std::vector<double> vx(n), vy(n);
  std::size_t lo = 0;
  std::size_t hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (f[i].t_s - f[lo].t_s > kVelocityHalfWindowS) ++lo;
    while (hi + 1 < n && f[hi + 1].t_s - f[i].t_s <= kVelocityHalfWindowS) ++hi;
    const std::size_t a = std::min(lo, i > 0 ? i - 1 : 0);
    const std::size_t b = std::max(hi, std::min(i + 1, n - 1));
    const Vec3 v = regression_velocity(f, a, b);
    vx[i] = v.x;
    vy[i] = v.y;
    s.v_vert_mps[i] = v.z;
    s.v_hor_mps[i] = std::hypot(vx[i], vy[i]);
  }
  unwrap_course(vx, vy, s);
  return s;
}

double field_elevation_m(const std::vector<Fix>& fixes, const SmoothedVelocity& v, const std::vector<LocalFix>& local) {
  std::vector<double> still;
  for (std::size_t i = 0; i < fixes.size() && local[i].t_s <= 120.0 && v.v_hor_mps[i] < 2.0; ++i)
    still.push_back(fixes[i].altitude_msl_m);
  if (still.size() < 2 || local[still.size() - 1].t_s < 10.0) return fixes.front().altitude_msl_m;
  std::nth_element(still.begin(), still.begin() + std::ptrdiff_t(still.size() / 2), still.end());
  return still[still.size() / 2];
}

}  // namespace gyropanel::interop::fit
