// Rows merged after the search (fit_merge.hpp). Taking out row k, the row after it (k + 1)
// gets the values that put the path, flown from row k - 1 through it, where row k + 2 was:
// its climb rate in closed form (z is linear in it), its speed and heading by Newton's method
// on the two horizontal components. Row k + 2 and the rows after it keep their values, so the
// path beyond is the same to within the rows' rounding; the merge is kept when every maneuver
// from row k - 1 on holds the tolerance again and no turn is beyond the limits.
#include "gyropanel/interop/fit_merge.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/interop/fit_cancel.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

constexpr int kNewtonIterations = 8;

// The horizontal displacement from row a through a row of values v at time t_mid to row c
// (no row c: to t_mid only).
Vec3 displacement_through(const Knot& a, const RowValues& v, double t_mid_s, const Knot* c) {
  Vec3 d = exact_displacement(segment_between(a.values, v, t_mid_s - a.t_s));
  if (c) d += exact_displacement(segment_between(v, c->values, c->t_s - t_mid_s));
  return d;
}

// The values of the row at t_mid after row a that reach `target` (a displacement from a).
bool solve_through(const Knot& a, double t_mid_s, const Knot* c, const Vec3& target, RowValues& v) {
  const double t1 = t_mid_s - a.t_s, t2 = c ? c->t_s - t_mid_s : 0.0;
  // z = (vz_a + x) t1 / 2 + (x + vz_c) t2 / 2
  v.v_vert_mps =
      (target.z - a.values.v_vert_mps * t1 / 2 - (c ? c->values.v_vert_mps * t2 / 2 : 0.0)) / ((t1 + t2) / 2);
  double speed = v.v_hor_mps, heading = units::deg_to_rad(v.heading_deg);
  for (int it = 0; it < kNewtonIterations; ++it) {
    const auto at = [&](double s, double h) {
      RowValues w{s, v.v_vert_mps, units::rad_to_deg(h)};
      return displacement_through(a, w, t_mid_s, c);
    };
    const Vec3 d0 = at(speed, heading), ds = at(speed + 1e-4, heading), dh = at(speed, heading + 1e-6);
    const double jxs = (ds.x - d0.x) / 1e-4, jys = (ds.y - d0.y) / 1e-4;
    const double jxh = (dh.x - d0.x) / 1e-6, jyh = (dh.y - d0.y) / 1e-6;
    const double rx = target.x - d0.x, ry = target.y - d0.y, det = jxs * jyh - jxh * jys;
    if (!(std::abs(det) > 1e-12)) return false;
    speed += (rx * jyh - ry * jxh) / det;
    heading += std::clamp((jxs * ry - jys * rx) / det, -0.5, 0.5);
    if (!std::isfinite(speed) || !std::isfinite(heading) || speed < 0) return false;
  }
  v = rounded(speed, v.v_vert_mps, heading);
  return true;
}

// Takes out row k (0 < k < size - 1) when that holds; true when it did.
bool try_merge(const FitInput& in, std::vector<Knot>& knots, std::size_t k) {
  const Knot& a = knots[k - 1];
  const Knot* c = k + 2 < knots.size() ? &knots[k + 2] : nullptr;
  const Vec3 target = (c ? c->position_m : knots[k + 1].position_m) - a.position_m;
  Knot mid = knots[k + 1];
  if (!solve_through(a, mid.t_s, c, target, mid.values)) return false;
  if (!turn_allowed(in, a, mid) || (c && !turn_allowed(in, mid, *c))) return false;
  std::vector<Knot> merged(knots.begin(), knots.begin() + std::ptrdiff_t(k));
  merged.push_back(mid);
  merged.insert(merged.end(), knots.begin() + std::ptrdiff_t(k + 2), knots.end());
  if (!fly_from(in, merged, k - 1)) return false;
  knots = std::move(merged);
  return true;
}

}  // namespace

bool turn_allowed(const FitInput& in, const Knot& a, const Knot& b) {
  const double limit_deg =
      units::rad_to_deg(max_turn_rad(a.values.v_hor_mps, b.values.v_hor_mps, b.t_s - a.t_s, ground_of(in, a, b.fix)));
  return std::abs(b.values.heading_deg - a.values.heading_deg) <= limit_deg;
}

// Positions flown again from row `from` on; true when each maneuver from there holds (the
// positions are left half done where one does not).
bool fly_from(const FitInput& in, std::vector<Knot>& knots, std::size_t from) {
  for (std::size_t k = from + 1; k < knots.size(); ++k) {
    const Knot& a = knots[k - 1];
    const Segment s = segment_between(a.values, knots[k].values, knots[k].t_s - a.t_s);
    knots[k].position_m = a.position_m + exact_displacement(s);
    if (!within_tolerance(in, a, knots[k].fix, s)) return false;
  }
  return true;
}

void merge_rows(const FitInput& in, std::vector<Knot>& knots) {
  if (in.fixes.size() > kMaxMergeFixes) return;
  for (int pass = 0; pass < kMergePasses; ++pass) {
    bool merged = false;
    for (std::size_t k = 1; k + 1 < knots.size();)
      if (throw_if_cancelled(), try_merge(in, knots, k))
        merged = true;
      else
        ++k;
    if (!merged) return;
  }
}

}  // namespace gyropanel::interop::fit
