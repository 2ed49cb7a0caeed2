#pragma once
// One fixed step of each integration scheme over a segment: steps k = 1 ... n cover
// [T (k-1)/n, T k/n]. Shared by the sampled trajectory and the reference loops in tests.
#include <cmath>

#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/wind.hpp"

namespace gyropanel::detail {

struct StepIncrement {
  double dx_m, dy_m, dz_m, dpath_m;
  double tas_squared_dt;  // integral of TAS^2 over the step, by the same scheme (fuel model)
};

struct SegmentPoint {  // the profiles at one instant
  double v_hor_mps, v_vert_mps, heading_rad;
};

inline SegmentPoint point_at(const Segment& s, double fraction) {
  return SegmentPoint{s.v_hor0_mps + (s.v_hor1_mps - s.v_hor0_mps) * fraction,
                      s.v_vert0_mps + (s.v_vert1_mps - s.v_vert0_mps) * fraction,
                      s.heading0_rad + (s.heading1_rad - s.heading0_rad) * fraction};
}

// The seed's scheme: every quantity at the END of the step, times dt.
inline StepIncrement euler_step(const Segment& s, int k, int n) {
  const double dt = s.duration_s / n;
  const SegmentPoint p = point_at(s, double(k) / n);
  const double tas2 = p.v_hor_mps * p.v_hor_mps + p.v_vert_mps * p.v_vert_mps;
  return StepIncrement{p.v_hor_mps * std::cos(p.heading_rad) * dt, p.v_hor_mps * std::sin(p.heading_rad) * dt,
                       p.v_vert_mps * dt, std::sqrt(tas2) * dt, tas2 * dt};
}

// RK4 for dr/dt = v(t): Simpson's rule on the step.
inline StepIncrement rk4_step(const Segment& s, int k, int n) {
  const double dt = s.duration_s / n;
  const SegmentPoint p[3] = {point_at(s, (k - 1.0) / n), point_at(s, (k - 0.5) / n), point_at(s, double(k) / n)};
  const double w[3] = {dt / 6.0, 4.0 * dt / 6.0, dt / 6.0};
  StepIncrement r{0, 0, 0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    const double tas2 = p[i].v_hor_mps * p[i].v_hor_mps + p[i].v_vert_mps * p[i].v_vert_mps;
    r.dx_m += w[i] * p[i].v_hor_mps * std::cos(p[i].heading_rad);
    r.dy_m += w[i] * p[i].v_hor_mps * std::sin(p[i].heading_rad);
    r.dz_m += w[i] * p[i].v_vert_mps;
    r.dpath_m += w[i] * std::sqrt(tas2);
    r.tas_squared_dt += w[i] * tas2;
  }
  return r;
}

// The closed form over the step's sub-interval.
inline StepIncrement exact_step(const Segment& s, int k, int n) {
  const double a = s.duration_s * (k - 1.0) / n, b = s.duration_s * double(k) / n;
  const SegmentIntegral i = integrate_exact(sub_segment(s, a, b));
  const Vec3 d = i.displacement_m;
  return StepIncrement{d.x, d.y, d.z, i.path_m, i.tas_squared_integral};
}

// The wind carried over step k (1..n) of a segment, by the same scheme as the air's
// increment, for dr/dt = v_air(t) + w(z(t)), dz/dt = v_vert(t): z_m is the scheme's height at
// the start of the step and dz_m the step's vertical increment. On the ground (on_ground, at the
// scheme's height and the table's horizontal and vertical speeds) the wind carries nothing.
//   euler: w at the step's end height, times dt (the seed's end-of-step rule);
//   rk4:   the classical stages, at z, z + v(t) dt/2, z + v(t + dt/2) dt/2, z + v(t + dt/2) dt;
//   exact: the closed-form integral along the step's climb (WindField::drift_in_air).
inline WindDrift wind_step(Integrator scheme, const WindField& wind, const Segment& s, double z_m, double dz_m, int k,
                           int n) {
  const double dt = s.duration_s / n;
  const auto carried = [&](double z, double fraction) {
    const SegmentPoint p = point_at(s, fraction);
    return on_ground(z, p.v_hor_mps, p.v_vert_mps) ? WindVector{} : wind.at(z);
  };
  if (scheme == Integrator::Euler) {
    const WindVector w = carried(z_m + dz_m, double(k) / n);
    return WindDrift{w.north_mps * dt, w.east_mps * dt};
  }
  const SegmentPoint p0 = point_at(s, (k - 1.0) / n);
  const double v0 = p0.v_vert_mps, v_mid = point_at(s, (k - 0.5) / n).v_vert_mps;
  if (scheme == Integrator::Exact) {
    return wind.drift_in_air(z_m, v0, (s.v_vert1_mps - s.v_vert0_mps) / s.duration_s, p0.v_hor_mps,
                             (s.v_hor1_mps - s.v_hor0_mps) / s.duration_s, dt);
  }
  const WindVector w[4] = {carried(z_m, (k - 1.0) / n), carried(z_m + v0 * dt / 2, (k - 0.5) / n),
                           carried(z_m + v_mid * dt / 2, (k - 0.5) / n), carried(z_m + v_mid * dt, double(k) / n)};
  if (wind.uniform() && w[0] == w[1] && w[1] == w[2] && w[2] == w[3])  // in the air at every stage
    return WindDrift{w[0].north_mps * dt, w[0].east_mps * dt};
  return WindDrift{dt / 6.0 * (w[0].north_mps + 2.0 * w[1].north_mps + 2.0 * w[2].north_mps + w[3].north_mps),
                   dt / 6.0 * (w[0].east_mps + 2.0 * w[1].east_mps + 2.0 * w[2].east_mps + w[3].east_mps)};
}

inline StepIncrement step(Integrator scheme, const Segment& s, int k, int n) {
  switch (scheme) {
    case Integrator::Euler: return euler_step(s, k, n);
    case Integrator::Rk4: return rk4_step(s, k, n);
    case Integrator::Exact: return exact_step(s, k, n);
  }
  return euler_step(s, k, n);
}

}  // namespace gyropanel::detail
