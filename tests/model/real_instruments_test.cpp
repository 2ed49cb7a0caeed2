// The `real` instruments over whole flights, each behaviour against physics computed here
// (closed forms, the guide's formulas and published values), not the code's own helpers.
#include "gyropanel/model/real_instruments.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include "gyropanel/model/instruments.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "support/level_flight_oracle.hpp"
#include "support/plan_builders.hpp"
#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

using test::kPi, test::kG, test::kR, test::kGamma, test::kT0, test::kP0, test::kL, test::kEarthR, test::kKt, test::kFt,
    test::rad, test::deg, test::wrap360, test::wrap180, test::geopotential, test::level_power_w;

// ---- independent physics ----
double isa_pressure(double z_geometric) {
  return kP0 * std::pow(1.0 - kL * geopotential(z_geometric) / kT0, kG / (kR * kL));
}
double isa_temperature(double z_geometric) { return kT0 - kL * geopotential(z_geometric); }
double impact(double tas, double p, double t) {
  const double m = tas / std::sqrt(kGamma * kR * t);
  return p * (std::pow(1.0 + 0.2 * m * m, 3.5) - 1.0);
}
double cas_of_qc(double qc) {
  return std::sqrt(kGamma * kR * kT0) * std::sqrt(5.0 * (std::pow(qc / kP0 + 1.0, 1.0 / 3.5) - 1.0));
}
double pressure_altitude_m(double p) { return kT0 / kL * (1.0 - std::pow(p / kP0, kR * kL / kG)); }

// FlightGear's extension of Williams' formula (the guide), the card's steady reading.
double fg_compass(double psi_deg, double phi_deg, double theta_deg, double dip_deg) {
  const double psi = rad(psi_deg), phi = rad(phi_deg), th = rad(theta_deg), mu = rad(dip_deg);
  const double a = std::cos(phi) * std::sin(psi) * std::cos(mu) - std::sin(phi) * std::cos(th) * std::sin(mu) -
                   std::sin(phi) * std::sin(th) * std::cos(mu) * std::cos(psi);
  const double b = std::cos(th) * std::cos(psi) * std::cos(mu) - std::sin(th) * std::sin(mu);
  return wrap360(deg(std::atan2(a, b)));
}

// ---- flights ----
struct Row {
  double v_hor_kmh, v_vert_kmh, heading_deg, duration_s;
  std::optional<double> roll_deg = {}, pitch_deg = {};
};
FlightPlan plan_of(std::initializer_list<Row> rows) {
  FlightPlan plan;
  plan.name = "inline";
  for (const Row& r : rows) {
    Maneuver m;
    m.v_hor_mps = r.v_hor_kmh / 3.6;
    m.v_vert_mps = r.v_vert_kmh / 3.6;
    m.heading_deg = r.heading_deg;
    m.duration_s = r.duration_s;
    m.roll_deg = r.roll_deg;
    m.pitch_deg = r.pitch_deg;
    plan.has_roll = plan.has_roll || r.roll_deg.has_value();
    plan.has_pitch = plan.has_pitch || r.pitch_deg.has_value();
    plan.maneuvers.push_back(m);
  }
  return plan;
}
std::shared_ptr<const Trajectory> fly(FlightPlan plan, AircraftProfile profile = default_aircraft_profile(),
                                      int steps = 2000) {
  SimOptions o;
  o.steps_per_maneuver = steps;
  return std::make_shared<const Trajectory>(std::move(plan), std::move(profile), o);
}
FlightEnvironment env_with_dip(double dip, double lat = 50.0) {
  FlightEnvironment e;
  e.origin_lat_deg = lat;
  e.variation_deg = 0.0;
  e.dip_deg = dip;
  return e;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
void expect_identical(const RealReadings& a, const RealReadings& b, double t) {
  const double da[] = {a.t_s,
                       a.ias_kt,
                       a.tas_kt,
                       a.altimeter_ft,
                       a.kollsman_hpa,
                       a.vsi_ind_fpm,
                       a.compass_ind_deg,
                       a.heading_ind_deg,
                       a.ai_pitch_deg,
                       a.ai_roll_deg,
                       a.turn_ind_dps,
                       a.ball_ind,
                       a.oat_ind_c,
                       a.rpm_ind,
                       a.fuel_flow_kgph,
                       a.fuel_ind_kg,
                       a.fuel_exhausted_at_s,
                       a.bank_deg,
                       a.static_pressure_hpa,
                       a.mach,
                       a.engine_power_kw,
                       a.ai_spin,
                       a.hi_spin,
                       a.tc_spin};
  const double db[] = {b.t_s,
                       b.ias_kt,
                       b.tas_kt,
                       b.altimeter_ft,
                       b.kollsman_hpa,
                       b.vsi_ind_fpm,
                       b.compass_ind_deg,
                       b.heading_ind_deg,
                       b.ai_pitch_deg,
                       b.ai_roll_deg,
                       b.turn_ind_dps,
                       b.ball_ind,
                       b.oat_ind_c,
                       b.rpm_ind,
                       b.fuel_flow_kgph,
                       b.fuel_ind_kg,
                       b.fuel_exhausted_at_s,
                       b.bank_deg,
                       b.static_pressure_hpa,
                       b.mach,
                       b.engine_power_kw,
                       b.ai_spin,
                       b.hi_spin,
                       b.tc_spin};
  for (std::size_t i = 0; i < std::size(da); ++i) EXPECT_EQ(bits(da[i]), bits(db[i])) << "field " << i << " at t " << t;
  for (int i = 0; i < kMaxTanks; ++i) EXPECT_EQ(bits(a.tank_fuel_kg[i]), bits(b.tank_fuel_kg[i]));
  EXPECT_EQ(a.maneuver, b.maneuver);
  EXPECT_EQ(a.failures, b.failures);
  EXPECT_EQ(a.engine_stopped, b.engine_stopped);
  EXPECT_EQ(a.ai_tumbled, b.ai_tumbled);
  EXPECT_EQ(a.ai_caged, b.ai_caged);
  EXPECT_EQ(a.turn_off_flag, b.turn_off_flag);
}

// ---- ideal mode ----

TEST(RealInstrumentsIdeal, EqualsTodaysReadingsOnTheShippedFlights) {
  for (const char* name : test::kAllFlights) {
    TableReadResult table = read_table_file(test::flight_path(name));
    ASSERT_TRUE(table.plan) << name;
    auto traj = std::make_shared<const Trajectory>(*table.plan, default_aircraft_profile(), SimOptions{});
    RealInstruments ideal(traj, FlightEnvironment{}, {}, InstrumentMode::Ideal);
    const double end = traj->duration_s();
    std::vector<double> times;
    for (double t = 0.0; t < end; t += 0.73) times.push_back(t);
    for (int n = 1; n <= traj->plan().maneuver_count() + 1; ++n) times.push_back(traj->start_time_s(n));
    times.push_back(end);
    for (double t : times) {
      const FlightState s = traj->state_at(t);
      const Readings want = read_instruments(s, traj->profile());
      const RealReadings got = ideal.readings_at(t);
      ASSERT_EQ(got.ias_kt, want.airspeed_kt) << name << " " << t;
      ASSERT_EQ(got.tas_kt, want.airspeed_kt);
      ASSERT_EQ(got.altimeter_ft, want.altimeter.altitude_ft);
      ASSERT_EQ(got.vsi_ind_fpm, want.vsi_fpm);
      ASSERT_EQ(got.compass_ind_deg, want.compass.heading_deg);
      ASSERT_EQ(got.heading_ind_deg, want.compass.heading_deg);
      ASSERT_EQ(got.ai_pitch_deg, want.attitude.pitch_deg);
      ASSERT_EQ(got.ai_roll_deg, want.attitude.roll_deg);
      ASSERT_EQ(got.turn_ind_dps, s.turn_rate_dps);
      ASSERT_EQ(got.ball_ind, want.turn_slip.ball);
      ASSERT_EQ(got.oat_ind_c, want.oat_c);
      ASSERT_EQ(got.rpm_ind, want.rpm);
      double fuel = 0.0;
      for (int i = 0; i < want.tank_count; ++i) fuel += want.fuel_kg[std::size_t(i)];
      ASSERT_EQ(got.fuel_ind_kg, fuel);
      ASSERT_EQ(got.kollsman_hpa, 1013.25);
      ASSERT_FALSE(got.engine_stopped);
      ASSERT_EQ(got.failures, 0u);
    }
  }
}

// ---- airspeed and altimeter in flight ----

TEST(RealInstrumentsAirData, ClimbTo3000mReads83Point8KnotsAt180KmhTas) {
  TableReadResult table = read_table_file(test::flight_path("climb-3000m.csv"));
  ASSERT_TRUE(table.plan);
  auto traj = std::make_shared<const Trajectory>(*table.plan, default_aircraft_profile(), SimOptions{});
  RealInstruments real(traj, FlightEnvironment{});
  const double t = traj->duration_s() - 60.0;  // level cruise at 3000 m, 180 km/h
  const FlightState s = traj->state_at(t);
  ASSERT_NEAR(s.position.z, 3000.0, 0.5);
  const RealReadings r = real.readings_at(t);
  EXPECT_NEAR(r.ias_kt, 83.8, 0.05);
  EXPECT_NEAR(r.tas_kt, 180.0 / 3.6 / kKt, 1e-9);
  const double z = s.position.z;
  const double p = isa_pressure(z);
  EXPECT_NEAR(r.ias_kt, cas_of_qc(impact(50.0, p, isa_temperature(z))) / kKt, 1e-5);
  // A standard day, set to 1013.25: the altimeter shows the geopotential height, 1.4 m less.
  EXPECT_NEAR(r.altimeter_ft, geopotential(z) / kFt, 0.05);
  EXPECT_NEAR(r.vsi_ind_fpm, 0.0, 0.5);
}

TEST(RealInstrumentsAirData, ReadsPressureAltitudeAgainstTheSettingOnEveryDayAtAFieldAboveSeaLevel) {
  // 600 m field, 1500 m above it: cold and warm days, low and high pressure, several settings.
  auto traj = fly(plan_of({{150, 0, 0, 0}, {150, 0, 0, 600}}));
  for (double dev : {-20.0, 0.0, 20.0}) {
    for (double qnh : {985.0, 1013.25, 1035.0}) {
      for (double setting : {qnh, 1013.25, 1000.0}) {
        FlightEnvironment env;
        env.field_elevation_m = 2100.0;  // the flight stays at z = 0, so 2100 m above sea level
        env.qnh_hpa = qnh;
        env.isa_dev_c = dev;
        env.kollsman_hpa = setting;
        RealInstruments real(traj, env);
        const RealReadings r = real.readings_at(300.0);
        const double h = geopotential(2100.0);
        const double tk = kT0 + dev - kL * h;
        const double p = qnh * 100.0 * std::pow(tk / (kT0 + dev), kG / (kR * kL));
        EXPECT_NEAR(r.static_pressure_hpa, p / 100.0, 1e-4);
        const double want_alt = pressure_altitude_m(p) - pressure_altitude_m(setting * 100.0);
        EXPECT_NEAR(r.altimeter_ft, want_alt / kFt, 0.01) << dev << " " << qnh << " " << setting;
        EXPECT_NEAR(r.ias_kt, cas_of_qc(impact(150 / 3.6, p, tk)) / kKt, 1e-5);
        EXPECT_EQ(r.kollsman_hpa, setting);
        if (setting == qnh && qnh == 1013.25 && dev < 0) {
          EXPECT_GT(r.altimeter_ft, h / kFt + 100.0);  // cold: reads high
        }
        if (setting == qnh && qnh == 1013.25 && dev > 0) {
          EXPECT_LT(r.altimeter_ft, h / kFt - 100.0);  // warm: reads low
        }
      }
    }
  }
}

TEST(RealInstrumentsAirData, KollsmanKnobMovesTheAltimeterByTheSettingsPressureAltitude) {
  auto traj = fly(plan_of({{150, 0, 0, 0}, {150, 0, 0, 600}}));
  RealInstruments real(traj, FlightEnvironment{});
  const RealReadings before = real.readings_at(100.0);
  real.set_pilot_actions({{300.0, PilotAction::Kind::SetKollsman, 1000.0}});
  expect_identical(real.readings_at(100.0), before, 100.0);  // the past is unchanged
  const RealReadings after = real.readings_at(400.0);
  EXPECT_EQ(after.kollsman_hpa, 1000.0);
  // A lower setting reads lower, by the pressure altitude of the new setting.
  const double shift_m = pressure_altitude_m(101325.0) - pressure_altitude_m(100000.0);
  EXPECT_NEAR((after.altimeter_ft - before.altimeter_ft) * kFt, shift_m, 1e-6);
  EXPECT_NEAR(-shift_m / 13.25 / kFt, 27.5, 0.5);  // about 27-30 ft per hPa
  // The same as a flight that had the action from the start.
  RealInstruments fresh(traj, FlightEnvironment{}, {}, InstrumentMode::Real,
                        {{300.0, PilotAction::Kind::SetKollsman, 1000.0}});
  expect_identical(fresh.readings_at(400.0), after, 400.0);
  // An action at the very start shows at the start.
  RealInstruments at_zero(traj, FlightEnvironment{}, {}, InstrumentMode::Real,
                          {{0.0, PilotAction::Kind::SetKollsman, 1000.0}});
  EXPECT_EQ(at_zero.readings_at(0.0).kollsman_hpa, 1000.0);
  expect_identical(at_zero.readings_at(400.0), after, 400.0);
}

TEST(RealInstrumentsAirData, OatIsStaticTemperaturePlusRamRise) {
  auto traj = fly(plan_of({{180, 0, 0, 0}, {180, 0, 0, 300}}));
  RealInstruments real(traj, FlightEnvironment{});
  const double cp = kGamma * kR / (kGamma - 1.0);
  EXPECT_NEAR(real.readings_at(100.0).oat_ind_c, 15.0 + 0.9 * 50.0 * 50.0 / (2.0 * cp), 1e-4);
  FlightEnvironment warm;
  warm.isa_dev_c = 12.0;
  RealInstruments real_warm(traj, warm);
  EXPECT_NEAR(real_warm.readings_at(100.0).oat_ind_c, 27.0 + 0.9 * 50.0 * 50.0 / (2.0 * cp), 1e-4);
}

// ---- VSI ----

TEST(RealInstrumentsVsi, StepTo1000FpmReadsBetween300And850After6Seconds) {
  const double vv_kmh = 1000.0 * kFt / 60.0 * 3.6;  // 1000 fpm
  auto traj = fly(plan_of({{150, 0, 0, 0}, {150, 0, 0, 60}, {150, vv_kmh, 0, 0.05}, {150, vv_kmh, 0, 120}}));
  RealInstruments real(traj, FlightEnvironment{});
  EXPECT_NEAR(real.readings_at(59.0).vsi_ind_fpm, 0.0, 1e-6);
  const double t_step = 60.05;
  const double six = real.readings_at(t_step + 6.0).vsi_ind_fpm;
  EXPECT_GT(six, 300.0);
  EXPECT_LT(six, 850.0);
  EXPECT_LT(real.readings_at(t_step + 1.0).vsi_ind_fpm, 300.0);  // it lags from the start
  // Settled: a standard day's pressure-altitude rate, (r / (r + z))^2 of the geometric one.
  const double z = traj->state_at(t_step + 100.0).position.z;
  const double factor = std::pow(kEarthR / (kEarthR + z), 2.0);
  EXPECT_NEAR(real.readings_at(t_step + 100.0).vsi_ind_fpm, 1000.0 * factor, 0.5);
}

// ---- magnetic compass ----

// Three standard-rate right turns at 100 kt after a minute on north.
FlightPlan three_turns() { return plan_of({{185.2, 0, 0, 0}, {185.2, 0, 0, 60}, {185.2, 0, 1080, 360}}); }
double coordinated_bank_deg(double v_mps, double rate_dps) { return deg(std::atan(v_mps * rad(rate_dps) / kG)); }

TEST(RealInstrumentsCompass, TestFormulaMatchesTheGuidesVectors) {
  EXPECT_NEAR(fg_compass(0, 20, 0, 60), 329.4, 0.05);
  EXPECT_NEAR(fg_compass(180, 20, 0, 60), 210.6, 0.05);
  EXPECT_NEAR(fg_compass(90, 20, 0, 60), 90.0, 0.05);
}

void check_turning_error(double dip, double north_sign) {
  auto traj = fly(three_turns());
  RealInstruments real(traj, env_with_dip(dip, dip > 0 ? 50.0 : -50.0));
  const RealInstrumentParams& p = real.params();
  const double v = 185.2 / 3.6, bank = coordinated_bank_deg(v, 3.0);
  const double wn = 2.0 * kPi / p.compass_period_s;
  const double lag_s = 2.0 * p.compass_damping / wn;  // a damped card's lag behind a ramp
  struct Pass {
    double t, heading;
  };
  // In the third circle: north at 300 s, east 330, south 360, west 390.
  for (const Pass& pass : {Pass{300, 0}, Pass{330, 90}, Pass{360, 180}, Pass{390, 270}}) {
    const RealReadings r = real.readings_at(pass.t);
    const double steady = fg_compass(pass.heading, bank, 0.0, dip);
    const double rate =
        (fg_compass(pass.heading + 0.5, bank, 0, dip) - fg_compass(pass.heading - 0.5, bank, 0, dip)) * 3.0;
    EXPECT_NEAR(wrap180(r.compass_ind_deg - steady), -lag_s * rate, 0.5) << "dip " << dip << " at " << pass.heading;
    const double error = wrap180(r.compass_ind_deg - pass.heading);
    if (pass.heading == 0.0) {  // northern hemisphere: lags (reads less in a right turn)
      EXPECT_GT(north_sign * -error, 15.0) << dip;
      EXPECT_LT(north_sign * -error, 35.0) << dip;
    } else if (pass.heading == 180.0) {  // and leads passing south
      EXPECT_GT(north_sign * error, 15.0) << dip;
      EXPECT_LT(north_sign * error, 35.0) << dip;
    } else {  // east and west: only the card's lag behind a fast-moving target
      EXPECT_NEAR(error, -lag_s * rate, 0.5);
      EXPECT_NEAR(wrap180(steady - pass.heading), 0.0, 1e-9);
    }
  }
}

TEST(RealInstrumentsCompass, LagsTurningThroughNorthAndLeadsThroughSouthInTheNorthernHemisphere) {
  check_turning_error(60.0, 1.0);
}
TEST(RealInstrumentsCompass, ReversesTheNortherlyTurningErrorInTheSouthernHemisphere) {
  check_turning_error(-60.0, -1.0);
}

TEST(RealInstrumentsCompass, CardSwingsAndSettlesAfterATurn) {
  // Roll out on east after a 90-degree turn: the card overshoots, swings, then settles.
  auto traj = fly(plan_of({{185.2, 0, 0, 0}, {185.2, 0, 0, 60}, {185.2, 0, 90, 30}, {185.2, 0, 90, 120}}));
  RealInstruments real(traj, env_with_dip(60.0));
  double lo = 1e9, hi = -1e9;
  for (double t = 90.0; t < 120.0; t += 0.05) {
    const double e = wrap180(real.readings_at(t).compass_ind_deg - 90.0);
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  EXPECT_GT(hi, 0.5);   // it passes the heading ...
  EXPECT_LT(lo, -0.5);  // ... from the other side too: a swing, not a creep
  EXPECT_NEAR(real.readings_at(200.0).compass_ind_deg, 90.0, 0.05);
}

// A 0.1 g change of speed over 30 s on a heading, then 60 s steady.
FlightPlan speed_change(double heading, bool accelerate) {
  const double dv_kmh = 0.1 * kG * 30.0 * 3.6;
  const double v0 = accelerate ? 150.0 : 150.0 + dv_kmh, v1 = accelerate ? 150.0 + dv_kmh : 150.0;
  return plan_of({{v0, 0, heading, 0}, {v0, 0, heading, 60}, {v1, 0, heading, 30}, {v1, 0, heading, 60}});
}

void check_ands(double dip) {
  const double north = dip > 0 ? 1.0 : -1.0;  // toward north in the north, reversed in the south
  for (double heading : {90.0, 270.0}) {
    for (bool accelerate : {true, false}) {
      RealInstruments real(fly(speed_change(heading, accelerate)), env_with_dip(dip));
      const RealReadings r = real.readings_at(90.0);  // end of the speed change
      // The card hangs along the apparent gravity: tilted as by a pitch of -atan(a/g).
      const double tilt = deg(std::atan(0.1)) * (accelerate ? 1.0 : -1.0);
      const double want = fg_compass(heading, 0.0, -tilt, dip);
      EXPECT_NEAR(wrap180(r.compass_ind_deg - want), 0.0, 0.1) << heading << " " << accelerate;
      // Toward north = toward 0 = decreasing on east, increasing on west.
      const double toward_north = (heading == 90.0 ? -1.0 : 1.0) * wrap180(r.compass_ind_deg - heading);
      if (accelerate)
        EXPECT_GE(north * toward_north, 3.0) << heading;
      else
        EXPECT_LE(north * toward_north, -3.0) << heading;
      EXPECT_NEAR(real.readings_at(200.0).compass_ind_deg, heading, 0.05);  // gone when steady
    }
  }
  for (double heading : {0.0, 180.0}) {
    for (bool accelerate : {true, false}) {
      RealInstruments real(fly(speed_change(heading, accelerate)), env_with_dip(dip));
      double worst = 0.0;
      for (double t = 55.0; t < 120.0; t += 0.25)
        worst = std::max(worst, std::abs(wrap180(real.readings_at(t).compass_ind_deg - heading)));
      EXPECT_LT(worst, 1e-6) << heading << " " << accelerate;
    }
  }
}

TEST(RealInstrumentsCompass, TurnsNorthAcceleratingAndSouthDeceleratingInTheNorthernHemisphere) { check_ands(60.0); }
TEST(RealInstrumentsCompass, ReversesTheAccelerationErrorInTheSouthernHemisphere) { check_ands(-60.0); }

TEST(RealInstrumentsCompass, ShowsTheMagneticHeading) {
  FlightEnvironment env = env_with_dip(60.0);
  env.variation_deg = 12.0;  // east: magnetic = true - 12
  RealInstruments real(fly(plan_of({{150, 0, 100, 0}, {150, 0, 100, 120}})), env);
  EXPECT_NEAR(real.readings_at(60.0).compass_ind_deg, 88.0, 1e-6);
  EXPECT_NEAR(real.readings_at(0.0).heading_ind_deg, 88.0, 1e-6);
}

// ---- roll-in, turn needle, ball ----

TEST(RealInstrumentsTurn, RollsInAtTheRollRateWhileTheNeedleLagsAndTheBallSkidsThenCentres) {
  auto traj = fly(three_turns());
  RealInstruments real(traj, env_with_dip(60.0));
  const RealInstrumentParams& p = real.params();
  const double bank = coordinated_bank_deg(185.2 / 3.6, 3.0);
  // The turn starts at 60 s; the bank grows at the roll rate (one step's worth of slack for
  // the step that ends on the maneuver boundary).
  const RealReadings half = real.readings_at(60.5);
  EXPECT_GE(half.bank_deg, p.roll_rate_dps * 0.5 - 1e-9);
  EXPECT_LE(half.bank_deg, p.roll_rate_dps * (0.5 + p.step_s) + 1e-9);
  EXPECT_NEAR(half.ai_roll_deg, half.bank_deg, 0.05);
  EXPECT_NEAR(real.readings_at(62.0).bank_deg, bank, 1e-9);
  // The needle lags.
  EXPECT_LT(real.readings_at(60.25).turn_ind_dps, 1.5);
  EXPECT_NEAR(real.readings_at(75.0).turn_ind_dps, 3.0, 0.01);
  EXPECT_NEAR(real.readings_at(250.0).turn_ind_dps, 3.0, 1e-9);
  // Bank behind the turn rate: the lateral specific force V w cos(phi) - g sin(phi) > 0 pushes
  // the ball to the left, outside the right turn (a skid); steady and coordinated, centred.
  double lowest = 0.0;
  for (double t = 60.0; t < 63.0; t += 0.05) lowest = std::min(lowest, real.readings_at(t).ball_ind);
  EXPECT_LT(lowest, -0.2);
  EXPECT_NEAR(real.readings_at(120.0).ball_ind, 0.0, 1e-4);
  // Rolling out the other way: a slip... the ball goes inside (right) while bank > coordinated.
  auto out = fly(plan_of({{185.2, 0, 0, 0}, {185.2, 0, 360, 120}, {185.2, 0, 360, 60}}));
  RealInstruments rollout(out, env_with_dip(60.0));
  double highest = 0.0;
  for (double t = 120.0; t < 123.0; t += 0.05) highest = std::max(highest, rollout.readings_at(t).ball_ind);
  EXPECT_GT(highest, 0.2);
}

// ---- attitude indicator ----

FlightPlan roll_to(double peak_deg, double hold_s) {
  const double ramp = peak_deg / 10.0;  // 10 deg/s: slower than the roll-in limit
  return plan_of({{150, 0, 0, 0, 0.0},
                  {150, 0, 0, 30, 0.0},
                  {150, 0, 0, ramp, peak_deg},
                  {150, 0, 0, hold_s, peak_deg},
                  {150, 0, 0, ramp, 0.0},
                  {150, 0, 0, 900, 0.0}});
}
double table_roll(const Trajectory& t, double time) { return t.state_at(time).roll_deg; }

TEST(RealInstrumentsAttitude, WithinLimitsReadsTrue) {
  auto traj = fly(roll_to(100.0, 10.0));
  RealInstruments real(traj, FlightEnvironment{});
  for (double t = 0.0; t < 120.0; t += 0.5) {
    const RealReadings r = real.readings_at(t);
    EXPECT_NEAR(r.ai_roll_deg, table_roll(*traj, t), 2.0) << t;
    EXPECT_NEAR(r.ai_pitch_deg, 0.0, 2.0) << t;
    EXPECT_FALSE(r.ai_tumbled) << t;
  }
  auto pitch = fly(plan_of({{150, 0, 0, 0, {}, 0.0},
                            {150, 0, 0, 30, {}, 0.0},
                            {150, 0, 0, 6, {}, 60.0},
                            {150, 0, 0, 6, {}, 0.0},
                            {150, 0, 0, 60, {}, 0.0}}));
  RealInstruments real_pitch(pitch, FlightEnvironment{});
  for (double t = 0.0; t < 100.0; t += 0.5) {
    const RealReadings r = real_pitch.readings_at(t);
    EXPECT_NEAR(r.ai_pitch_deg, pitch->state_at(t).pitch_deg, 2.0) << t;
    EXPECT_FALSE(r.ai_tumbled);
  }
}

TEST(RealInstrumentsAttitude, TumblesPastTheBankLimitAndReErectsOverMinutes) {
  auto traj = fly(roll_to(120.0, 5.0));  // back level at 30 + 12 + 5 + 12 = 59 s
  RealInstruments real(traj, FlightEnvironment{});
  EXPECT_FALSE(real.readings_at(30.0 + 10.9).ai_tumbled);  // 109 deg: not yet
  EXPECT_TRUE(real.readings_at(30.0 + 11.2).ai_tumbled);   // 112 deg
  const double level = 59.0;
  for (double after : {10.0, 60.0, 120.0}) {
    const RealReadings r = real.readings_at(level + after);
    EXPECT_TRUE(r.ai_tumbled) << after;
    EXPECT_GT(std::abs(r.ai_roll_deg), 10.0) << after;  // level flight, a wrong horizon
  }
  const RealReadings later = real.readings_at(level + 600.0);
  EXPECT_FALSE(later.ai_tumbled);
  EXPECT_NEAR(later.ai_roll_deg, 0.0, 2.0);
  EXPECT_NEAR(later.ai_pitch_deg, 0.0, 2.0);
  // With a limit of 130 deg the same flight does not tumble it.
  RealInstrumentParams wide;
  wide.ai_bank_limit_deg = 130.0;
  RealInstruments tolerant(traj, FlightEnvironment{}, wide);
  EXPECT_FALSE(tolerant.readings_at(level + 10.0).ai_tumbled);
  EXPECT_NEAR(tolerant.readings_at(level + 10.0).ai_roll_deg, 0.0, 2.0);
}

TEST(RealInstrumentsAttitude, TumblesPastThePitchLimit) {
  auto traj = fly(plan_of({{150, 0, 0, 0, {}, 0.0},
                           {150, 0, 0, 30, {}, 0.0},
                           {150, 0, 0, 8, {}, 75.0},
                           {150, 0, 0, 8, {}, 0.0},
                           {150, 0, 0, 600, {}, 0.0}}));
  RealInstruments real(traj, FlightEnvironment{});
  const RealReadings r = real.readings_at(60.0);
  EXPECT_TRUE(r.ai_tumbled);
  EXPECT_GT(std::max(std::abs(r.ai_roll_deg), std::abs(r.ai_pitch_deg)), 10.0);
}

TEST(RealInstrumentsAttitude, CagingRestoresIt) {
  auto traj = fly(roll_to(120.0, 5.0));
  RealInstruments real(traj, FlightEnvironment{}, {}, InstrumentMode::Real,
                       {{70.0, PilotAction::Kind::CageAttitude}, {75.0, PilotAction::Kind::UncageAttitude}});
  EXPECT_TRUE(real.readings_at(65.0).ai_tumbled);
  const RealReadings caged = real.readings_at(72.0);
  EXPECT_TRUE(caged.ai_caged);
  EXPECT_EQ(caged.ai_roll_deg, 0.0);
  EXPECT_EQ(caged.ai_pitch_deg, 0.0);
  const RealReadings free = real.readings_at(75.5);
  EXPECT_FALSE(free.ai_caged);
  EXPECT_FALSE(free.ai_tumbled);
  EXPECT_NEAR(free.ai_roll_deg, 0.0, 0.5);
  EXPECT_NEAR(free.ai_pitch_deg, 0.0, 0.5);
}

TEST(RealInstrumentsAttitude, PrecessesAtMost3DegreesPerMinuteInALongTurn) {
  auto traj = fly(three_turns());
  RealInstruments real(traj, env_with_dip(60.0));
  const RealReadings r = real.readings_at(60.0 + 240.0);  // four minutes of turning
  const double error = r.ai_roll_deg - r.bank_deg;
  EXPECT_LE(std::abs(error), 3.0 * 4.0);
  EXPECT_GE(std::abs(error), 0.5 * 4.0);  // it does precess, toward wings level
  EXPECT_LT(error, 0.0);
  // Under a 0.1 g acceleration for 30 s it precesses nose up, by at most 1.5 deg.
  RealInstruments accel(fly(speed_change(90.0, true)), env_with_dip(60.0));
  const double dp = accel.readings_at(90.0).ai_pitch_deg;
  EXPECT_GT(dp, 0.0);
  EXPECT_LE(dp, 3.0 * 0.5);
}

// ---- heading indicator ----

TEST(RealInstrumentsHeading, SetToTheCompassThenDriftsAtTheEarthRate) {
  const double earth_dph = 360.0 / 23.9344696;  // sidereal day
  for (double lat : {45.0, 0.0, -45.0}) {
    RealInstruments real(fly(plan_of({{150, 0, 90, 0}, {150, 0, 90, 3700}}), default_aircraft_profile(), 200),
                         env_with_dip(lat > 0 ? 60 : (lat < 0 ? -60 : 0), lat));
    const RealReadings r0 = real.readings_at(0.0);
    EXPECT_EQ(r0.heading_ind_deg, r0.compass_ind_deg);
    const double drift = wrap180(real.readings_at(3600.0).heading_ind_deg - r0.heading_ind_deg);
    const double want = -earth_dph * std::sin(rad(lat)) + real.params().hi_mechanical_drift_dph;
    EXPECT_NEAR(drift, want, 0.01) << lat;
  }
  // No turning error: in the turns it stays on the magnetic heading plus its drift.
  const double drift_dps = (-earth_dph * std::sin(rad(50.0)) + RealInstrumentParams{}.hi_mechanical_drift_dph) / 3600.0;
  RealInstruments turns(fly(three_turns()), env_with_dip(60.0, 50.0));
  const RealReadings r = turns.readings_at(300.0);  // heading 720 = north
  EXPECT_NEAR(wrap180(r.heading_ind_deg - 0.0), drift_dps * 300.0, 0.01);
  EXPECT_GT(std::abs(wrap180(r.compass_ind_deg - 0.0)), 15.0);  // while the compass is far off
  // The knob: set it to 123 at 200 s.
  RealInstruments knob(fly(three_turns()), env_with_dip(60.0), {}, InstrumentMode::Real,
                       {{200.0, PilotAction::Kind::SetHeadingIndicator, 123.0}});
  EXPECT_NEAR(wrap180(knob.readings_at(200.0).heading_ind_deg - 123.0), 0.0, 1e-3);
  EXPECT_NEAR(wrap180(knob.readings_at(210.0).heading_ind_deg - (123.0 + 30.0)), drift_dps * 10.0, 1e-3);
}

// ---- engine and fuel ----

TEST(RealInstrumentsEngine, ClimbNeedsMorePowerThanLevelAndDescentLess) {
  const double tas = 45.0, vv = 3.0;
  const double vh = std::sqrt(tas * tas - vv * vv);
  const auto at = [&](double v_hor, double v_vert) {
    RealInstruments r(fly(plan_of({{v_hor * 3.6, v_vert * 3.6, 0, 0}, {v_hor * 3.6, v_vert * 3.6, 0, 120}})),
                      FlightEnvironment{});
    return r.readings_at(30.0);
  };
  const RealReadings climb = at(vh, vv), level = at(tas, 0.0), descent = at(vh, -vv);
  EXPECT_EQ(climb.tas_kt, level.tas_kt);
  EXPECT_GT(climb.rpm_ind, level.rpm_ind + 50.0);
  EXPECT_LT(descent.rpm_ind, level.rpm_ind - 50.0);
  EXPECT_GT(climb.fuel_flow_kgph, level.fuel_flow_kgph);
  EXPECT_LT(descent.fuel_flow_kgph, level.fuel_flow_kgph);

  // Level flight at sea level: the drag polar, the propeller efficiency and the BSFC.
  const RealInstrumentParams p;
  const double power = level_power_w(p, tas, kP0 / (kR * kT0));
  EXPECT_NEAR(level.engine_power_kw, power / 1000.0, 1e-6);
  EXPECT_NEAR(level.fuel_flow_kgph, p.bsfc_kg_per_kwh * power / 1000.0, 1e-6);
  // Climb: plus m g v_vert over the propeller efficiency (at 90 m the air is 1 % thinner).
  EXPECT_NEAR(climb.engine_power_kw - level.engine_power_kw, p.mass_kg * kG * vv / p.prop_efficiency / 1000.0, 0.5);
  // The propeller's RPM: K (n^3 - b V n^2) = P, solved here by bisection.
  const AircraftProfile& prof = default_aircraft_profile();
  const double ns = p.static_rpm_full_power / 60.0, nm = prof.rpm_max / 60.0;
  const double k = p.max_power_kw * 1000.0 / (ns * ns * ns);
  const double b = (nm - ns * ns * ns / (nm * nm)) / (p.full_power_rpm_max_speed_kt * kKt);
  double lo = b * tas, hi = 200.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (k * (mid * mid * mid - b * tas * mid * mid) < power ? lo : hi) = mid;
  }
  EXPECT_NEAR(level.rpm_ind, 60.0 * lo, 0.01);
  EXPECT_GT(level.rpm_ind, prof.rpm_idle);
  EXPECT_LT(level.rpm_ind, prof.rpm_max);
}

TEST(RealInstrumentsEngine, TanksRunDryTheEngineStopsAndWindmills) {
  AircraftProfile prof = default_aircraft_profile();
  prof.tanks = {{"main", 5.0, 5.0}};
  auto traj = fly(plan_of({{180, 0, 0, 0}, {180, 0, 0, 3600}}), prof);
  RealInstruments real(traj, FlightEnvironment{});
  const RealInstrumentParams& p = real.params();
  const double v = 50.0;
  const double flow = p.bsfc_kg_per_kwh * level_power_w(p, v, kP0 / (kR * kT0)) / 1000.0;
  const double t_dry = 5.0 / (flow / 3600.0);
  ASSERT_TRUE(real.fuel_exhausted_at_s());
  EXPECT_NEAR(*real.fuel_exhausted_at_s(), t_dry, 1e-6 * t_dry);
  const RealReadings before = real.readings_at(t_dry - 10.0);
  EXPECT_FALSE(before.engine_stopped);
  EXPECT_NEAR(before.fuel_ind_kg, 5.0 - flow * (t_dry - 10.0) / 3600.0, 1e-6);
  EXPECT_NEAR(before.fuel_flow_kgph, flow, 1e-9);
  const RealReadings after = real.readings_at(t_dry + 20.0);
  EXPECT_TRUE(after.engine_stopped);
  EXPECT_EQ(after.fuel_flow_kgph, 0.0);
  EXPECT_EQ(after.fuel_ind_kg, 0.0);
  EXPECT_NEAR(after.fuel_exhausted_at_s, t_dry, 1e-6 * t_dry);
  // Windmilling: zero power, n = b V.
  const double ns = p.static_rpm_full_power / 60.0, nm = prof.rpm_max / 60.0;
  const double b = (nm - ns * ns * ns / (nm * nm)) / (p.full_power_rpm_max_speed_kt * kKt);
  EXPECT_NEAR(after.rpm_ind, 60.0 * b * v, 0.5);
  EXPECT_LT(after.rpm_ind, before.rpm_ind - 500.0);
  // The ideal mode keeps today's behaviour: the engine never stops.
  RealInstruments ideal(traj, FlightEnvironment{}, {}, InstrumentMode::Ideal);
  EXPECT_FALSE(ideal.readings_at(t_dry + 20.0).engine_stopped);
  EXPECT_FALSE(ideal.fuel_exhausted_at_s());
  // The default tanks last the seed's flights.
  RealInstruments seed(fly(test::bundled_flight("flight1.csv")), FlightEnvironment{});
  EXPECT_FALSE(seed.fuel_exhausted_at_s());
}

// ---- failures ----

FlightPlan steady(double vv_mps, double duration_s = 400) {
  const double vh = 150.0 / 3.6;
  return plan_of({{vh * 3.6, vv_mps * 3.6, 0, 0}, {vh * 3.6, vv_mps * 3.6, 0, duration_s}});
}
FlightEnvironment failing(FailureKind kind, double t) {
  FlightEnvironment e = env_with_dip(60.0);
  e.failures = {{kind, t}};
  return e;
}

TEST(RealInstrumentsFailure, StaticFreezesAltimeterZeroesVsiAndFalsifiesAirspeed) {
  for (double vv : {4.0, -4.0}) {
    FlightEnvironment start = env_with_dip(60.0);
    start.field_elevation_m = 2000.0;  // room to descend
    FlightEnvironment env = start;
    env.failures = {{FailureKind::Static, 100.0}};
    auto traj = fly(steady(vv));
    RealInstruments real(traj, env), healthy(traj, start);
    const RealReadings at_fail = real.readings_at(100.0);
    const RealReadings later = real.readings_at(250.0);
    EXPECT_EQ(later.altimeter_ft, at_fail.altimeter_ft);
    EXPECT_NE(healthy.readings_at(250.0).altimeter_ft, at_fail.altimeter_ft);
    EXPECT_NEAR(later.vsi_ind_fpm, 0.0, 0.1);
    EXPECT_GT(std::abs(healthy.readings_at(250.0).vsi_ind_fpm), 700.0);
    EXPECT_EQ(later.failure_names(), "static");
    // IAS from the true total pressure less the trapped static one, 10 s on.
    const double z1 = 2000.0 + traj->state_at(100.0).position.z, z2 = 2000.0 + traj->state_at(110.0).position.z;
    const double tas = traj->state_at(110.0).tas_mps;
    const double qc = isa_pressure(z2) + impact(tas, isa_pressure(z2), isa_temperature(z2)) - isa_pressure(z1);
    const RealReadings soon = real.readings_at(110.0);
    EXPECT_NEAR(soon.ias_kt, cas_of_qc(qc) / kKt, 1e-4);
    const double true_ias = healthy.readings_at(110.0).ias_kt;
    if (vv > 0) {
      EXPECT_LT(soon.ias_kt, true_ias - 5.0);  // reads low in a climb
      EXPECT_EQ(later.ias_kt, 0.0);            // and at last nothing: static above total
    } else {
      EXPECT_GT(soon.ias_kt, true_ias + 5.0);  // and high in a descent
    }
  }
}

TEST(RealInstrumentsFailure, PitotBlockedAirspeedBehavesLikeAnAltimeter) {
  auto traj = fly(steady(4.0));
  RealInstruments real(traj, failing(FailureKind::Pitot, 100.0));
  const double a = real.readings_at(100.0).ias_kt, b = real.readings_at(200.0).ias_kt,
               c = real.readings_at(300.0).ias_kt;
  EXPECT_GT(b, a + 5.0);  // climbing at a constant TAS, the airspeed rises
  EXPECT_GT(c, b + 5.0);
  const double z1 = traj->state_at(100.0).position.z, z3 = traj->state_at(300.0).position.z;
  const double p_total = isa_pressure(z1) + impact(std::hypot(150.0 / 3.6, 4.0), isa_pressure(z1), isa_temperature(z1));
  EXPECT_NEAR(c, cas_of_qc(p_total - isa_pressure(z3)) / kKt, 1e-4);
  auto down = fly(steady(-4.0));
  FlightEnvironment env = failing(FailureKind::Pitot, 100.0);
  env.field_elevation_m = 2000.0;
  RealInstruments descending(down, env);
  EXPECT_LT(descending.readings_at(300.0).ias_kt, descending.readings_at(100.0).ias_kt - 10.0);
}

TEST(RealInstrumentsFailure, VacuumSpinsDownAttitudeAndHeadingOverMinutes) {
  auto traj = fly(steady(0.0, 1200.0));
  RealInstruments real(traj, failing(FailureKind::Vacuum, 60.0));
  const RealInstrumentParams& p = real.params();
  EXPECT_NEAR(real.readings_at(59.0).ai_roll_deg, 0.0, 1e-9);
  for (double d : {30.0, 100.0, 150.0}) {
    const RealReadings r = real.readings_at(60.0 + d);
    EXPECT_NEAR(r.ai_spin, 1.0 - p.gyro_spin_down_per_s * d, p.gyro_spin_down_per_s * p.step_s + 1e-12) << d;
    EXPECT_NEAR(r.hi_spin, r.ai_spin, 1e-12);
    EXPECT_EQ(r.tc_spin, 1.0);  // electric: unaffected
  }
  EXPECT_NEAR(real.readings_at(90.0).ai_roll_deg, 0.0, 0.5);  // still fine after 30 s
  const RealReadings late = real.readings_at(60.0 + 180.0);
  EXPECT_GT(std::abs(late.ai_roll_deg), 20.0);  // toppled
  const double hi_then = wrap180(real.readings_at(60.0).heading_ind_deg);
  const double hi_later = wrap180(real.readings_at(60.0 + 600.0).heading_ind_deg);
  EXPECT_GT(std::abs(wrap180(hi_later - hi_then)), 30.0);
  EXPECT_EQ(late.failure_names(), "vacuum");
  EXPECT_NEAR(late.turn_ind_dps, 0.0, 1e-9);  // the turn coordinator still reads (no turn)
}

TEST(RealInstrumentsFailure, ElectricalSpinsDownTheTurnCoordinatorAndShowsItsFlag) {
  auto traj = fly(three_turns());
  RealInstruments real(traj, failing(FailureKind::Electrical, 120.0));
  const RealInstrumentParams& p = real.params();
  EXPECT_FALSE(real.readings_at(119.0).turn_off_flag);
  EXPECT_NEAR(real.readings_at(119.0).turn_ind_dps, 3.0, 1e-6);
  EXPECT_TRUE(real.readings_at(120.0).turn_off_flag);
  for (double d : {60.0, 150.0}) {
    const RealReadings r = real.readings_at(120.0 + d);
    const double lost = p.gyro_spin_down_per_s * d;
    EXPECT_NEAR(r.turn_ind_dps, 3.0 * (1.0 - lost * lost * lost), 0.05) << d;
    EXPECT_EQ(r.ai_spin, 1.0);
  }
  EXPECT_LT(real.readings_at(120.0 + 190.0).turn_ind_dps, 1.0);
}

// ---- determinism and seeking ----

FlightEnvironment busy_environment() {
  FlightEnvironment env;
  env.origin_lat_deg = 52.0;
  env.origin_lon_deg = 5.0;
  env.field_elevation_m = 30.0;
  env.qnh_hpa = 1002.0;
  env.isa_dev_c = -6.0;
  env.failures = {{FailureKind::Vacuum, 600.0}, {FailureKind::Pitot, 900.0}, {FailureKind::Electrical, 2000.0}};
  return env;
}
std::vector<PilotAction> busy_actions() {
  return {{300.0, PilotAction::Kind::SetKollsman, 1000.0},
          {1200.0, PilotAction::Kind::CageAttitude},
          {1205.0, PilotAction::Kind::UncageAttitude},
          {1500.0, PilotAction::Kind::SetHeadingIndicator}};
}

TEST(RealInstrumentsDeterminism, GivesTheSameReadingsBitForBitHoweverTheTimeIsReached) {
  auto traj = fly(test::bundled_flight("flight1.csv"), default_aircraft_profile(), 10000);
  const double end = traj->duration_s();
  const std::vector<double> targets = {0.0, 0.05, 123.456, 599.99, 600.0, 1000.123, 1203.3, 2000.0, end};
  // A: seeks in a scrambled order on one object.
  RealInstruments seek(traj, busy_environment(), {}, InstrumentMode::Real, busy_actions());
  std::vector<RealReadings> a(targets.size());
  for (std::size_t i : {7u, 2u, 8u, 0u, 5u, 3u, 1u, 6u, 4u}) a[i] = seek.readings_at(targets[i]);
  // B: continuous play at 60 frames per second, each target queried on the way.
  RealInstruments play(traj, busy_environment(), {}, InstrumentMode::Real, busy_actions());
  // C: a trace every 0.37 s.  D: the const path.
  RealInstruments trace(traj, busy_environment(), {}, InstrumentMode::Real, busy_actions());
  std::size_t next_b = 0, next_c = 0;
  for (long long i = 0;; ++i) {
    const double t = double(i) / 60.0;
    while (next_b < targets.size() && targets[next_b] <= t) {
      expect_identical(play.readings_at(targets[next_b]), a[next_b], targets[next_b]);
      ++next_b;
    }
    if (t > end) break;
    play.readings_at(t);
    EXPECT_LE(play.steps_in_last_query(), 2);  // continuous play: only the new steps
  }
  for (long long i = 0;; ++i) {
    const double t = double(i) * 0.37;
    while (next_c < targets.size() && targets[next_c] <= t) {
      expect_identical(trace.readings_at(targets[next_c]), a[next_c], targets[next_c]);
      ++next_c;
    }
    if (t > end) break;
    trace.readings_at(t);
  }
  EXPECT_EQ(next_b, targets.size());
  EXPECT_EQ(next_c, targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) expect_identical(seek.evaluate_at(targets[i]), a[i], targets[i]);
  // Backwards and again.
  expect_identical(seek.readings_at(targets[2]), a[2], targets[2]);
  expect_identical(seek.readings_at(targets[2]), a[2], targets[2]);
  // The actions took effect.
  EXPECT_EQ(a[7].kollsman_hpa, 1000.0);
  EXPECT_TRUE(a[6].ai_caged);  // 1203.3 s: between cage and uncage
  EXPECT_FALSE(a[7].ai_caged);
  EXPECT_EQ(a[7].failure_names(), "vacuum;pitot;electrical");
}

TEST(RealInstrumentsDeterminism, ChangingActionsRecomputesFromTheChange) {
  auto traj = fly(test::bundled_flight("flight2.csv"), default_aircraft_profile(), 2000);
  RealInstruments edited(traj, busy_environment());
  const RealReadings early = edited.readings_at(250.0);
  edited.set_pilot_actions(busy_actions());
  expect_identical(edited.readings_at(250.0), early, 250.0);
  RealInstruments fresh(traj, busy_environment(), {}, InstrumentMode::Real, busy_actions());
  for (double t : {299.0, 300.0, 1201.0, 1206.0, 1600.0, traj->duration_s()})
    expect_identical(edited.readings_at(t), fresh.readings_at(t), t);
  edited.set_pilot_actions({});
  RealInstruments plain(traj, busy_environment());
  expect_identical(edited.readings_at(1600.0), plain.readings_at(1600.0), 1600.0);
}

TEST(RealInstrumentsDeterminism, SeekIntoATenHourFlightCostsAtMostOneCheckpointInterval) {
  FlightPlan plan;
  plan.name = "ten hours";
  Maneuver m;
  m.v_hor_mps = 50.0;
  m.heading_deg = 0.0;
  plan.maneuvers.push_back(m);
  for (int i = 1; i <= 40; ++i) {  // 40 x 15 min: turns, climbs and descents
    m.duration_s = 900.0;
    m.heading_deg += (i % 3 == 0) ? 90.0 : 0.0;
    m.v_vert_mps = (i % 4 == 1) ? 1.0 : ((i % 4 == 3) ? -1.0 : 0.0);
    plan.maneuvers.push_back(m);
  }
  AircraftProfile prof = default_aircraft_profile();
  for (auto& t : prof.tanks) t.capacity_kg = t.initial_kg = 200.0;  // enough for ten hours
  auto traj = fly(plan, prof, 1000);
  ASSERT_NEAR(traj->duration_s(), 36000.0, 1e-6);
  const auto t0 = std::chrono::steady_clock::now();
  RealInstruments real(traj, busy_environment());
  const auto t1 = std::chrono::steady_clock::now();
  const long long interval = std::llround(real.params().checkpoint_interval_s / real.params().step_s);
  std::uint64_t lcg = 12345;
  double worst_ms = 0.0;
  for (int i = 0; i < 200; ++i) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    const double t = double(lcg >> 11) / double(1ULL << 53) * 36000.0;
    const auto s0 = std::chrono::steady_clock::now();
    const RealReadings r = real.readings_at(t);
    const auto s1 = std::chrono::steady_clock::now();
    worst_ms = std::max(worst_ms, std::chrono::duration<double, std::milli>(s1 - s0).count());
    EXPECT_LE(real.steps_in_last_query(), interval + 1);
    EXPECT_EQ(r.t_s, t);
  }
  std::printf("[ ten-hour flight ] checkpoints %zu, construction %.0f ms, worst seek %.3f ms\n",
              real.checkpoint_count(), std::chrono::duration<double, std::milli>(t1 - t0).count(), worst_ms);
  EXPECT_FALSE(real.fuel_exhausted_at_s());
}

}  // namespace
}  // namespace gyropanel

namespace gyropanel {
namespace {

TEST(RealInstrumentsLimits, AFlightLongerThanTheLimitIsShownWithTheIdealInstruments) {
  const double hours = kMaxRealInstrumentsFlightS / 3600.0;
  const auto within = std::make_shared<const Trajectory>(
      test::make_plan({{0, 0, 0, 0}, {200, 0, 0, 10}, {200, 0, 0, 60.0}}), default_aircraft_profile(), SimOptions{10});
  const auto beyond =
      std::make_shared<const Trajectory>(test::make_plan({{0, 0, 0, 0}, {200, 0, 0, 10}, {200, 0, 0, hours * 60.0}}),
                                         default_aircraft_profile(), SimOptions{10});
  const RealInstruments a(within, FlightEnvironment{});
  const RealInstruments b(beyond, FlightEnvironment{});
  EXPECT_EQ(a.mode(), InstrumentMode::Real);
  EXPECT_FALSE(a.fell_back_to_ideal());
  EXPECT_EQ(b.mode(), InstrumentMode::Ideal);
  EXPECT_TRUE(b.fell_back_to_ideal());
  EXPECT_EQ(b.checkpoint_count(), 0u);  // nothing stepped
}

}  // namespace
}  // namespace gyropanel
