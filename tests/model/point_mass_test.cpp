// The point-mass aircraft against numbers computed here from the profile's constants alone:
// neutral controls hold the height and heading, a held bank turns at g tan(phi) / V, full
// throttle settles where the propeller's thrust equals drag, and a full-throttle climb at the best-climb speed
// rises at the excess-power rate (docs/flying.md lists the measured figures).
#include "gyropanel/model/point_mass.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/fly_schedule.hpp"
#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

using test::kG, test::kPi;
constexpr double kStartHeightM = 1000.0;

const AircraftProfile& trainer() { return default_aircraft_profile(); }

// The oracle's own polar, D = q S (CD0 + k CL^2), and full-throttle thrust from the fixed-pitch
// propeller's closed form (docs/flying.md, engine.hpp), computed here from the profile's numbers:
// the shaft power P = P0 (1.132 sigma - 0.132) (Gagg-Ferrar) turns the propeller at the n (rev/s)
// with P = K sigma (n^3 - b V n^2), and it gives T = K_T sigma n (n - b_T V). K = P0 / n_s^3 (full
// power at rest turns n_s), b so that full power at V_m turns n_m (rpm_max), K_T = T_s / n_s^2
// (the static thrust), b_T so that full power at V_m gives T V_m = eta P0.
double oracle_drag_n(double v, double rho, double n = 1.0) {
  const RealInstrumentParams& p = trainer().instrument_params;
  const double qs = 0.5 * rho * v * v * p.wing_area_m2;
  const double cl = n * p.mass_kg * kG / qs;
  return qs * (p.cd0 + p.induced_drag_k * cl * cl);
}
double oracle_thrust_n(double v, double rho) {
  const RealInstrumentParams& p = trainer().instrument_params;
  const double p0_w = p.max_power_kw * 1000.0, sigma = rho / 1.225;
  const double n_s = p.static_rpm_full_power / 60.0, n_m = trainer().rpm_max / 60.0;
  const double v_m = p.full_power_rpm_max_speed_kt * 1852.0 / 3600.0;
  const double k = p0_w / (n_s * n_s * n_s), b = (n_m - n_s * n_s * n_s / (n_m * n_m)) / v_m;
  const double k_t = p.static_thrust_n / (n_s * n_s);
  const double b_t = (n_m * n_m - p.prop_efficiency * p0_w / (v_m * k_t)) / (v_m * n_m);
  const double power_w = p0_w * (1.132 * sigma - 0.132);
  double lo = b * v, hi = b * v + 1000.0;  // n^2 (n - b V) rises from 0 above n = b V
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (k * sigma * mid * mid * (mid - b * v) < power_w ? lo : hi) = mid;
  }
  const double n = 0.5 * (lo + hi);
  return k_t * sigma * n * (n - b_t * v);
}
double oracle_excess_climb_mps(double v, double rho) {
  return (oracle_thrust_n(v, rho) - oracle_drag_n(v, rho)) * v / (trainer().instrument_params.mass_kg * kG);
}

ControlSchedule held(const FlyControls& c, double seconds) {
  return ControlSchedule{{ControlRow{0.0, c, 2}, ControlRow{seconds, c, 3}}};
}

PointMassState cruise_trim() {
  return point_mass_trim(point_mass_aircraft(trainer()), Vec3{0, 0, kStartHeightM}, trainer().cruise_speed_kmh / 3.6,
                         0.0, 0.0);
}

TEST(PointMass, NeutralControlsHoldHeightAndHeadingForFiveMinutes) {
  const PointMassState start = cruise_trim();
  ASSERT_GT(start.throttle, 0.1);
  ASSERT_LT(start.throttle, 1.0);
  const FlownPath path = fly_schedule(point_mass_aircraft(trainer()), start, held({0, 0, start.throttle}, 300.0), 0.0);
  ASSERT_EQ(path.samples.size(), 3001u);
  for (const PointMassState& s : path.samples) {
    ASSERT_NEAR(s.position_m.z, kStartHeightM, 30.0 * 0.3048) << s.t_s;
    ASSERT_NEAR(s.heading_rad * 180.0 / kPi, 0.0, 1.0) << s.t_s;
    ASSERT_NEAR(s.tas_mps, start.tas_mps, 0.05) << s.t_s;  // trimmed: thrust equals drag
  }
  EXPECT_EQ(path.stalled_samples, 0);
}

TEST(PointMass, AHeldBankTurnsAtGTanPhiOverV) {
  const PointMassAircraft a = point_mass_aircraft(trainer());
  for (const double bank_deg : {10.0, 30.0, 45.0, 60.0}) {
    const PointMassState trim = cruise_trim();
    const PointMassState start =
        point_mass_state(a, trim.position_m, trim.tas_mps, 0.0, 0.0, bank_deg * kPi / 180.0, 1.0, 0.0);
    const FlownPath path = fly_schedule(a, start, held({0, 0, 1.0}, 60.0), 0.0);
    for (std::size_t i = 1; i < path.samples.size(); ++i) {
      const PointMassState &p = path.samples[i - 1], &s = path.samples[i];
      const double rate = (s.heading_rad - p.heading_rad) / (s.t_s - p.t_s);
      const double v = 0.5 * (s.tas_mps + p.tas_mps);
      const double expected = kG * std::tan(bank_deg * kPi / 180.0) / v;
      ASSERT_NEAR(rate, expected, 0.02 * expected) << bank_deg << " deg at " << s.t_s << " s";
      ASSERT_NEAR(s.position_m.z, kStartHeightM, 0.01);
    }
  }
}

TEST(PointMass, FullThrottleLevelSettlesWhereThrustEqualsDrag) {
  const double rho = isa_at(kStartHeightM).density_kgm3;
  double lo = 40.0, hi = 120.0;  // T - D falls through zero between them
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (oracle_thrust_n(mid, rho) > oracle_drag_n(mid, rho) ? lo : hi) = mid;
  }
  const double v_max = lo;
  const FlownPath path = fly_schedule(point_mass_aircraft(trainer()), cruise_trim(), held({0, 0, 1.0}, 900.0), 0.0);
  const PointMassState& end = path.samples.back();
  EXPECT_NEAR(end.position_m.z, kStartHeightM, 0.01);
  EXPECT_GT(end.tas_mps, cruise_trim().tas_mps + 5.0);  // it accelerated
  EXPECT_NEAR(end.tas_mps, v_max, 0.10 * v_max);
  EXPECT_NEAR(end.tas_mps, v_max, 0.01 * v_max) << "closer than the issue asks";
}

// Climbs at full throttle holding `v_target` with the elevator, as a pilot does (push when
// slow, damped on the speed's rate), and returns the rate of climb over the last minute.
double climb_rate_holding(double v_target, double& mean_height_m) {
  const PointMassAircraft a = point_mass_aircraft(trainer());
  PointMassState s = point_mass_trim(a, Vec3{0, 0, kStartHeightM}, v_target, 0.0, 0.0);
  double previous_v = s.tas_mps, z_at_240 = 0.0;
  for (int k = 0; k < 30000; ++k) {  // 300 s
    const double accel = (s.tas_mps - previous_v) / kPointMassStepS;
    previous_v = s.tas_mps;
    const double elevator = std::clamp(0.05 * (v_target - s.tas_mps) - 0.5 * accel, -1.0, 1.0);
    point_mass_step(s, a, FlyControls{0.0, elevator, 1.0}, 0.0);
    if (k + 1 == 24000) z_at_240 = s.position_m.z;
  }
  EXPECT_NEAR(s.tas_mps, v_target, 0.5);
  mean_height_m = 0.5 * (z_at_240 + s.position_m.z);
  return (s.position_m.z - z_at_240) / 60.0;
}

TEST(PointMass, AFullThrottleClimbAtBestClimbSpeedRisesAtTheExcessPowerRate) {
  const double rho_start = isa_at(kStartHeightM).density_kgm3;
  // The best-climb speed: where the propeller's thrust curve leaves the most excess power.
  double v_y = 30.0, best = -1e9;
  for (double v = 30.0; v <= 80.0; v += 0.01)
    if (oracle_excess_climb_mps(v, rho_start) > best) best = oracle_excess_climb_mps(v, rho_start), v_y = v;
  double mean_height_m = 0.0;
  const double climb_mps = climb_rate_holding(v_y, mean_height_m);
  const double expected = oracle_excess_climb_mps(v_y, isa_at(mean_height_m).density_kgm3);
  EXPECT_GT(expected, 2.0);
  EXPECT_NEAR(climb_mps, expected, 0.10 * expected);
}

TEST(PointMass, BelowTheStallSpeedTheNoseDropsAndStallIsFlagged) {
  const PointMassAircraft a = point_mass_aircraft(trainer());
  const double rho = isa_at(kStartHeightM).density_kgm3;
  const double v_s = std::sqrt(2.0 * a.mass_kg * kG / (rho * a.wing_area_m2 * a.cl_max));
  EXPECT_NEAR(stall_speed_mps(a, rho), v_s, 1e-9);
  // Idle, the path held level: the speed bleeds off until the wing cannot hold it.
  const FlownPath path = fly_schedule(a, cruise_trim(), held({0, 0, 0.0}, 120.0), 0.0);
  bool stalled = false;
  for (const PointMassState& s : path.samples) {
    if (s.stalled && !stalled) {
      EXPECT_LT(s.tas_mps, v_s * 1.001);
      stalled = true;
    }
  }
  ASSERT_TRUE(stalled);
  EXPECT_LT(path.samples.back().position_m.z, kStartHeightM - 50.0);  // the nose dropped
  EXPECT_GT(path.stalled_samples, 0);
}

TEST(PointMass, TheFieldHoldsTheAircraftUpUntilItFliesOff) {
  const PointMassAircraft a = point_mass_aircraft(trainer());
  PointMassState s = point_mass_state(a, Vec3{0, 0, 0}, 10.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  bool flew = false;
  for (int k = 0; k < 6000 && !flew; ++k) {  // full throttle, the stick back a little once fast
    point_mass_step(s, a, FlyControls{0, s.tas_mps > 30.0 ? -0.2 : 0.0, 1.0}, 0.0);
    ASSERT_GE(s.position_m.z, 0.0);
    if (s.position_m.z == 0.0) {
      EXPECT_FALSE(s.stalled);
    }
    flew = s.position_m.z > 10.0;
  }
  EXPECT_TRUE(flew);
  EXPECT_GT(s.tas_mps, stall_speed_mps(a, isa_at(0).density_kgm3) * 0.99);
}

TEST(PointMass, TheLoadFactorStaysWithinTheLimits) {
  const PointMassAircraft a = point_mass_aircraft(trainer());
  const FlownPath pull =
      fly_schedule(a, point_mass_trim(a, Vec3{0, 0, 1000}, 70.0, 0, 0), held({0, -1.0, 1.0}, 3.0), 0.0);
  for (const PointMassState& s : pull.samples) EXPECT_LE(s.load_factor, a.load_factor_max + 1e-9);
  PointMassState bank = point_mass_state(a, Vec3{0, 0, 1000}, 60.0, 0.0, 0.0, 85.0 * kPi / 180.0, 1.0, 0.0);
  point_mass_step(bank, a, FlyControls{}, 0.0);
  EXPECT_LE(bank.load_factor, a.load_factor_max + 1e-9);
}

TEST(PointMass, TheLoadFactorLimitsAreTheProfiles) {
  AircraftProfile profile = trainer();
  profile.instrument_params.load_factor_max = 2.0;
  profile.instrument_params.load_factor_min = -0.5;
  const PointMassAircraft a = point_mass_aircraft(profile);
  PointMassState pull = point_mass_trim(a, Vec3{0, 0, 1000}, 70.0, 0, 0);
  point_mass_step(pull, a, FlyControls{0, -1.0, 1.0}, 0.0);  // 10 deg/s of path at 70 m/s wants 2.25 g
  EXPECT_DOUBLE_EQ(pull.load_factor, 2.0);
  PointMassState push = point_mass_trim(a, Vec3{0, 0, 1000}, 70.0, 0, 0);
  point_mass_step(push, a, FlyControls{0, 1.0, 1.0}, 0.0);  // wants -0.25 g: within
  EXPECT_GT(push.load_factor, -0.5);
  for (int i = 0; i < 300; ++i) point_mass_step(push, a, FlyControls{0, 1.0, 1.0}, 0.0);
  EXPECT_GE(push.load_factor, -0.5);
}

TEST(PointMass, FullAileronRollsAtTheProfilesRateAndCentredHoldsTheBank) {
  const PointMassAircraft a = point_mass_aircraft(trainer());
  ControlSchedule c{
      {ControlRow{0.0, {1.0, 0, 0.5}, 2}, ControlRow{2.0, {0, 0, 0.5}, 3}, ControlRow{10.0, {0, 0, 0.5}, 4}}};
  const FlownPath path = fly_schedule(a, cruise_trim(), c, 0.0);
  EXPECT_NEAR(path.samples[20].bank_rad * 180.0 / kPi, 2.0 * trainer().instrument_params.roll_rate_dps, 1e-6);
  EXPECT_NEAR(path.samples.back().bank_rad, path.samples[20].bank_rad, 1e-12);
}

TEST(PointMass, TheSameScheduleFliesTheSamePath) {
  const PointMassAircraft a = point_mass_aircraft(trainer());
  ControlSchedule c{
      {ControlRow{0.0, {0.3, -0.2, 0.8}, 2}, ControlRow{7.3, {-0.5, 0.1, 0.2}, 3}, ControlRow{20.0, {0, 0, 0.2}, 4}}};
  const FlownPath one = fly_schedule(a, cruise_trim(), c, 0.0), two = fly_schedule(a, cruise_trim(), c, 0.0);
  ASSERT_EQ(one.samples.size(), two.samples.size());
  for (std::size_t i = 0; i < one.samples.size(); ++i) {
    EXPECT_EQ(one.samples[i].position_m, two.samples[i].position_m);
    EXPECT_EQ(one.samples[i].tas_mps, two.samples[i].tas_mps);
  }
}

TEST(ControlSchedule, ReadsRowsAndReportsEveryBadCellAtItsLineAndColumn) {
  const ControlReadResult good =
      read_control_schedule_text("t_s,aileron,elevator,throttle\n0,0,0,0.5\n10,1,-1,1\n", "c.csv");
  ASSERT_TRUE(good.ok);
  ASSERT_EQ(good.schedule.rows.size(), 2u);
  EXPECT_EQ(good.schedule.rows[1].controls.elevator, -1.0);
  const ControlReadResult bad =
      read_control_schedule_text("t_s,aileron,elevator,throttle\n0,0,0,0.5\n5,2,0,x\n4,0,0,0\n", "c.csv");
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(bad.schedule.rows.empty());
  ASSERT_GE(bad.diagnostics.size(), 2u);
  EXPECT_EQ(format_diagnostic(bad.diagnostics[0]), "c.csv:3:3: error: aileron must be in -1 .. 1, got 2");
  EXPECT_EQ(bad.diagnostics[1].line, 3);
  EXPECT_EQ(bad.diagnostics[1].column, 7);  // the x
  const ControlReadResult late =
      read_control_schedule_text("t_s,aileron,elevator,throttle\n1,0,0,0\n2,0,0,0\n", "c.csv");
  ASSERT_FALSE(late.ok);
  EXPECT_EQ(format_diagnostic(late.diagnostics[0]), "c.csv:2:1: error: the first row's t_s must be 0");
  EXPECT_FALSE(read_control_schedule_text("t_s,aileron,elevator\n0,0,0\n", "c.csv").ok);
  EXPECT_FALSE(read_control_schedule_text("t_s,aileron,elevator,throttle\n0,0,0,0\n", "c.csv").ok);
}

}  // namespace
}  // namespace gyropanel
