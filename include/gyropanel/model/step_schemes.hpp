#pragma once
// One fixed step of each integration scheme over a segment: steps k = 1 ... n cover
// [T (k-1)/n, T k/n]. Shared by the sampled trajectory and the reference loops in tests.
#include <cmath>

#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/segment.hpp"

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

inline StepIncrement step(Integrator scheme, const Segment& s, int k, int n) {
  switch (scheme) {
    case Integrator::Euler: return euler_step(s, k, n);
    case Integrator::Rk4: return rk4_step(s, k, n);
    case Integrator::Exact: return exact_step(s, k, n);
  }
  return euler_step(s, k, n);
}

}  // namespace gyropanel::detail
