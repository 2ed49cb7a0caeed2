// The fly mode's instruments are the replay's: LiveInstruments takes the step RealInstruments
// takes (instrument_step.cpp), so on the same inputs, from the same state, every reading is the
// same bits; the engine of a flown aircraft gives the power of the pilot's throttle, so its RPM
// is the propeller's (the one the point-mass model's thrust comes from); and the gusts of
// `#! turbulence` are felt while flying.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/live_instruments.hpp"
#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel {
namespace {

constexpr double kLiveStepS = 0.05;

std::uint64_t bit_pattern(double v) { return std::bit_cast<std::uint64_t>(v); }

// Every number and flag of two readings, bit for bit.
void expect_same_bits(const RealReadings& a, const RealReadings& b, double t) {
  const auto numbers = [](const RealReadings& r) {
    return std::array{r.t_s,
                      r.ias_kt,
                      r.tas_kt,
                      r.altimeter_ft,
                      r.kollsman_hpa,
                      r.vsi_ind_fpm,
                      r.compass_ind_deg,
                      r.heading_ind_deg,
                      r.ai_pitch_deg,
                      r.ai_roll_deg,
                      r.turn_ind_dps,
                      r.ball_ind,
                      r.oat_ind_c,
                      r.rpm_ind,
                      r.fuel_flow_kgph,
                      r.fuel_ind_kg,
                      r.bank_deg,
                      r.mach,
                      r.static_pressure_hpa,
                      r.engine_power_kw,
                      r.ai_spin,
                      r.hi_spin,
                      r.tc_spin,
                      r.fuel_exhausted_at_s,
                      r.tank_fuel_kg[0]};
  };
  const auto na = numbers(a), nb = numbers(b);
  for (std::size_t i = 0; i < na.size(); ++i)
    ASSERT_EQ(bit_pattern(na[i]), bit_pattern(nb[i])) << "number " << i << " at " << t;
  ASSERT_EQ(a.failures, b.failures) << t;
  ASSERT_EQ(a.engine_stopped, b.engine_stopped) << t;
  ASSERT_EQ(a.ai_tumbled, b.ai_tumbled) << t;
  ASSERT_EQ(a.turn_off_flag, b.turn_off_flag) << t;
}

// A climb, a turn and a level stretch in moderate turbulence, with the vacuum pump failing on
// the way: every model has something to do.
std::shared_ptr<const Trajectory> busy_flight() {
  const FlightPlan plan =
      test::make_plan({{200, 0, 0, 0}, {200, 10, 0, 2}, {200, 10, 90, 1}, {220, 0, 180, 2}, {180, -5, 180, 3}});
  return std::make_shared<const Trajectory>(plan, default_aircraft_profile(), SimOptions{1000, Integrator::Exact});
}

TEST(LiveInstrumentsAreTheReplays, OnTheSameInputsFromTheSameStateEveryReadingIsTheSameBits) {
  const std::shared_ptr<const Trajectory> t = busy_flight();
  FlightEnvironment env;
  env.turbulence = "moderate";
  env.turbulence_seed = 7;
  env.failures = {Failure{FailureKind::Vacuum, 200.0}};
  env.origin_lat_deg = 47.0;
  RealInstruments replay(t, env, t->profile().instrument_params);
  ASSERT_EQ(replay.params().step_s, kLiveStepS);
  for (const long long k0 : {0LL, 1800LL}) {  // from the start and from 1:30 of the flight
    LiveInstruments live(t->profile(), env, replay.state_after_step(k0), replay.inputs_at(double(k0) * kLiveStepS));
    for (long long k = k0 + 1; double(k) * kLiveStepS <= t->duration_s(); ++k) {
      const double t_s = double(k) * kLiveStepS;
      live.step(replay.inputs_at(t_s));
      expect_same_bits(live.readings(), replay.readings_at(t_s), t_s);
      if (testing::Test::HasFatalFailure()) return;
    }
  }
}

TEST(LiveInstrumentsAreTheReplays, FullThrottleOnTheRollTurnsThePropellersRpm) {
  const AircraftProfile& profile = default_aircraft_profile();
  const PointMassAircraft a = point_mass_aircraft(profile);
  // Rolling at 8 m/s on a field at 0 m, full throttle, held (the state given again each step).
  PointMassState s = point_mass_state(a, Vec3{0, 0, 0}, 8.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  LiveInstruments live(profile, FlightEnvironment{}, 0.0, s);
  const double rho = air::DayAtmosphere(1013.25, 0.0).at_geometric(0.0).density_kgm3;
  const instrument_models::PropellerPoint prop =
      instrument_models::propeller_at(a.engine_params, a.engine, 1.0, 8.0, rho);
  EXPECT_EQ(live.readings().rpm_ind, prop.rpm);
  for (int k = 1; k <= 40; ++k) {
    s.t_s = k * kLiveStepS;
    live.step(s);
  }
  EXPECT_EQ(live.readings().rpm_ind, prop.rpm);
  EXPECT_DOUBLE_EQ(live.readings().engine_power_kw * 1000.0, prop.power_w);
  // Beyond rpm_max (the propeller's full power at full_power_rpm_max_speed_kt) it never turns
  // at this speed, and it turns faster than at half throttle.
  EXPECT_LT(prop.rpm, profile.rpm_max);
  EXPECT_GT(prop.rpm, instrument_models::propeller_at(a.engine_params, a.engine, 0.5, 8.0, rho).rpm);
}

TEST(LiveInstrumentsAreTheReplays, TheGustsOfTurbulenceAreFeltWhileFlying) {
  const AircraftProfile& profile = default_aircraft_profile();
  const PointMassAircraft a = point_mass_aircraft(profile);
  const auto ias_spread_kt = [&](const char* turbulence) {
    FlightEnvironment env;
    env.turbulence = turbulence;
    env.turbulence_seed = 3;
    PointMassState s = point_mass_trim(a, Vec3{0, 0, 1000}, 55.0, 0.0, 0.0);
    LiveInstruments live(profile, env, 0.0, s);
    double lo = 1e9, hi = -1e9;
    for (int k = 1; k <= 6000; ++k) {  // a minute
      point_mass_step(s, a, FlyControls{0, 0, s.throttle}, 0.0);
      s.t_s = k * kPointMassStepS;
      if (k % 5 != 0) continue;
      live.step(s);
      lo = std::min(lo, live.readings().ias_kt);
      hi = std::max(hi, live.readings().ias_kt);
    }
    return hi - lo;
  };
  EXPECT_LT(ias_spread_kt(""), 0.01);  // trimmed: steady
  // Moderate turbulence at 1000 m: sigma_u about 3 m/s (MIL-F-8785C); a minute of it spans
  // several knots.
  EXPECT_GT(ias_spread_kt("moderate"), 3.0);
}

}  // namespace
}  // namespace gyropanel
