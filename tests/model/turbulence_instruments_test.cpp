// The real instruments in turbulence: the airspeed feels the longitudinal gust with the Dryden
// intensity, the altimeter rides the vertical gust without drifting from the table's path, the
// attitude, turn needle, ball and VSI move (and are still without turbulence), and the readings
// are the same bits however the flight is reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/turbulence.hpp"
#include "gyropanel/model/turbulence_response.hpp"
#include "gyropanel/model/units.hpp"
#include "support/plan_builders.hpp"
#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

using test::kFt;
constexpr double kLevelFromS = 4.01 * 60;  // a four-minute climb, then ten minutes level
constexpr double kStepS = 0.05;

// A climb to 3000 ft above the field at 120 kt, then ten minutes level at 120 kt.
std::shared_ptr<const Trajectory> level_flight() {
  const double v_kmh = 120 * 1.852, climb_kmh = 3000 * kFt / 240.0 * 3.6;
  const FlightPlan plan =
      test::make_plan({{v_kmh, climb_kmh, 90, 0}, {v_kmh, climb_kmh, 90, 4}, {v_kmh, 0, 90, 0.01}, {v_kmh, 0, 90, 10}});
  return std::make_shared<const Trajectory>(plan, default_aircraft_profile(), SimOptions{1000, Integrator::Exact});
}

FlightEnvironment turbulent(const char* level, double seed) {
  FlightEnvironment env;
  env.turbulence = level;
  env.turbulence_seed = seed;
  return env;
}

struct Series {
  std::vector<double> ias_kt, altimeter_ft, vsi_fpm, roll_deg, pitch_deg, turn_dps, ball;
};

// The readings at every step of the level part, read in time order.
Series level_readings(const std::shared_ptr<const Trajectory>& t, const FlightEnvironment& env) {
  RealInstruments real(t, env);
  Series s;
  for (long long k = std::llround(kLevelFromS / kStepS) + 1; double(k) * kStepS <= t->duration_s(); ++k) {
    const RealReadings r = real.readings_at(double(k) * kStepS);
    s.ias_kt.push_back(r.ias_kt);
    s.altimeter_ft.push_back(r.altimeter_ft);
    s.vsi_fpm.push_back(r.vsi_ind_fpm);
    s.roll_deg.push_back(r.ai_roll_deg);
    s.pitch_deg.push_back(r.ai_pitch_deg);
    s.turn_dps.push_back(r.turn_ind_dps);
    s.ball.push_back(r.ball_ind);
  }
  return s;
}

double mean_of(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m += v;
  return m / double(x.size());
}
double std_of(const std::vector<double>& x) {
  const double m = mean_of(x);
  double v = 0;
  for (double y : x) v += (y - m) * (y - m);
  return std::sqrt(v / double(x.size()));
}

// The IAS moves by sigma_u times dIAS/dTAS: at 120 kt (Mach 0.19) the pitot's
// compressibility is negligible and IAS = TAS sqrt(rho / rho0), so dIAS/dTAS is the calm
// flight's IAS / TAS. Averaged over eight seeds as the gusts' own statistics test.
TEST(TurbulenceInstruments, TheAirspeedSwingsBySigmaUAndTheAltimeterDoesNotDrift) {
  const auto t = level_flight();
  const DrydenParams p = dryden_params(TurbulenceLevel::Moderate, t->state_at(kLevelFromS + 1).position.z);
  ASSERT_NEAR(p.length_u_m, 1750 * kFt, 1e-9);
  const Series calm = level_readings(t, FlightEnvironment{});
  const double ias_per_tas = mean_of(calm.ias_kt) / units::mps_to_kt(t->state_at(kLevelFromS + 1).tas_mps);
  const double calm_altimeter_ft = mean_of(calm.altimeter_ft);
  const int seeds = 8;
  double sigma_ias_kt = 0, altimeter_offset_ft = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Series s = level_readings(t, turbulent("moderate", seed));
    sigma_ias_kt += std_of(s.ias_kt) / seeds;
    const double offset_ft = mean_of(s.altimeter_ft) - calm_altimeter_ft;
    EXPECT_LT(std::abs(offset_ft), 10.0) << "seed " << seed;  // about 4 of its standard deviations
    altimeter_offset_ft += offset_ft / seeds;
  }
  EXPECT_NEAR(sigma_ias_kt / (units::mps_to_kt(p.sigma_u_mps) * ias_per_tas), 1.0, 0.15);
  EXPECT_LT(std::abs(altimeter_offset_ft), 3.0);
}

TEST(TurbulenceInstruments, TheNeedlesMoveInTurbulenceAndAreStillWithout) {
  const auto t = level_flight();
  const Series calm = level_readings(t, FlightEnvironment{});
  const Series rough = level_readings(t, turbulent("moderate", 3));
  const std::vector<double> Series::*needles[] = {&Series::vsi_fpm,  &Series::roll_deg, &Series::pitch_deg,
                                                  &Series::turn_dps, &Series::ball,     &Series::altimeter_ft};
  // After the first minute level (the VSI settles from the climb within it).
  const auto settled = [](const std::vector<double>& x) { return std::vector<double>(x.begin() + 1200, x.end()); };
  for (auto needle : needles) {
    EXPECT_LT(std_of(settled(calm.*needle)), 0.01);  // the VSI's tail from the climb: 0.002 fpm
    EXPECT_GT(std_of(rough.*needle), 0.1);
  }
  EXPECT_GT(std_of(rough.roll_deg), 0.5);  // degrees of bank
  EXPECT_GT(std_of(rough.vsi_fpm), 50.0);  // tens of feet per minute at least
}

// Read in time order, backwards, through another checkpoint interval and at odd times: the
// same bits.
TEST(TurbulenceInstruments, TheReadingsAreTheSameBitsHoweverTheFlightIsReached) {
  const auto t = level_flight();
  const FlightEnvironment env = turbulent("severe", 11);
  RealInstruments forward(t, env), backward(t, env);
  RealInstrumentParams other;
  other.checkpoint_interval_s = 3.7;
  RealInstruments coarse(t, env, other);
  const double times[] = {12.0, 300.05, 611.33, 777.7, 838.0};
  std::vector<RealReadings> a;
  for (double ts : times) a.push_back(forward.readings_at(ts));
  for (int i = 4; i >= 0; --i) {
    const RealReadings b = backward.readings_at(times[i]), c = coarse.evaluate_at(times[i]);
    for (const RealReadings& r : {b, c}) {
      EXPECT_EQ(r.ias_kt, a[std::size_t(i)].ias_kt) << times[i];
      EXPECT_EQ(r.altimeter_ft, a[std::size_t(i)].altimeter_ft) << times[i];
      EXPECT_EQ(r.vsi_ind_fpm, a[std::size_t(i)].vsi_ind_fpm) << times[i];
      EXPECT_EQ(r.ai_roll_deg, a[std::size_t(i)].ai_roll_deg) << times[i];
      EXPECT_EQ(r.ai_pitch_deg, a[std::size_t(i)].ai_pitch_deg) << times[i];
      EXPECT_EQ(r.turn_ind_dps, a[std::size_t(i)].turn_ind_dps) << times[i];
      EXPECT_EQ(r.ball_ind, a[std::size_t(i)].ball_ind) << times[i];
    }
  }
}

// The responses start at zero (the instruments start as without turbulence) and are calm without gusts.
TEST(TurbulenceInstruments, TheResponsesAreZeroAtTheStartAndCalmWithoutGusts) {
  const auto t = level_flight();
  const GustResponseSeries r(GustSeries(*t, TurbulenceLevel::Light, 5, kStepS));
  ASSERT_FALSE(r.calm());
  EXPECT_EQ(r.at(0.0).height_m, 0.0);
  EXPECT_EQ(r.at(0.0).bank_deg, 0.0);
  EXPECT_NE(r.at(100.0).height_m, 0.0);
  EXPECT_TRUE(GustResponseSeries(GustSeries()).calm());
  EXPECT_EQ(GustResponseSeries().at(5.0), GustResponse{});
}

// On the take-off roll the wheels hold the aircraft: in severe turbulence the altimeter, VSI
// and attitude indicator read what they read in calm air (the airspeed still feels the gust).
TEST(TurbulenceInstruments, OnTheGroundTheWheelsHoldTheAircraft) {
  const FlightPlan plan = test::make_plan({{0, 0, 90, 0}, {60, 0, 90, 1}, {120, 0, 90, 1}});
  const auto t =
      std::make_shared<const Trajectory>(plan, default_aircraft_profile(), SimOptions{1000, Integrator::Exact});
  RealInstruments calm(t, FlightEnvironment{}), rough(t, turbulent("severe", 7));
  double ias_spread_kt = 0.0;
  for (double t_s = 10.0; t_s <= 110.0; t_s += 5.0) {
    ASSERT_LT(t->state_at(t_s).position.z, kGustGroundHeightM);
    const RealReadings c = calm.readings_at(t_s), r = rough.readings_at(t_s);
    EXPECT_EQ(r.altimeter_ft, c.altimeter_ft) << t_s;
    EXPECT_EQ(r.vsi_ind_fpm, c.vsi_ind_fpm) << t_s;
    EXPECT_EQ(r.ai_roll_deg, c.ai_roll_deg) << t_s;
    EXPECT_EQ(r.ai_pitch_deg, c.ai_pitch_deg) << t_s;
    ias_spread_kt = std::max(ias_spread_kt, std::abs(r.ias_kt - c.ias_kt));
  }
  EXPECT_GT(ias_spread_kt, 0.5);
}

// Standing on a field 12 m above the take-off's (risen there at no speed, 1 m/s at most, then
// two minutes still), the wheels hold it too: the wind's ground (wind.hpp) is the gusts'.
TEST(TurbulenceInstruments, StandingOnAFieldAboveTheTakeOffsTheWheelsHoldIt) {
  const FlightPlan plan = test::make_plan({{0, 0, 90, 0}, {0, 3.6, 90, 0.2}, {0, 0, 90, 0.2}, {0, 0, 90, 2}});
  const auto t =
      std::make_shared<const Trajectory>(plan, default_aircraft_profile(), SimOptions{1000, Integrator::Exact});
  RealInstruments calm(t, FlightEnvironment{}), rough(t, turbulent("severe", 7));
  for (double t_s = 30.0; t_s <= 140.0; t_s += 5.0) {
    ASSERT_NEAR(t->state_at(t_s).position.z, 12.0, 1e-9);
    const RealReadings c = calm.readings_at(t_s), r = rough.readings_at(t_s);
    EXPECT_EQ(r.altimeter_ft, c.altimeter_ft) << t_s;
    EXPECT_EQ(r.vsi_ind_fpm, c.vsi_ind_fpm) << t_s;
    EXPECT_EQ(r.ai_roll_deg, c.ai_roll_deg) << t_s;
    EXPECT_EQ(r.ai_pitch_deg, c.ai_pitch_deg) << t_s;
  }
}

}  // namespace
}  // namespace gyropanel
