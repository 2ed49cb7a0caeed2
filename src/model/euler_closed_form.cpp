// The Euler scheme's sums in closed form; the formulas are in the header.
#include "gyropanel/model/euler_closed_form.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace gyropanel {
namespace detail {
namespace {

// 2 pi as a double-double: hi + lo agrees with 2 pi to about 1e-32.
constexpr double kTwoPiHi = 6.283185307179586232;
constexpr double kTwoPiLo = 2.4492935982947064e-16;

struct DoubleDouble {
  double hi, lo;
};

DoubleDouble two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

// x - q 2 pi for an integer q, as a double-double: when x is nearly q 2 pi (a turn of whole
// turns per step) a double result would keep none of the difference's digits.
DoubleDouble minus_turns(double x, double q) {
  const double p = q * kTwoPiHi;
  const double p_err = std::fma(q, kTwoPiHi, -p);  // q hi = p + p_err exactly
  const DoubleDouble r = two_sum(x, -p);
  return two_sum(r.hi, r.lo - p_err - q * kTwoPiLo);
}

// a b - c d without cancelling the rounding of the products (Kahan).
double difference_of_products(double a, double b, double c, double d) {
  const double cd = c * d;
  const double err = std::fma(-c, d, cd);
  return std::fma(a, b, -cd) + err;
}

// g(x) = sin x - x cos x = sum_{m>=1} (-1)^(m+1) 2m x^(2m+1) / (2m+1)!. Below |x| = 1 the
// difference cancels (it is x^3/3 against terms of size x), so the series; its 11th term is
// below 1e-20 of the first there.
constexpr std::array<double, 10> kGCoefficients = [] {
  std::array<double, 10> c{};
  double factorial = 6.0;  // (2m+1)! for m = 1
  for (int m = 1; m <= 10; ++m) {
    c[std::size_t(m - 1)] = ((m % 2 == 1) ? 2.0 : -2.0) * m / factorial;
    factorial *= (2.0 * m + 2.0) * (2.0 * m + 3.0);
  }
  return c;
}();

double g_series(double x) {
  const double x2 = x * x;
  double sum = kGCoefficients.back();
  for (int i = int(kGCoefficients.size()) - 2; i >= 0; --i) sum = sum * x2 + kGCoefficients[std::size_t(i)];
  return x * x2 * sum;
}

double g_direct(double x) { return std::abs(x) < 1.0 ? g_series(x) : std::sin(x) - x * std::cos(x); }

// The centered sums, and the mid-step heading start_rad + (n+1) phi / 2 reduced mod 2 pi.
CenteredPhasorSums centered_sums(double start_rad, double turn_rad, std::int64_t n) {
  const double steps = double(n);
  // Only e^{i phi} enters the sum: bring phi to [-pi, pi] so sin(phi/2) = 0 only at phi = 0.
  // The reduction is done in double-double: a plain double would round the reduced turn to
  // 1e-16 of the unreduced one, which is everything when the two nearly cancel (aliasing).
  DoubleDouble turn{turn_rad, 0.0};
  const double wraps = std::nearbyint(turn_rad / steps / kTwoPiHi);
  if (wraps != 0.0) turn = minus_turns(turn_rad, wraps * steps);
  const DoubleDouble half_turn{0.5 * turn.hi, 0.5 * turn.lo};  // A = n phi / 2
  const double half_step = turn.hi / (2.0 * steps);            // b = phi / 2

  CenteredPhasorSums r{};
  // Mid heading start + A + b, reduced in double-double: the unwrapped start heading and A
  // may be many turns, and a double near 6283 rad is good to 5e-13 only.
  const double q = std::nearbyint((start_rad + half_turn.hi) / kTwoPiHi);
  const DoubleDouble reduced = minus_turns(half_turn.hi, q);
  r.mid_angle_rad = (reduced.hi + start_rad) + (reduced.lo + half_turn.lo + half_step);

  const double abs_half_turn = std::abs(half_turn.hi);
  if (abs_half_turn == 0.0) {  // every step on the same heading
    r.d = 1.0;
    r.e = 0.0;
    return r;
  }
  if (abs_half_turn < 1e-60) {  // leading order; the next terms are A^2 smaller
    r.d = 1.0;
    r.e = half_turn.hi * (1.0 - 1.0 / (steps * steps)) / 6.0;
    return r;
  }
  // half_turn.lo moves A by 1e-16 of itself: it changes D and E by 1e-16 of their size
  // (A enters them against n b = A), so only the mid angle keeps it.
  const double sin_a = std::sin(half_turn.hi), cos_a = std::cos(half_turn.hi);
  const double sin_b = std::sin(half_step), cos_b = std::cos(half_step);
  const double n_sin_b = steps * sin_b;
  r.d = sin_a / n_sin_b;
  // E = -dD/dphi with the cancelling parts gathered into g: no 1 - cos, no 1 - e^{i phi}.
  const double g_a = abs_half_turn < 1.0 ? g_series(half_turn.hi) : sin_a - half_turn.hi * cos_a;
  const double g_b = g_direct(half_step);
  r.e = (cos_b * g_a - steps * cos_a * g_b) / (2.0 * n_sin_b * n_sin_b);
  return r;
}

// ---- path length ----------------------------------------------------------------------

// Summed one by one: n up to this, and this many steps either side of the least speed.
constexpr std::int64_t kDirectSteps = 64;
constexpr double kBendSteps = 24.0;
// Euler-Maclaurin weights B_2j / (2j) for j = 1 ... 8. With every branch point of the
// square root at least kBendSteps steps away, term j is below 2 (2j-1)! / (2 pi 24)^(2j)
// of the local sum: 1e-18 at j = 6; two more for margin.
constexpr double kEmWeights[8] = {1.0 / 12,  -1.0 / 120,       1.0 / 252, -1.0 / 240,
                                  1.0 / 132, -691.0 / 32760.0, 1.0 / 12,  -3617.0 / 8160.0};
constexpr int kTaylorOrder = 15;  // a_1 ... a_15: the odd ones are the EM terms

struct SpeedLine {
  double v0, w0, dv, dw;  // speeds at step k: v0 + dv k, w0 + dw k (the kernel's form)
  double at(double k) const {
    const double v = v0 + dv * k, w = w0 + dw * k;
    return std::sqrt(v * v + w * w);
  }
};

// The speed as sqrt(q2 (k - k_star)^2 + q2 width^2): least at k_star, rounded over width.
struct SpeedShape {
  double q2, sqrt_q2, cross, k_star, width;
};

// Compensated (TwoSum) in double: as exact as long double here, at half the cost.
long double direct_sum(const SpeedLine& s, std::int64_t first, std::int64_t last) {
  double sum = 0.0, compensation = 0.0;
  for (std::int64_t k = first; k <= last; ++k) {
    const double x = s.at(double(k));
    const double t = sum + x;
    const double bp = t - sum;
    compensation += (sum - (t - bp)) + (x - bp);
    sum = t;
  }
  return static_cast<long double>(sum) + compensation;
}

// The Euler-Maclaurin terms at step e, sum_j B_2j/(2j) F^(2j-1)(e) / (2j-1)!, from the
// Taylor coefficients F(e + t) = sum a_m t^m: F^2 is the quadratic, so
// 2 a_0 a_m = (its t^m coefficient) - sum_{i=1}^{m-1} a_i a_{m-i}. The terms' envelope falls
// at least 70-fold per term (branch points >= 24 steps away): stop after two in a row below
// `negligible` (one alone may be a zero of that coefficient, as a_5 has at |t| = 1.15 width).
double em_endpoint_terms(const SpeedLine& s, const SpeedShape& shape, double e, double negligible) {
  double a[kTaylorOrder + 1];
  const double v = s.v0 + s.dv * e, w = s.w0 + s.dw * e;
  a[0] = std::sqrt(v * v + w * w);
  a[1] = (v * s.dv + w * s.dw) / a[0];
  a[2] = shape.cross * shape.cross / (2.0 * a[0] * a[0] * a[0]);  // Lagrange: no cancellation
  double terms = kEmWeights[0] * a[1];
  int small_in_a_row = std::abs(terms) < negligible ? 1 : 0;
  const double inv_2a0 = 0.5 / a[0];
  for (int m = 3; m <= kTaylorOrder; ++m) {
    double sum = 0.0;
    for (int i = 1; i < m - i; ++i) sum += a[i] * a[m - i];
    sum *= 2.0;
    if (m % 2 == 0) sum += a[m / 2] * a[m / 2];
    a[m] = -sum * inv_2a0;
    if (m % 2 == 1) {
      const double term = kEmWeights[(m - 1) / 2] * a[m];
      terms += term;
      small_in_a_row = std::abs(term) < negligible ? small_in_a_row + 1 : 0;
      if (small_in_a_row == 2) break;
    }
  }
  return terms;
}

// sum_{k=first..last} F(k) by Euler-Maclaurin: every point of [first, last] is at least
// kBendSteps from the branch points k_star +- i width.
long double em_sum(const SpeedLine& s, const SpeedShape& shape, std::int64_t first, std::int64_t last) {
  if (first > last) return 0.0L;
  if (last - first < 8) return direct_sum(s, first, last);
  const double fa = s.at(double(first)), fb = s.at(double(last));
  const double length = double(last - first);
  const double ta = double(first) - shape.k_star, tb = double(last) - shape.k_star;
  const double t_sum = double(first + last) - 2.0 * shape.k_star;
  // Integral = (t F |_a^b + q2 width^2 / sqrt(q2) asinh(t / width) |_a^b) / 2, each part as
  // a product of positive factors (no difference of large values).
  const double tf = length * (0.5 * (fa + fb) + shape.q2 * t_sum * t_sum / (2.0 * (fa + fb)));
  double asinh_diff = 0.0;
  if (shape.width > 0.0) {
    if (ta >= 0.0) {
      asinh_diff =
          std::log1p(length * shape.sqrt_q2 * (1.0 + shape.sqrt_q2 * t_sum / (fa + fb)) / (shape.sqrt_q2 * ta + fa));
    } else if (tb <= 0.0) {
      asinh_diff =
          std::log1p(length * shape.sqrt_q2 * (1.0 - shape.sqrt_q2 * t_sum / (fa + fb)) / (fb - shape.sqrt_q2 * tb));
    } else {  // the least speed inside: here width >= kBendSteps
      asinh_diff = std::asinh(tb / shape.width) + std::asinh(-ta / shape.width);
    }
  }
  const double integral = 0.5 * (tf + shape.sqrt_q2 * shape.width * shape.width * asinh_diff);
  const double negligible = 1e-20 * integral;
  const double correction =
      em_endpoint_terms(s, shape, double(last), negligible) - em_endpoint_terms(s, shape, double(first), negligible);
  return static_cast<long double>(integral) + 0.5L * (static_cast<long double>(fa) + fb) + correction;
}

}  // namespace

CenteredPhasorSums centered_phasor_sums(double turn_rad, std::int64_t n) {
  return centered_sums(0.0, turn_rad, std::max<std::int64_t>(1, n));
}

double speed_sum(double v0_mps, double w0_mps, double dv_mps, double dw_mps, std::int64_t n) {
  const SpeedLine s{v0_mps, w0_mps, dv_mps, dw_mps};
  if (n <= kDirectSteps) return double(direct_sum(s, 1, n));
  const double steps = double(n);
  const double q2 = dv_mps * dv_mps + dw_mps * dw_mps;
  // Speed within 1e-9 of constant: the curvature adds below 1e-19, so n times the mid speed.
  if (q2 * steps * steps <= 1e-18 * (v0_mps * v0_mps + w0_mps * w0_mps)) return steps * s.at(0.5 * (steps + 1.0));
  SpeedShape shape{};
  shape.q2 = q2;
  shape.sqrt_q2 = std::sqrt(q2);
  shape.cross = difference_of_products(v0_mps, dw_mps, w0_mps, dv_mps);  // same at every k
  shape.k_star = -(v0_mps * dv_mps + w0_mps * dw_mps) / q2;
  shape.width = std::abs(shape.cross) / q2;
  if (shape.width < kBendSteps) {
    // The square root bends within a few steps of k_star (a corner when width = 0): sum
    // those steps, Euler-Maclaurin on either side.
    const double lo = std::max(1.0, std::ceil(shape.k_star - kBendSteps));
    const double hi = std::min(steps, std::floor(shape.k_star + kBendSteps));
    if (lo <= hi) {
      const auto a = std::int64_t(lo), b = std::int64_t(hi);
      return double(em_sum(s, shape, 1, a - 1) + direct_sum(s, a, b) + em_sum(s, shape, b + 1, n));
    }
  }
  return double(em_sum(s, shape, 1, n));
}

}  // namespace detail

Vec3 euler_displacement_closed_form(const Segment& s, std::int64_t steps) {
  const std::int64_t n = std::max<std::int64_t>(1, steps);
  const double duration_s = s.duration_s;
  const double dv_mps = s.v_hor1_mps - s.v_hor0_mps;
  const double dw_mps = s.v_vert1_mps - s.v_vert0_mps;
  const detail::CenteredPhasorSums sums = detail::centered_sums(s.heading0_rad, s.heading1_rad - s.heading0_rad, n);
  const double mid_weight = 0.5 + 0.5 / double(n);  // (n+1) / (2n): the mean of k/n
  const double v_mid_mps = s.v_hor0_mps + dv_mps * mid_weight;
  // (1/n) sum v_k e^{i h_k} = e^{i mid} (along + i across)
  const double along_mps = v_mid_mps * sums.d;
  const double across_mps = dv_mps * sums.e;
  const double c = std::cos(sums.mid_angle_rad), sn = std::sin(sums.mid_angle_rad);
  return Vec3{duration_s * (c * along_mps - sn * across_mps), duration_s * (sn * along_mps + c * across_mps),
              duration_s * (s.v_vert0_mps + dw_mps * mid_weight)};
}

double euler_path_length_closed_form(const Segment& s, std::int64_t steps) {
  const std::int64_t n = std::max<std::int64_t>(1, steps);
  const double steps_d = double(n);
  const double sum = detail::speed_sum(s.v_hor0_mps, s.v_vert0_mps, (s.v_hor1_mps - s.v_hor0_mps) / steps_d,
                                       (s.v_vert1_mps - s.v_vert0_mps) / steps_d, n);
  return sum * (s.duration_s / steps_d);
}

EulerManeuverSum euler_maneuver_closed_form(const Segment& segment, std::int64_t steps) {
  return EulerManeuverSum{euler_displacement_closed_form(segment, steps),
                          euler_path_length_closed_form(segment, steps)};
}

FinalPosition euler_final_closed_form(const FlightPlan& plan, int steps_per_maneuver) {
  const std::int64_t n = std::max(1, steps_per_maneuver);
  long double x = 0.0L, y = 0.0L, z = 0.0L, path = 0.0L;  // a few digits more across maneuvers
  for (int m = 1; m <= plan.maneuver_count(); ++m) {
    const EulerManeuverSum r = euler_maneuver_closed_form(segment_of(plan, m), n);
    x += r.displacement.x;
    y += r.displacement.y;
    z += r.displacement.z;
    path += r.path_length_m;
  }
  return FinalPosition{Vec3{double(x), double(y), double(z)}, double(path)};
}

}  // namespace gyropanel
