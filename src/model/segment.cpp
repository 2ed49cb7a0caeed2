// Closed-form integrals of the linear profiles. v(t) = a + b t and heading h(t) = h0 + w t
// over [0, T]; with t = T s the horizontal displacement is
//   T a  * integral_0^1 cis(h0 + u s) ds  +  T^2 b * integral_0^1 s cis(h0 + u s) ds,  u = w T,
// written with functions of u that stay accurate as u -> 0 (series below a threshold).
#include "gyropanel/model/segment.hpp"

#include <cmath>

#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

// integral_0^1 cos(u s) ds and integral_0^1 sin(u s) ds; sin_u is sin(u) when |u| >= 1e-4.
void moment0(double u, double sin_u, double& c0, double& s0) {
  if (std::abs(u) < 1e-4) {
    const double u2 = u * u;
    c0 = 1.0 - u2 / 6.0 + u2 * u2 / 120.0;
    s0 = u / 2.0 - u * u2 / 24.0 + u * u2 * u2 / 720.0;
    return;
  }
  c0 = sin_u / u;
  const double half = std::sin(0.5 * u);
  s0 = 2.0 * half * half / u;  // (1 - cos u) / u without cancellation
}

// True when adding `term` to `sum` leaves it as it is: |term| is below half the spacing of the
// doubles about sum (2^-55 |sum| is below half of the smaller spacing, 2^-54 of sum's power of two).
bool negligible(double term, double sum) { return std::abs(term) < std::abs(sum) * 0x1p-55; }

// integral_0^1 s cos(u s) ds and integral_0^1 s sin(u s) ds; sin_u, cos_u are sin(u), cos(u)
// when |u| >= 0.5.
void moment1(double u, double sin_u, double cos_u, double& c1, double& s1) {
  if (std::abs(u) < 0.5) {
    // Alternating series; terms fall faster than 0.25^k / (2k)!, 12 terms reach 1e-17. The
    // terms fall in size, so once both are negligible the later ones change nothing either.
    c1 = 0.0;
    s1 = 0.0;
    double pc = 1.0;  // u^(2k) / (2k)!
    double ps = u;    // u^(2k+1) / (2k+1)!
    for (int k = 0; k < 12; ++k) {
      const double sign = (k % 2 == 0) ? 1.0 : -1.0;
      const double tc = sign * pc / (2.0 * k + 2.0), ts = sign * ps / (2.0 * k + 3.0);
      if (k > 0 && negligible(tc, c1) && negligible(ts, s1)) return;
      c1 += tc;
      s1 += ts;
      pc *= u * u / ((2.0 * k + 1.0) * (2.0 * k + 2.0));
      ps *= u * u / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
    }
    return;
  }
  c1 = (cos_u + u * sin_u - 1.0) / (u * u);
  s1 = (sin_u - u * cos_u) / (u * u);
}

// integral_0^T sqrt(q(t)) dt for q = |p + r t|^2 with p, r in the (v_hor, v_vert) plane.
double speed_integral(double a, double b, double c, double d, double T) {
  const double A = b * b + d * d;  // |r|^2
  if (A == 0.0) return std::sqrt(a * a + c * c) * T;
  const double sqrtA = std::sqrt(A);
  // q = A ((t + t0)^2 + k^2) with t0 = (ab + cd) / A, k = |ad - bc| / A
  const double t0 = (a * b + c * d) / A;
  const double k = std::abs(a * d - b * c) / A;
  auto F = [k](double tau) {  // antiderivative of sqrt(tau^2 + k^2)
    const double root = std::sqrt(tau * tau + k * k);
    const double log_term = (k > 0.0) ? k * k * std::asinh(tau / k) : 0.0;
    return 0.5 * (tau * root + log_term);
  };
  return sqrtA * (F(T + t0) - F(t0));
}

// cos and sin of a heading. The parts of one maneuver integrated from its start (the track
// fit's, at every fix) all start at its heading: the last one is kept, per thread.
struct Cis {
  double rad = 0.0, cos = 1.0, sin = 0.0;
};
Cis cis_of(double rad) {
  thread_local Cis last;
  if (rad != last.rad || std::signbit(rad) != std::signbit(last.rad)) last = Cis{rad, std::cos(rad), std::sin(rad)};
  return last;
}

}  // namespace

Segment segment_of(const FlightPlan& plan, int n) {
  const Maneuver& from = plan.maneuvers[std::size_t(n - 1)];
  const Maneuver& to = plan.maneuvers[std::size_t(n)];
  return Segment{from.v_hor_mps,
                 to.v_hor_mps,
                 from.v_vert_mps,
                 to.v_vert_mps,
                 units::deg_to_rad(from.heading_deg),
                 units::deg_to_rad(to.heading_deg),
                 to.duration_s};
}

std::vector<Segment> segments_of(const FlightPlan& plan) {
  std::vector<Segment> segments;
  for (int n = 1; n <= plan.maneuver_count(); ++n) segments.push_back(segment_of(plan, n));
  return segments;
}

Segment sub_segment(const Segment& s, double a_s, double b_s) {
  auto lerp = [&](double v0, double v1, double t) { return v0 + (v1 - v0) * (t / s.duration_s); };
  return Segment{lerp(s.v_hor0_mps, s.v_hor1_mps, a_s),
                 lerp(s.v_hor0_mps, s.v_hor1_mps, b_s),
                 lerp(s.v_vert0_mps, s.v_vert1_mps, a_s),
                 lerp(s.v_vert0_mps, s.v_vert1_mps, b_s),
                 lerp(s.heading0_rad, s.heading1_rad, a_s),
                 lerp(s.heading0_rad, s.heading1_rad, b_s),
                 b_s - a_s};
}

HeadingMoments heading_moments(const Segment& s) {
  const double u = s.heading1_rad - s.heading0_rad;
  // sin u and cos u once for both moments (as std::sin and std::cos give them)
  const double sin_u = std::abs(u) >= 1e-4 ? std::sin(u) : 0.0;
  const double cos_u = std::abs(u) >= 0.5 ? std::cos(u) : 0.0;
  double c0, s0, c1, s1;
  moment0(u, sin_u, c0, s0);
  moment1(u, sin_u, cos_u, c1, s1);
  const Cis h0 = cis_of(s.heading0_rad);
  const double ch = h0.cos, sh = h0.sin;
  // cis(h0 + u s) = (ch cos - sh sin, sh cos + ch sin)(u s)
  return HeadingMoments{ch * c0 - sh * s0, sh * c0 + ch * s0, ch * c1 - sh * s1, sh * c1 + ch * s1};
}

Vec3 exact_displacement(const Segment& s, const HeadingMoments& m) {
  const double T = s.duration_s;
  const double a = s.v_hor0_mps, b = (s.v_hor1_mps - s.v_hor0_mps) / T;
  return Vec3{T * a * m.ix0 + T * T * b * m.ix1, T * a * m.iy0 + T * T * b * m.iy1,
              0.5 * (s.v_vert0_mps + s.v_vert1_mps) * T};
}

Vec3 exact_displacement(const Segment& s) { return exact_displacement(s, heading_moments(s)); }

std::pair<Vec3, Vec3> exact_displacements(const Segment& s, const Segment& t) {
  const HeadingMoments m = heading_moments(s);
  return {exact_displacement(s, m), exact_displacement(t, m)};
}

SegmentIntegral integrate_exact(const Segment& s) {
  const double T = s.duration_s;
  const double a = s.v_hor0_mps, b = (s.v_hor1_mps - s.v_hor0_mps) / T;
  const double c = s.v_vert0_mps, d = (s.v_vert1_mps - s.v_vert0_mps) / T;
  SegmentIntegral r{};
  r.displacement_m = exact_displacement(s);
  r.path_m = speed_integral(a, b, c, d, T);
  // integral of (a + b t)^2 + (c + d t)^2
  r.tas_squared_integral = (a * a + c * c) * T + (a * b + c * d) * T * T + (b * b + d * d) * T * T * T / 3.0;
  return r;
}

}  // namespace gyropanel
