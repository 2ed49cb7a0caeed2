#pragma once
// The seed's explicit Euler scheme (Integrator::Euler, step_schemes.hpp euler_step) summed in
// closed form: constant time per maneuver for any step count.
//
// Within a maneuver of duration T in n steps, step k = 1 ... n takes the END-of-step values
//   v_k = v0 + dv k/n,  w_k = w0 + dw k/n,  h_k = h0 + da k/n   (dv, dw, da: whole changes)
// and adds (T/n) (v_k cos h_k, v_k sin h_k, w_k) to (x north, y east, z up) and
// (T/n) sqrt(v_k^2 + w_k^2) to the path length. With j = k - (n+1)/2 and phi = da/n,
//   sum_k v_k e^{i h_k} = e^{i (h0 + (n+1) phi/2)} (v_mid D + i (dv/n) E),
//   D = sum_j cos(j phi) = sin(n phi/2) / sin(phi/2),
//   E = sum_j j sin(j phi) = -dD/dphi
//     = (cos(phi/2) g(n phi/2) - n cos(n phi/2) g(phi/2)) / (2 sin^2(phi/2)),
//   g(x) = sin x - x cos x (a series for |x| < 1),
// after phi is brought to [-pi, pi] (the sum only sees e^{i phi}), so sin(phi/2) vanishes
// only at phi = 0, where D = n and E = 0. The path length, a sum of the square root of a
// quadratic in k, is summed one by one up to n = 64; beyond, Euler-Maclaurin against the
// closed-form integral of the square root, with the steps within 24 of the least speed
// (where the square root bends sharply, a corner at a stop) summed one by one.
#include <cstdint>

#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/segment.hpp"

namespace gyropanel {

// What n Euler steps over one maneuver add.
struct EulerManeuverSum {
  Vec3 displacement;           // x north, y east, z up
  double path_length_m = 0.0;  // sum over the steps of dt * sqrt(v_hor^2 + v_vert^2)
};

// Maneuver `segment` in `steps` Euler steps (1 <= steps <= 2^53): what integrate_final's
// Euler kernel adds for it, up to rounding, in constant time.
EulerManeuverSum euler_maneuver_closed_form(const Segment& segment, std::int64_t steps);
Vec3 euler_displacement_closed_form(const Segment& segment, std::int64_t steps);
double euler_path_length_closed_form(const Segment& segment, std::int64_t steps);

// integrate_final(plan, SimOptions{steps_per_maneuver, Integrator::Euler}): from the origin,
// maneuvers 1 ... N (row 0 is the starting state only), steps below 1 taken as 1.
FinalPosition euler_final_closed_form(const FlightPlan& plan, int steps_per_maneuver);

namespace detail {

// The heading sums of one maneuver turning through turn_rad in n steps, phi = turn_rad / n
// taken to [-pi, pi] by whole turns (which leaves the sums over k alone but, for even n,
// may flip the signs of d, e and e^{i theta} together), normalised to order one: with
// theta = mid_angle_rad,
//   sum_{k=1..n} e^{i k phi}   = n   e^{i theta} d
//   sum_{k=1..n} k e^{i k phi} = n^2 e^{i theta} ((n+1)/(2n) d + i e)
struct CenteredPhasorSums {
  double mid_angle_rad;  // (n+1) phi / 2, reduced to about [-pi, pi]
  double d;              // sum_j cos(j phi) / n,    j = k - (n+1)/2
  double e;              // sum_j j sin(j phi) / n^2
};
CenteredPhasorSums centered_phasor_sums(double turn_rad, std::int64_t n);

// sum_{k=1..n} sqrt((v0 + dv k)^2 + (w0 + dw k)^2), the path length's sum before dt; dv and
// dw are the per-step changes, as in the Euler kernel.
double speed_sum(double v0_mps, double w0_mps, double dv_mps, double dw_mps, std::int64_t n);

}  // namespace detail
}  // namespace gyropanel
