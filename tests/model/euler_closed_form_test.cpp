// The closed-form Euler sums against the Euler steps summed one by one: a long-double loop
// with compensated sums written here from the scheme's definition, the plain loop
// (integrate_final_direct) and the blocked kernel (integrate_final); and the closed form's
// distance to the exact solution against the first-order error law C / n out to n = 1e9.
#include "gyropanel/model/euler_closed_form.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/segment.hpp"
#include "support/plan_builders.hpp"
#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

using test::bundled_flight;

using test::kPi;
constexpr double kTwoPi = 2.0 * kPi;

// The brief's bar: agreement with the summed loop to 1e-9 of the path length.
constexpr double kRequired = 1e-9;
// What the closed form should reach against the long-double loop: about 45 rounding errors
// of double (each sum is a handful of correctly rounded operations on O(1) factors; the
// largest gap seen is 5.6e-16).
constexpr double kTight = 1e-14;

const std::vector<int> kStepCounts = {1, 2, 3, 7, 10, 100, 1000, 10'000, 100'000, 1'000'000};

// ---- reference loops ------------------------------------------------------------------

// Neumaier's compensated sum in long double.
struct CompensatedSum {
  long double sum = 0.0L, compensation = 0.0L;
  void add(long double x) {
    const long double t = sum + x;
    if (std::fabs(sum) >= std::fabs(x))
      compensation += (sum - t) + x;
    else
      compensation += (x - t) + sum;
    sum = t;
  }
  long double value() const { return sum + compensation; }
};

struct LongResult {
  long double x = 0, y = 0, z = 0, path = 0;
  LongResult& operator+=(const LongResult& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    path += o.path;
    return *this;
  }
};

// The end-of-step Euler steps of one maneuver, one sincos per step, everything in long
// double: step k uses v0 + dv k/n, w0 + dw k/n, h0 + dh k/n with the changes dv, dw, dh
// taken in double as the kernel takes them.
LongResult reference_steps(const Segment& s, std::int64_t n) {
  const long double dv = s.v_hor1_mps - s.v_hor0_mps, dw = s.v_vert1_mps - s.v_vert0_mps;
  const long double dh = s.heading1_rad - s.heading0_rad;
  CompensatedSum x, y, z, path;
  for (std::int64_t k = 1; k <= n; ++k) {
    const long double f = static_cast<long double>(k) / n;
    const long double v = s.v_hor0_mps + dv * f, w = s.v_vert0_mps + dw * f;
    const long double h = s.heading0_rad + dh * f;
    x.add(v * std::cos(h));
    y.add(v * std::sin(h));
    z.add(w);
    path.add(std::sqrt(v * v + w * w));
  }
  const long double dt = static_cast<long double>(s.duration_s) / n;
  return {x.value() * dt, y.value() * dt, z.value() * dt, path.value() * dt};
}

// The same in blocks of 1024 steps (one sincos per block, rotated by a per-maneuver table),
// block sums plain and the blocks compensated: fast enough for 1e8 steps.
LongResult reference_steps_blocked(const Segment& s, std::int64_t n) {
  constexpr int kBlock = 1024;
  const long double dv = static_cast<long double>(s.v_hor1_mps - s.v_hor0_mps) / n;
  const long double dw = static_cast<long double>(s.v_vert1_mps - s.v_vert0_mps) / n;
  const long double dh = s.heading1_rad - s.heading0_rad;
  static long double cos_j[kBlock], sin_j[kBlock];
  for (int j = 0; j < kBlock; ++j) {
    cos_j[j] = std::cos(dh * j / n);
    sin_j[j] = std::sin(dh * j / n);
  }
  CompensatedSum x, y, z, path;
  for (std::int64_t k0 = 1; k0 <= n; k0 += kBlock) {
    const int count = int(std::min<std::int64_t>(kBlock, n - k0 + 1));
    const long double base = s.heading0_rad + dh * static_cast<long double>(k0) / n;
    const long double cb = std::cos(base), sb = std::sin(base);
    long double sc = 0, ss = 0, sw = 0, sp = 0;
    for (int j = 0; j < count; ++j) {
      const long double k = static_cast<long double>(k0 + j);
      const long double v = s.v_hor0_mps + dv * k, w = s.v_vert0_mps + dw * k;
      sc += v * cos_j[j];
      ss += v * sin_j[j];
      sw += w;
      sp += std::sqrt(v * v + w * w);
    }
    x.add(cb * sc - sb * ss);
    y.add(sb * sc + cb * ss);
    z.add(sw);
    path.add(sp);
  }
  const long double dt = static_cast<long double>(s.duration_s) / n;
  return {x.value() * dt, y.value() * dt, z.value() * dt, path.value() * dt};
}

// long double sincos costs about 0.2 us: the blocked loop beyond 20 000 steps (the two are
// held together in EulerClosedFormLargeN.BlockedReferenceMatchesThePlainOne).
LongResult reference(const Segment& s, std::int64_t n) {
  return n <= 20'000 ? reference_steps(s, n) : reference_steps_blocked(s, n);
}

LongResult reference_plan(const FlightPlan& plan, std::int64_t n) {
  LongResult total;
  for (const Segment& s : segments_of(plan)) total += reference(s, n);
  return total;
}
LongResult reference_plan_plain(const FlightPlan& plan, std::int64_t n) {
  LongResult total;
  for (const Segment& s : segments_of(plan)) total += reference_steps(s, n);
  return total;
}
LongResult reference_plan_blocked(const FlightPlan& plan, std::int64_t n) {
  LongResult total;
  for (const Segment& s : segments_of(plan)) total += reference_steps_blocked(s, n);
  return total;
}

// The yardstick of "relative to the path length": the exact path length, which does not
// vanish with n (one step of a deceleration to rest flies no path at all).
double exact_path_m(const Segment& s) { return integrate_exact(s).path_m; }
double exact_path_m(const FlightPlan& plan) { return integrate_final(plan, {1, Integrator::Exact}).path_length_m; }

// ---- comparisons ----------------------------------------------------------------------

double distance(const Vec3& a, const LongResult& b) {
  return double(std::hypot(std::hypot(a.x - b.x, a.y - b.y), a.z - b.z));
}

// Largest component difference, relative to scale_m.
double relative_gap(const Vec3& p, double path_m, const LongResult& ref, double scale_m) {
  const double gaps[4] = {double(std::fabs(p.x - ref.x)), double(std::fabs(p.y - ref.y)),
                          double(std::fabs(p.z - ref.z)), double(std::fabs(path_m - ref.path))};
  return *std::max_element(gaps, gaps + 4) / scale_m;
}
double relative_gap(const FinalPosition& a, const FinalPosition& b, double scale_m) {
  const LongResult ref{b.position.x, b.position.y, b.position.z, b.path_length_m};
  return relative_gap(a.position, a.path_length_m, ref, scale_m);
}

std::string safe_name(std::string name) {
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

// ---- the heading sums -----------------------------------------------------------------

struct LoopSums {
  long double d, e;          // sum_j cos(j phi) / n, sum_j j sin(j phi) / n^2, j = k - (n+1)/2
  long double s0_re, s0_im;  // sum_k e^{i k phi} / n
  long double s1_re, s1_im;  // sum_k k e^{i k phi} / n^2
};
LoopSums loop_sums(double turn_rad, std::int64_t n) {
  CompensatedSum d, e, s0_re, s0_im, s1_re, s1_im;
  const long double turn = turn_rad;
  for (std::int64_t k = 1; k <= n; ++k) {
    const long double two_j = 2.0L * k - n - 1.0L;  // 2j, an integer
    const long double a = two_j * turn / (2.0L * n);
    d.add(std::cos(a));
    e.add(0.5L * two_j * std::sin(a));
    const long double b = k * turn / n;
    s0_re.add(std::cos(b));
    s0_im.add(std::sin(b));
    s1_re.add(k * std::cos(b));
    s1_im.add(k * std::sin(b));
  }
  const long double nl = n, n2 = nl * nl;
  return {d.value() / nl,     e.value() / n2,     s0_re.value() / nl,
          s0_im.value() / nl, s1_re.value() / n2, s1_im.value() / n2};
}

std::vector<double> turns_for(std::int64_t n) {
  const double nd = double(n);
  std::vector<double> turns = {0.0,  1e-300, 1e-70, 1e-20, 1e-12, 1e-9, -1e-9,  1e-6,    1e-3,     0.3,
                               -0.7, 1.0,    2.0,   kPi,   -kPi,  3.5,  kTwoPi, -kTwoPi, 20 * kPi, -20 * kPi};
  // phi = turn / n on and next to multiples of 2 pi, where sin(phi / 2) = 0 (aliasing), and at
  // 2 pi / m for small m.
  for (double k : {1.0, -1.0, 2.0, 3.0})
    for (double off : {0.0, 1e-12, -1e-9, 1e-6, 1e-3}) turns.push_back(k * kTwoPi * nd + off);
  for (double m : {2.0, 3.0, 4.0, 5.0, 7.0}) turns.push_back(kTwoPi * nd / m);
  turns.push_back(kTwoPi * nd * 3.0 / 2.0);
  turns.push_back(kPi * nd + 1e-9);
  return turns;
}

TEST(EulerClosedFormSums, CenteredSumsMatchTheLoop) {
  for (std::int64_t n : {1, 2, 3, 4, 7, 10, 63, 64, 65, 100, 1000, 10'000}) {
    for (double turn : turns_for(n)) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", turn = " + std::to_string(turn));
      const detail::CenteredPhasorSums c = detail::centered_phasor_sums(turn, n);
      const LoopSums l = loop_sums(turn, n);
      // The sums themselves, through the mid angle: sum e^{ik phi} = n e^{i theta} d and
      // sum k e^{ik phi} = n^2 e^{i theta} ((n+1)/(2n) d + i e); at most 1 in size, so
      // absolute tolerances.
      const double ct = std::cos(c.mid_angle_rad), st = std::sin(c.mid_angle_rad);
      const double along = (0.5 + 0.5 / double(n)) * c.d;
      EXPECT_NEAR(ct * c.d, double(l.s0_re), kTight);
      EXPECT_NEAR(st * c.d, double(l.s0_im), kTight);
      EXPECT_NEAR(ct * along - st * c.e, double(l.s1_re), kTight);
      EXPECT_NEAR(st * along + ct * c.e, double(l.s1_im), kTight);
      // d and e alone when phi is in [-pi, pi]: beyond, phi is reduced by whole turns, which
      // flips the sign of e^{i j phi} for the half-integer j of an even n (and of theta).
      if (std::abs(turn / double(n)) < kPi) {
        EXPECT_NEAR(c.d, double(l.d), kTight);
        EXPECT_NEAR(c.e, double(l.e), kTight);
      }
    }
  }
}

TEST(EulerClosedFormSums, DerivativeTermAgainstItsSeries) {
  // For small phi, E = sum_j j sin(j phi) = phi sum j^2 - phi^3/6 sum j^4 + ..., with
  // sum j^2 = n (n^2 - 1) / 12 and sum j^4 = n (n^2 - 1)(3 n^2 - 7) / 240 over the centered j.
  // Here phi sum j^2 and phi^3 sum j^4 differ by 1e-12 and more: two terms are exact to
  // far below the tolerance, and this is where 1 - e^{i phi} forms lose everything.
  for (std::int64_t n : {2, 3, 10, 1000, 1'000'000, 1'000'000'000}) {
    for (double turn : {1e-300, -1e-70, 1e-20, 1e-9, 1e-6, -1e-5, 1e-4}) {
      const long double nl = n, phi = turn / nl;
      const long double sum_j2 = nl * (nl * nl - 1) / 12, sum_j4 = nl * (nl * nl - 1) * (3 * nl * nl - 7) / 240;
      const long double e_series = (phi * sum_j2 - phi * phi * phi / 6 * sum_j4) / (nl * nl);
      const detail::CenteredPhasorSums c = detail::centered_phasor_sums(turn, n);
      EXPECT_NEAR(c.e / double(e_series), 1.0, 1e-14) << "n = " << n << ", turn = " << turn;
      // And D = n - phi^2/2 sum j^2 + ...
      const long double d_series = 1 - phi * phi / 2 * sum_j2 / nl;
      EXPECT_NEAR(c.d, double(d_series), 1e-15) << "n = " << n << ", turn = " << turn;
    }
  }
}

// ---- the path length's sum ------------------------------------------------------------

long double loop_speed_sum(double v0, double w0, double dv, double dw, std::int64_t n) {
  CompensatedSum s;
  for (std::int64_t k = 1; k <= n; ++k) {
    const long double v = v0 + static_cast<long double>(dv) * k, w = w0 + static_cast<long double>(dw) * k;
    s.add(std::sqrt(v * v + w * w));
  }
  return s.value();
}

TEST(EulerClosedFormSpeedSum, MatchesTheLoopAroundTheLeastSpeed) {
  // Speed^2 = |q|^2 ((k - k_star)^2 + width^2): the least speed at step k_star, a corner when
  // width = 0. k_star before, at, inside and after the steps and on both edges of the summed
  // window (24 steps); widths either side of the 24-step switch.
  for (std::int64_t n : {65, 100, 1000, 10'000, 100'000}) {
    const double nd = double(n);
    const double per_step = 50.0 / nd;  // the speed changes by about 50 m/s over the maneuver
    for (double k_star : {-1e6 * nd, -3 * nd, -25.0, -23.5, 0.0, 0.5, 1.0, 10.0, 30.3, 0.5 * nd, nd - 7.5, nd,
                          nd + 23.0, nd + 25.5, 4 * nd}) {
      for (double width : {0.0, 0.1, 1.0, 10.0, 23.9, 24.1, 100.0, 1e4, 1e8}) {
        for (double direction : {0.3, 2.0}) {
          const double dv = per_step * std::cos(direction), dw = per_step * std::sin(direction);
          // p = -k_star q + width perp(q): least speed width |q| at k_star.
          const double v0 = -k_star * dv - width * dw, w0 = -k_star * dw + width * dv;
          const double closed = detail::speed_sum(v0, w0, dv, dw, n);
          const long double loop = loop_speed_sum(v0, w0, dv, dw, n);
          EXPECT_NEAR(closed / double(loop), 1.0, kTight)
              << "n = " << n << ", k_star = " << k_star << ", width = " << width << ", dir = " << direction;
        }
      }
    }
  }
}

TEST(EulerClosedFormSpeedSum, ConstantAndNearlyConstantSpeeds) {
  for (std::int64_t n : {1, 64, 65, 1000, 1'000'000}) {
    EXPECT_EQ(detail::speed_sum(0, 0, 0, 0, n), 0.0);
    EXPECT_NEAR(detail::speed_sum(30, 40, 0, 0, n), 50.0 * double(n), 1e-15 * 50 * double(n));
    // Changes of 1e-13 m/s per step: the nearly-constant branch for large n.
    const double closed = detail::speed_sum(30, -40, 1e-13, 2e-13, n);
    const long double loop = loop_speed_sum(30, -40, 1e-13, 2e-13, n);
    EXPECT_NEAR(closed / double(loop), 1.0, kTight) << "n = " << n;
  }
}

// ---- whole maneuvers and flights against the loops --------------------------------------

void expect_matches_reference(const Segment& s, std::int64_t n, const std::string& what) {
  const EulerManeuverSum c = euler_maneuver_closed_form(s, n);
  const LongResult ref = reference(s, n);
  const double gap = relative_gap(c.displacement, c.path_length_m, ref, exact_path_m(s));
  EXPECT_LT(gap, kRequired) << what << ", n = " << n;
  // The loop's headings h0 + dh k/n carry long double's rounding, 2^-64 of the heading
  // change, a few times over: the loop's own error when the heading runs to millions of rad.
  const double loop_error = 4 * std::ldexp(std::abs(s.heading1_rad - s.heading0_rad), -64);
  EXPECT_LT(gap, kTight + loop_error) << what << ", n = " << n;
}

class EulerClosedFormShippedFlight : public ::testing::TestWithParam<const char*> {};

TEST_P(EulerClosedFormShippedFlight, MatchesTheSummedLoops) {
  const FlightPlan plan = bundled_flight(GetParam());
  ASSERT_GT(plan.maneuver_count(), 0);
  const double scale = exact_path_m(plan);
  for (int n : kStepCounts) {
    const FinalPosition c = euler_final_closed_form(plan, n);
    const LongResult ref = reference_plan(plan, n);
    const double gap = relative_gap(c.position, c.path_length_m, ref, scale);
    EXPECT_LT(gap, kRequired) << "n = " << n;
    EXPECT_LT(gap, kTight) << "n = " << n;
    // The existing loops, in double: the plain one and the blocked kernel.
    EXPECT_LT(relative_gap(c, integrate_final_direct(plan, {n, Integrator::Euler}), scale), kRequired) << "n = " << n;
    EXPECT_LT(relative_gap(c, integrate_final(plan, {n, Integrator::Euler}), scale), kRequired) << "n = " << n;
  }
}

TEST_P(EulerClosedFormShippedFlight, IsTheSumOfItsManeuvers) {
  const FlightPlan plan = bundled_flight(GetParam());
  ASSERT_GT(plan.maneuver_count(), 0);
  for (int n : {1, 10, 1'000'000'000}) {
    LongResult sum;
    for (const Segment& s : segments_of(plan)) {
      const EulerManeuverSum m = euler_maneuver_closed_form(s, n);
      sum += LongResult{m.displacement.x, m.displacement.y, m.displacement.z, m.path_length_m};
    }
    const FinalPosition c = euler_final_closed_form(plan, n);
    EXPECT_LT(relative_gap(c.position, c.path_length_m, sum, exact_path_m(plan)), 1e-15) << "n = " << n;
  }
}

INSTANTIATE_TEST_SUITE_P(EulerClosedForm, EulerClosedFormShippedFlight, ::testing::ValuesIn(test::kAllFlights),
                         [](const auto& info) { return safe_name(info.param); });

struct SyntheticManeuver {
  const char* name;
  Segment segment;  // v_hor0, v_hor1, v_vert0, v_vert1 (m/s), heading0, heading1 (rad), T (s)
};

const SyntheticManeuver kSynthetic[] = {
    {"straight_constant", {50, 50, 0, 0, 0.3, 0.3, 600}},
    {"straight_speed_ramp", {10, 80, 0, 0, 1.0, 1.0, 300}},
    {"speed_ramp_and_climb_ramp", {10, 80, -5, 12, 2.0, 2.0, 300}},
    {"tiny_turn_1e_9_rad", {60, 70, 3, 3, 0.7, 0.7 + 1e-9, 400}},
    {"tiny_left_turn_decelerating", {90, 20, 0, 0, 1.0, 1.0 - 1e-9, 300}},
    {"half_turn", {50, 40, 2, -3, 0.2, 0.2 + kPi, 200}},
    {"one_full_turn_constant_speed", {50, 50, 0, 0, 0.0, kTwoPi, 120}},
    {"one_full_turn_speed_ramp", {40, 60, 0, 4, -1.0, -1.0 + kTwoPi, 120}},
    {"ten_full_turns", {30, 60, 5, 0, -1.0, -1.0 + 20 * kPi, 1200}},
    {"ten_full_turns_left", {60, 30, 0, 2, 3.0, 3.0 - 20 * kPi, 1200}},
    {"decelerate_to_zero", {60, 0, 0, 0, 0.5, 1.5, 300}},
    {"decelerate_to_zero_and_level_off", {60, 0, 5, 0, 0.5, 1.5, 300}},
    {"from_rest_climbing", {0, 100, 0, 10, 0.0, 0.4, 60}},
    {"hover_climb_to_descent", {0, 0, 5, -5, 0.0, 1.0, 100}},
    {"near_hover_climb_to_descent", {1e-3, 1e-3, 5, -5, 0.0, 1.0, 100}},
    {"slow_two_turns_climb_to_descent", {80, 5, -3, 3, 0.0, 4 * kPi, 500}},
    // An unwrapped start heading a thousand turns round: the mid-step heading must keep
    // its digits (a double near 6283 rad is good to 5e-13 only).
    {"start_heading_a_thousand_turns_round", {50, 60, 1, 2, 6283.2, 6284.2, 300}},
};

void PrintTo(const SyntheticManeuver& m, std::ostream* os) { *os << m.name; }

class EulerClosedFormSynthetic : public ::testing::TestWithParam<SyntheticManeuver> {};

TEST_P(EulerClosedFormSynthetic, MatchesTheSummedLoop) {
  for (int n : kStepCounts) expect_matches_reference(GetParam().segment, n, GetParam().name);
}

TEST_P(EulerClosedFormSynthetic, MatchesTheKernelAsAOneManeuverPlan) {
  const Segment& s = GetParam().segment;
  FlightPlan plan;
  Maneuver from, to;
  from.v_hor_mps = s.v_hor0_mps;
  from.v_vert_mps = s.v_vert0_mps;
  from.heading_deg = s.heading0_rad * 180 / kPi;
  to.v_hor_mps = s.v_hor1_mps;
  to.v_vert_mps = s.v_vert1_mps;
  to.heading_deg = s.heading1_rad * 180 / kPi;
  to.duration_s = s.duration_s;
  plan.maneuvers = {from, to};
  const double scale = exact_path_m(plan);
  for (int n : {1, 7, 64, 65, 1000, 100'000}) {
    const FinalPosition c = euler_final_closed_form(plan, n);
    EXPECT_LT(relative_gap(c, integrate_final(plan, {n, Integrator::Euler}), scale), kRequired) << "n = " << n;
    EXPECT_LT(relative_gap(c, integrate_final_direct(plan, {n, Integrator::Euler}), scale), kRequired) << "n = " << n;
  }
}

INSTANTIATE_TEST_SUITE_P(EulerClosedForm, EulerClosedFormSynthetic, ::testing::ValuesIn(kSynthetic),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(EulerClosedFormAliasing, TurnsOfWholeFractionsOfATurnPerStep) {
  // Heading change 2 pi n j / m: every step turns j/m of a turn. m = 1 is the aliasing case
  // (sin(phi/2) = 0: every step on the start heading, up to the rounding of 2 pi n), m = 2
  // flips the heading every step.
  for (int n : kStepCounts) {
    if (n > 100'000) continue;  // 1e6 below, without the offsets
    const std::initializer_list<std::pair<int, int>> fractions = {{1, 1}, {-1, 1}, {3, 1}, {1, 2},
                                                                  {3, 2}, {1, 3},  {2, 3}, {1, 4}};
    for (auto [j, m] : fractions) {
      const double turn = kTwoPi * n * j / m;
      for (double offset : {0.0, 1e-9, -1e-4}) {
        const Segment s{40, 70, -2, 6, 0.4, 0.4 + turn + offset, 300};
        expect_matches_reference(
            s, n, std::to_string(j) + "/" + std::to_string(m) + " turn per step, offset " + std::to_string(offset));
      }
    }
  }
  for (auto [j, m] : {std::pair{1, 1}, std::pair{1, 2}, std::pair{2, 3}}) {
    const int n = 1'000'000;
    const Segment s{40, 70, -2, 6, 0.4, 0.4 + kTwoPi * n * j / m, 300};
    expect_matches_reference(s, n, std::to_string(j) + "/" + std::to_string(m) + " turn per step");
  }
}

// ---- conventions, by hand -------------------------------------------------------------

TEST(EulerClosedForm, OneStepTakesTheEndValues) {
  const Segment s{20, 80, -4, 6, 0.25, 1.75, 90};
  const EulerManeuverSum c = euler_maneuver_closed_form(s, 1);
  EXPECT_NEAR(c.displacement.x, 90 * 80 * std::cos(1.75), 1e-11);
  EXPECT_NEAR(c.displacement.y, 90 * 80 * std::sin(1.75), 1e-11);
  EXPECT_NEAR(c.displacement.z, 90 * 6, 1e-11);
  EXPECT_NEAR(c.path_length_m, 90 * std::hypot(80.0, 6.0), 1e-11);
}

TEST(EulerClosedForm, TwoStepsTakeTheMidAndEndValues) {
  const Segment s{20, 80, -4, 6, 0.25, 1.75, 90};
  const EulerManeuverSum c = euler_maneuver_closed_form(s, 2);
  // Step 1 ends at half way: 50 m/s, 1 m/s, heading 1.0; step 2 at the end.
  EXPECT_NEAR(c.displacement.x, 45 * (50 * std::cos(1.0) + 80 * std::cos(1.75)), 1e-11);
  EXPECT_NEAR(c.displacement.y, 45 * (50 * std::sin(1.0) + 80 * std::sin(1.75)), 1e-11);
  EXPECT_NEAR(c.displacement.z, 45 * (1 + 6), 1e-11);
  EXPECT_NEAR(c.path_length_m, 45 * (std::hypot(50.0, 1.0) + std::hypot(80.0, 6.0)), 1e-11);
}

TEST(EulerClosedForm, FullTurnAtConstantSpeedEndsWhereItStarted) {
  // The n headings 2 pi k / n are the n-th roots of unity: their sum is zero for n >= 2.
  for (std::int64_t n : std::initializer_list<std::int64_t>{2, 3, 7, 1000, 1'000'000'000, std::int64_t(1) << 40}) {
    const Segment s{50, 50, 0, 0, 0.3, 0.3 + kTwoPi, 120};
    const Vec3 d = euler_displacement_closed_form(s, n);
    EXPECT_NEAR(d.x, 0.0, 1e-15 * 6000) << "n = " << n;
    EXPECT_NEAR(d.y, 0.0, 1e-15 * 6000) << "n = " << n;
    EXPECT_NEAR(euler_path_length_closed_form(s, n), 6000.0, 1e-15 * 6000) << "n = " << n;
  }
}

TEST(EulerClosedForm, HeadingIsClockwiseFromNorth) {
  // x north, y east: heading 90 degrees flies east, 180 south.
  const Vec3 east = euler_displacement_closed_form(Segment{10, 10, 0, 0, kPi / 2, kPi / 2, 100}, 10);
  EXPECT_NEAR(east.x, 0.0, 1e-12);
  EXPECT_NEAR(east.y, 1000.0, 1e-12);
  const Vec3 south = euler_displacement_closed_form(Segment{10, 10, 0, 0, kPi, kPi, 100}, 10);
  EXPECT_NEAR(south.x, -1000.0, 1e-12);
  EXPECT_NEAR(south.y, 0.0, 1e-12);
}

TEST(EulerClosedForm, PlanEdgesAsTheKernel) {
  // Row 0 is the start only; no maneuvers, no motion; step counts below 1 are 1.
  FlightPlan start_only;
  start_only.maneuvers.resize(1);
  start_only.maneuvers[0].v_hor_mps = 50;
  const FinalPosition none = euler_final_closed_form(start_only, 100);
  EXPECT_EQ(none.position.x, 0.0);
  EXPECT_EQ(none.path_length_m, 0.0);
  EXPECT_EQ(euler_final_closed_form(FlightPlan{}, 100).path_length_m, 0.0);
  const FlightPlan plan = bundled_flight("flight1.csv");
  for (int n : {0, -5}) {
    EXPECT_LT(relative_gap(euler_final_closed_form(plan, n), integrate_final(plan, {n, Integrator::Euler}),
                           exact_path_m(plan)),
              1e-15);
    EXPECT_LT(relative_gap(euler_final_closed_form(plan, n), euler_final_closed_form(plan, 1), exact_path_m(plan)),
              1e-15);
  }
}

// ---- large n: accuracy against the kernel and the error law ------------------------------

// Flight 1's first two maneuvers: take-off roll, then a climbing, accelerating 40-degree turn.
FlightPlan small_flight() {
  FlightPlan plan = bundled_flight("flight1.csv");
  plan.maneuvers.resize(std::min<std::size_t>(plan.maneuvers.size(), 3));
  return plan;
}

TEST(EulerClosedFormLargeN, BlockedReferenceMatchesThePlainOne) {
  const FlightPlan plan = small_flight();
  ASSERT_EQ(plan.maneuver_count(), 2);
  for (int n : {1000, 100'000}) {
    const LongResult plain = reference_plan_plain(plan, n), blocked = reference_plan_blocked(plan, n);
    const Vec3 p{double(plain.x), double(plain.y), double(plain.z)};
    EXPECT_LT(relative_gap(p, double(plain.path), blocked, exact_path_m(plan)), 1e-16) << "n = " << n;
  }
  // And on ten turns, and on 1/3 turn per step.
  for (const Segment& s :
       {Segment{30, 60, 5, 0, -1.0, -1.0 + 20 * kPi, 1200}, Segment{40, 70, -2, 6, 0.4, 0.4 + kTwoPi * 1e5 / 3, 300}}) {
    const LongResult plain = reference_steps(s, 100'000), blocked = reference_steps_blocked(s, 100'000);
    const Vec3 p{double(plain.x), double(plain.y), double(plain.z)};
    EXPECT_LT(relative_gap(p, double(plain.path), blocked, exact_path_m(s)), 1e-16);
  }
}

TEST(EulerClosedFormLargeN, AtLeastAsAccurateAsTheKernelAt1e8) {
  const FlightPlan plan = small_flight();
  ASSERT_EQ(plan.maneuver_count(), 2);
  constexpr int n = 100'000'000;
  const LongResult ref = reference_plan_blocked(plan, n);
  const FinalPosition closed = euler_final_closed_form(plan, n);
  const FinalPosition kernel = integrate_final(plan, {n, Integrator::Euler});
  const double closed_position = distance(closed.position, ref), kernel_position = distance(kernel.position, ref);
  const double closed_path = double(std::fabs(closed.path_length_m - ref.path));
  const double kernel_path = double(std::fabs(kernel.path_length_m - ref.path));
  std::printf(
      "n = 1e8, path %.6f m: position error closed form %.3g m, kernel %.3g m; "
      "path length error closed form %.3g m, kernel %.3g m\n",
      double(ref.path), closed_position, kernel_position, closed_path, kernel_path);
  EXPECT_LE(closed_position, kernel_position);
  EXPECT_LE(closed_path, kernel_path);
  EXPECT_LT(relative_gap(closed.position, closed.path_length_m, ref, exact_path_m(plan)), kTight);
}

class EulerClosedFormErrorLaw : public ::testing::TestWithParam<const char*> {};

TEST_P(EulerClosedFormErrorLaw, DistanceToExactIsCOverNOutTo1e9) {
  const FlightPlan plan = bundled_flight(GetParam());
  ASSERT_GT(plan.maneuver_count(), 0);
  const FinalPosition exact = integrate_final(plan, {1, Integrator::Exact});
  auto error_vector = [&](int n) {
    const FinalPosition c = euler_final_closed_form(plan, n);
    return Vec3{c.position.x - exact.position.x, c.position.y - exact.position.y, c.position.z - exact.position.z};
  };
  // error(n) = C/n + C2/n^2 + ...: n error(n) = C + C2/n, so Richardson on n = 1e4 and 1e5
  // removes C2 (left: C3 / 1e9, relative).
  const Vec3 e4 = error_vector(10'000), e5 = error_vector(100'000);
  const Vec3 c{(1e6 * e5.x - 1e4 * e4.x) / 9, (1e6 * e5.y - 1e4 * e4.y) / 9, (1e6 * e5.z - 1e4 * e4.z) / 9};
  const double c_m = std::hypot(std::hypot(c.x, c.y), c.z);
  ASSERT_GT(c_m, 1.0);
  for (int n : {100'000'000, 1'000'000'000}) {
    const Vec3 e = error_vector(n);
    const double ratio = std::hypot(std::hypot(e.x, e.y), e.z) / (c_m / n);
    std::printf("%s: C = %.6f m, n = %d: |closed form - exact| / (C/n) - 1 = %.2e\n", GetParam(), c_m, n, ratio - 1);
    EXPECT_NEAR(ratio, 1.0, 0.01) << "n = " << n;
  }
}

INSTANTIATE_TEST_SUITE_P(EulerClosedForm, EulerClosedFormErrorLaw, ::testing::ValuesIn(test::kAllFlights),
                         [](const auto& info) { return safe_name(info.param); });

// Its cost (about 100-150 ns a maneuver at any n_p) is measured by bench/kinematics_bench's
// BM_EulerClosedForm (docs/performance.md), not asserted here: a wall-clock bound fails on a
// loaded machine and under the sanitizers.

}  // namespace
}  // namespace gyropanel
