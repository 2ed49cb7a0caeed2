// Turbulence: the Dryden parameters against MIL-F-8785C's values, the gusts' statistics over
// level flight against those parameters, and their determinism (a pure function of the seed
// and the step, whatever the times they are read at).
#include "gyropanel/model/turbulence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/units.hpp"
#include "support/plan_builders.hpp"
#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

using test::kFt;

TEST(Turbulence, TheLevelsReadByName) {
  EXPECT_EQ(parse_turbulence_level("light"), TurbulenceLevel::Light);
  EXPECT_EQ(parse_turbulence_level("severe"), TurbulenceLevel::Severe);
  EXPECT_EQ(parse_turbulence_level(""), TurbulenceLevel::None);
  EXPECT_FALSE(parse_turbulence_level("Light"));
  EXPECT_STREQ(turbulence_level_name(TurbulenceLevel::Moderate), "moderate");
}

// The spec's values: above 2000 ft L = 1750 ft and sigma from Figure 7 (the table points);
// at 100 ft, L_w = 100 ft, L_u = 100 / (0.177 + 0.0823)^1.2 ft, sigma_w = 0.1 W20.
TEST(Turbulence, TheDrydenParametersAreTheSpecs) {
  const DrydenParams high = dryden_params(TurbulenceLevel::Moderate, 7500 * kFt);
  EXPECT_NEAR(high.sigma_u_mps, 10.1 * kFt, 1e-9);
  EXPECT_NEAR(high.sigma_w_mps, 10.1 * kFt, 1e-9);
  EXPECT_NEAR(high.length_u_m, 1750 * kFt, 1e-9);
  EXPECT_NEAR(dryden_params(TurbulenceLevel::Severe, 5625 * kFt).sigma_v_mps, (23.0 + 23.6) / 2 * kFt, 1e-9);
  EXPECT_NEAR(dryden_params(TurbulenceLevel::Light, 40000 * kFt).sigma_u_mps, 2.7 * kFt, 1e-9);
  const DrydenParams low = dryden_params(TurbulenceLevel::Light, 100 * kFt);
  const double k = 0.177 + 0.000823 * 100;
  const double sigma_w_fps = 0.1 * 15 * 1852.0 / 3600.0 / kFt;
  EXPECT_NEAR(low.length_w_m, 100 * kFt, 1e-9);
  EXPECT_NEAR(low.length_u_m, 100 / std::pow(k, 1.2) * kFt, 1e-9);
  EXPECT_NEAR(low.sigma_w_mps, sigma_w_fps * kFt, 1e-9);
  EXPECT_NEAR(low.sigma_u_mps, sigma_w_fps / std::pow(k, 0.4) * kFt, 1e-9);
  const DrydenParams blend = dryden_params(TurbulenceLevel::Light, 1500 * kFt);  // half way
  EXPECT_NEAR(blend.length_u_m, (dryden_params(TurbulenceLevel::Light, 1000 * kFt).length_u_m + 1750 * kFt) / 2, 1e-9);
  EXPECT_EQ(dryden_params(TurbulenceLevel::None, 1000.0).sigma_u_mps, 0.0);
}

TEST(Turbulence, TheCounterNormalsAreStandardAndIndependentOfTheOrderOfUse) {
  double sum = 0, sum2 = 0, lag = 0;
  const int n = 200000;
  double previous = 0;
  for (int i = 0; i < n; ++i) {
    const double x = counter_normal(7, 0, std::uint64_t(i));
    sum += x;
    sum2 += x * x;
    lag += x * previous;
    previous = x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  EXPECT_NEAR(lag / n, 0.0, 0.01);
  EXPECT_EQ(counter_normal(7, 2, 12345), counter_normal(7, 2, 12345));
  EXPECT_NE(counter_normal(7, 2, 12345), counter_normal(8, 2, 12345));
  EXPECT_NE(counter_normal(7, 1, 12345), counter_normal(7, 2, 12345));
}

struct Stats {
  double sigma_mps, correlation_s;
};

// The standard deviation and the e-folding time of the autocorrelation of one axis.
Stats stats_of(const std::vector<Gust>& g, double Gust::*axis, double step_s) {
  double mean = 0;
  for (const Gust& x : g) mean += x.*axis;
  mean /= double(g.size());
  const auto covariance = [&](std::size_t lag) {
    double c = 0;
    for (std::size_t i = lag; i < g.size(); ++i) c += (g[i].*axis - mean) * (g[i - lag].*axis - mean);
    return c / double(g.size() - lag);
  };
  const double var = covariance(0);
  std::size_t lag = 1;
  while (lag < g.size() / 2 && covariance(lag) > var / std::exp(1.0)) ++lag;
  return {std::sqrt(var), double(lag) * step_s};
}

// Ten minutes level at about 8000 ft above the ground and 250 kt, moderate (a four-minute climb
// first): L = 1750 ft, sigma the Figure 7 value. Each axis's standard deviation is within 15 %
// of sigma and its correlation time within 30 % of the filter's (L_u / V for u, L / 2V for v
// and w), averaged over eight seeds (one flight of ten minutes is only about 140 correlation
// times of u: one flight's estimates scatter by about 8 %).
TEST(Turbulence, TenMinutesOfLevelFlightHaveTheDrydenStatistics) {
  const double v_kmh = 250 * 1.852, climb_kmh = 8000 * kFt / 240.0 * 3.6;
  const FlightPlan plan =
      test::make_plan({{v_kmh, climb_kmh, 90, 0}, {v_kmh, climb_kmh, 90, 4}, {v_kmh, 0, 90, 0.01}, {v_kmh, 0, 90, 10}});
  const Trajectory t(plan, AircraftProfile{}, SimOptions{1000, Integrator::Exact});
  const double level_from_s = 4.01 * 60, step_s = 0.05;
  const FlightState level = t.state_at(level_from_s + 1);
  const DrydenParams p = dryden_params(TurbulenceLevel::Moderate, level.position.z);
  ASSERT_NEAR(units::m_to_ft(level.position.z), 8010, 1);
  ASSERT_NEAR(p.length_u_m, 1750 * kFt, 1e-9);
  const double v = level.tas_mps;
  Stats mean[3] = {};
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed) {
    const GustSeries series(t, TurbulenceLevel::Moderate, std::uint64_t(seed), step_s);
    const std::vector<Gust> level_gusts(series.steps().begin() + std::ptrdiff_t(level_from_s / step_s) + 1,
                                        series.steps().end());
    ASSERT_EQ(level_gusts.size(), 12000u);
    const Stats s[3] = {stats_of(level_gusts, &Gust::u_mps, step_s), stats_of(level_gusts, &Gust::v_mps, step_s),
                        stats_of(level_gusts, &Gust::w_mps, step_s)};
    for (int i = 0; i < 3; ++i) {
      mean[i].sigma_mps += s[i].sigma_mps / seeds;
      mean[i].correlation_s += s[i].correlation_s / seeds;
    }
  }
  const double sigma[3] = {p.sigma_u_mps, p.sigma_v_mps, p.sigma_w_mps};
  const double tau[3] = {p.length_u_m / v, p.length_v_m / (2 * v), p.length_w_m / (2 * v)};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean[i].sigma_mps / sigma[i], 1.0, 0.15) << "axis " << i;
    EXPECT_NEAR(mean[i].correlation_s / tau[i], 1.0, 0.30) << "axis " << i;
  }
}

// The gusts are a function of the seed and the step alone: reading them at other times, in
// another order or from another series built the same way gives the same bits.
TEST(Turbulence, TheSameFlightHasTheSameGustsHoweverTheyAreRead) {
  const FlightPlan plan = test::make_plan({{200, 10, 0, 0}, {250, 20, 270, 3}});
  const Trajectory t(plan, AircraftProfile{}, SimOptions{500, Integrator::Euler});
  const GustSeries a(t, TurbulenceLevel::Severe, 42, 0.05), b(t, TurbulenceLevel::Severe, 42, 0.05);
  const GustSeries other(t, TurbulenceLevel::Severe, 43, 0.05);
  for (double ts : {170.0, 3.0, 99.95, 0.0, 180.0, 99.95}) {
    EXPECT_EQ(a.at(ts), b.at(ts)) << ts;
    EXPECT_NE(a.at(ts), other.at(ts)) << ts;
  }
  EXPECT_EQ(a.at(100.0), a.steps()[2000]);
  EXPECT_EQ(a.at(100.04), a.steps()[2000]);  // the step at or before t
  EXPECT_TRUE(GustSeries(t, TurbulenceLevel::None, 42, 0.05).calm());
  EXPECT_EQ(GustSeries().at(10.0), Gust{});
}

}  // namespace
}  // namespace gyropanel
