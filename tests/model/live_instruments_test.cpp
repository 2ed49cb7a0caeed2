// The real instruments on a flight being flown: they settle on the aircraft at the start and
// follow it as the table-driven instruments would (airspeed, altimeter, VSI in a climb, the
// attitude indicator's bank in a turn, the turn needle at the turn rate, RPM with the throttle).
#include "gyropanel/model/live_instruments.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/fly_schedule.hpp"
#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

using test::kPi;

struct Flown {
  LiveInstruments instruments;
  PointMassState state;
};

// Flies `first` for `first_s`, then `controls` to `seconds`, from a level trim at 55 m/s and
// 1000 m (in a bank of bank_deg), the instruments stepped every 0.05 s.
Flown fly_two(const FlyControls& first, double first_s, const FlyControls& controls, double seconds,
              double bank_deg = 0.0) {
  const AircraftProfile& profile = default_aircraft_profile();
  const PointMassAircraft a = point_mass_aircraft(profile);
  const PointMassState trim = point_mass_trim(a, Vec3{0, 0, 1000}, 55.0, 0.0, 0.0);
  PointMassState s =
      point_mass_state(a, trim.position_m, trim.tas_mps, 0.0, 0.0, bank_deg * kPi / 180.0, trim.throttle, 0.0);
  Flown f{LiveInstruments(profile, FlightEnvironment{}, 0.0, s), s};
  const int per_step = int(std::lround(f.instruments.step_s() / kPointMassStepS));
  for (int k = 1; k <= int(std::lround(seconds / kPointMassStepS)); ++k) {
    point_mass_step(s, a, k * kPointMassStepS <= first_s ? first : controls, 0.0);
    s.t_s = k * kPointMassStepS;
    if (k % per_step == 0) f.instruments.step(s);
  }
  f.state = s;
  return f;
}

Flown fly_held(const FlyControls& controls, double seconds, double bank_deg = 0.0) {
  return fly_two(controls, 0.0, controls, seconds, bank_deg);
}

TEST(LiveInstruments, LevelTrimmedFlightReadsSteady) {
  const PointMassAircraft a = point_mass_aircraft(default_aircraft_profile());
  const double throttle = point_mass_trim(a, Vec3{0, 0, 1000}, 55.0, 0.0, 0.0).throttle;
  const Flown f = fly_held({0, 0, throttle}, 60.0);
  const RealReadings r = f.instruments.readings();
  EXPECT_NEAR(r.altimeter_ft, 1000.0 / 0.3048, 5.0);  // standard day, Kollsman 1013.25
  EXPECT_NEAR(r.vsi_ind_fpm, 0.0, 5.0);
  EXPECT_NEAR(r.tas_kt, 55.0 * 3600.0 / 1852.0, 0.1);
  const double ias_kt = 55.0 * std::sqrt(isa_at(1000).density_kgm3 / 1.225) * 3600.0 / 1852.0;
  EXPECT_NEAR(r.ias_kt, ias_kt, 1.0);  // CAS ~ EAS at this speed
  EXPECT_NEAR(r.ai_roll_deg, 0.0, 0.5);
  EXPECT_NEAR(r.turn_ind_dps, 0.0, 0.05);
  EXPECT_GT(r.rpm_ind, 1500.0);
}

TEST(LiveInstruments, AHeldBankShowsOnTheAttitudeIndicatorAndTheTurnNeedle) {
  const Flown f = fly_held({0, 0, 0.9}, 30.0, 30.0);
  const RealReadings r = f.instruments.readings();
  const double rate_dps = 9.80665 * std::tan(30.0 * kPi / 180.0) / f.state.tas_mps * 180.0 / kPi;
  EXPECT_NEAR(r.turn_ind_dps, rate_dps, 0.05 * rate_dps);
  EXPECT_NEAR(r.bank_deg, 30.0, 1e-6);
  // The gyro erects toward the apparent vertical (the floor, in a coordinated turn) at most
  // ai_erection_rate_dpm: the turn's half minute takes up to 1.25 degrees off the bank shown.
  const double erection_deg = default_aircraft_profile().instrument_params.ai_erection_rate_dpm * 0.5;
  EXPECT_LE(r.ai_roll_deg, 30.0);
  EXPECT_GE(r.ai_roll_deg, 30.0 - erection_deg - 1e-6);
  EXPECT_NEAR(r.ball_ind, 0.0, 0.05);  // coordinated
}

TEST(LiveInstruments, AClimbShowsOnTheVsiAndMoreThrottleOnTheRpm) {
  const Flown f = fly_held({0, 0, 1.0}, 40.0);
  const RealReadings level_full = f.instruments.readings();
  const PointMassAircraft a = point_mass_aircraft(default_aircraft_profile());
  const double trim = point_mass_trim(a, Vec3{0, 0, 1000}, 55.0, 0.0, 0.0).throttle;
  const RealReadings level_trim = fly_held({0, 0, trim}, 40.0).instruments.readings();
  EXPECT_GT(level_full.rpm_ind, level_trim.rpm_ind + 50.0);
  const Flown up = fly_two({0, -0.3, 1.0}, 1.0, {0, 0, 1.0}, 30.0);  // 3 degrees of climb in a second
  const double vs_fpm = up.state.tas_mps * std::sin(up.state.path_angle_rad) * 196.850394;
  EXPECT_GT(vs_fpm, 300.0);
  EXPECT_NEAR(up.instruments.readings().vsi_ind_fpm, vs_fpm, 0.15 * vs_fpm);  // the VSI's 6 s lag behind
}

TEST(LiveInstruments, TheCompassAndTheHeadingIndicatorReadTheHeading) {
  const AircraftProfile& profile = default_aircraft_profile();
  const PointMassAircraft a = point_mass_aircraft(profile);
  FlightEnvironment env;
  env.variation_deg = 0.0;
  env.dip_deg = 60.0;
  for (const double heading_deg : {50.0, 410.0, 240.0}) {
    PointMassState s = point_mass_trim(a, Vec3{0, 0, 1000}, 55.0, heading_deg * kPi / 180.0, 0.0);
    LiveInstruments li(profile, env, 0.0, s);
    for (int k = 1; k <= 200; ++k) {
      point_mass_step(s, a, FlyControls{0, 0, s.throttle}, 0.0);
      s.t_s = k * kPointMassStepS;
      if (k % 5 == 0) li.step(s);
    }
    const double expected = std::fmod(heading_deg, 360.0);
    EXPECT_NEAR(li.readings().compass_ind_deg, expected, 1.0) << heading_deg;
    EXPECT_NEAR(li.readings().heading_ind_deg, expected, 1.0) << heading_deg;
  }
}

}  // namespace
}  // namespace gyropanel
