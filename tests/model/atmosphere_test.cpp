// ISA against the published US Standard Atmosphere 1976 table (docs: reference-facts.md),
// plus physical properties the table does not print: continuity, monotonic pressure and the
// hydrostatic balance dp/dh = -rho g0.
#include "gyropanel/model/atmosphere.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gyropanel {
namespace {

struct TableRow {
  double h_m, t_K, p_Pa, rho_kgm3, a_mps;
};

// USSA 1976 as printed; each value is good to half a unit of its last printed digit.
constexpr TableRow kPublished[] = {
    {0.0, 288.15, 101325.0, 1.22500, 340.29},   {1000.0, 281.65, 89874.6, 1.11164, 336.43},
    {5000.0, 255.65, 54019.9, 0.73612, 320.53}, {11000.0, 216.65, 22632.1, 0.36392, 295.07},
    {20000.0, 216.65, 5474.9, 0.08803, 295.07},
};

// 0.6 of the last printed digit: the rounding half-unit plus a small margin.
constexpr double kTolT_K = 0.006;
constexpr double kTolP_Pa = 0.06;  // tighter than 0.01 % everywhere in the table
constexpr double kTolRho = 0.000006;
constexpr double kTolA = 0.006;

TEST(AtmosphereTest, MatchesPublishedTable) {
  for (const auto& row : kPublished) {
    SCOPED_TRACE(row.h_m);
    const IsaState s = isa_at(row.h_m);
    EXPECT_NEAR(s.temperature_k, row.t_K, kTolT_K);
    EXPECT_NEAR(s.pressure_pa, row.p_Pa, kTolP_Pa);
    EXPECT_NEAR(s.pressure_pa, row.p_Pa, row.p_Pa * 1e-4);  // the 0.01 % bound, stated
    EXPECT_NEAR(s.density_kgm3, row.rho_kgm3, kTolRho);
    EXPECT_NEAR(s.speed_of_sound_mps, row.a_mps, kTolA);
  }
}

TEST(AtmosphereTest, SeaLevelIsExactlyTheStandard) {
  const IsaState s = isa_at(0.0);
  EXPECT_DOUBLE_EQ(s.temperature_k, isa::kT0_K);
  EXPECT_DOUBLE_EQ(s.pressure_pa, isa::kP0_Pa);
  EXPECT_NEAR(s.density_kgm3, isa::kRho0_kgm3, 1e-5);
}

TEST(AtmosphereTest, UpperLayersMatchUssa1976) {
  // USSA 1976 Table 1: 32 km 228.65 K, 868.02 Pa; 47 km 270.65 K, 110.91 Pa.
  const IsaState s32 = isa_at(32000.0);
  EXPECT_NEAR(s32.temperature_k, 228.65, kTolT_K);
  EXPECT_NEAR(s32.pressure_pa, 868.02, 868.02 * 1e-4);
  const IsaState s47 = isa_at(47000.0);
  EXPECT_NEAR(s47.temperature_k, 270.65, kTolT_K);
  EXPECT_NEAR(s47.pressure_pa, 110.91, 110.91 * 1e-4);
  // 20..32 km warms at +1.0 K/km, 32..47 km at +2.8 K/km.
  EXPECT_NEAR(isa_at(26000.0).temperature_k, 222.65, 1e-9);
  EXPECT_NEAR(isa_at(40000.0).temperature_k, 251.05, 1e-9);
}

TEST(AtmosphereTest, ContinuousAtLayerBoundaries) {
  for (double boundary : {11000.0, 20000.0, 32000.0}) {
    SCOPED_TRACE(boundary);
    const IsaState below = isa_at(boundary - 1e-6);
    const IsaState above = isa_at(boundary + 1e-6);
    EXPECT_NEAR(below.temperature_k, above.temperature_k, 1e-6);
    EXPECT_NEAR(below.pressure_pa, above.pressure_pa, 1e-6 * below.pressure_pa);
    EXPECT_NEAR(below.density_kgm3, above.density_kgm3, 1e-6 * below.density_kgm3);
  }
}

TEST(AtmosphereTest, PressureFallsMonotonically) {
  double previous = isa_at(-5000.0).pressure_pa;
  for (double h = -4900.0; h <= 47000.0; h += 100.0) {
    const double p = isa_at(h).pressure_pa;
    ASSERT_LT(p, previous) << "at " << h << " m";
    previous = p;
  }
}

TEST(AtmosphereTest, PressureGradientBalancesTheAirsWeightAtEveryLevel) {
  // Independent of the layer formulas: dp/dh must equal -rho g0 everywhere.
  for (double h : {-3000.0, 500.0, 7000.0, 15000.0, 25000.0, 40000.0}) {
    SCOPED_TRACE(h);
    const double dh = 0.5;
    const double dpdh = (isa_at(h + dh).pressure_pa - isa_at(h - dh).pressure_pa) / (2 * dh);
    const double rho = isa_at(h).density_kgm3;
    EXPECT_NEAR(dpdh, -rho * isa::kG0_mps2, 1e-6 * rho * isa::kG0_mps2 + 1e-7);
  }
}

TEST(AtmosphereTest, IdealGasAndSpeedOfSound) {
  for (double h : {-5000.0, 0.0, 3000.0, 18000.0, 30000.0, 45000.0}) {
    const IsaState s = isa_at(h);
    EXPECT_NEAR(s.pressure_pa, s.density_kgm3 * isa::kR_JkgK * s.temperature_k, 1e-9 * s.pressure_pa);
    EXPECT_NEAR(s.speed_of_sound_mps, std::sqrt(isa::kGamma * isa::kR_JkgK * s.temperature_k), 1e-9);
  }
}

TEST(AtmosphereTest, BelowSeaLevelExtendsTroposphere) {
  const IsaState s = isa_at(-1000.0);
  EXPECT_NEAR(s.temperature_k, 294.65, 1e-9);
  EXPECT_GT(s.pressure_pa, isa::kP0_Pa);
  EXPECT_NEAR(isa_at(-5000.0).temperature_k, 320.65, 1e-9);
}

TEST(AtmosphereTest, ClampsOutsideValidRange) {
  EXPECT_DOUBLE_EQ(isa_at(-6000.0).pressure_pa, isa_at(-5000.0).pressure_pa);
  EXPECT_DOUBLE_EQ(isa_at(-1e9).temperature_k, isa_at(-5000.0).temperature_k);
  EXPECT_DOUBLE_EQ(isa_at(50000.0).pressure_pa, isa_at(47000.0).pressure_pa);
  EXPECT_DOUBLE_EQ(isa_at(1e9).temperature_k, isa_at(47000.0).temperature_k);
  const IsaState inf_up = isa_at(INFINITY);
  EXPECT_DOUBLE_EQ(inf_up.pressure_pa, isa_at(47000.0).pressure_pa);
}

}  // namespace
}  // namespace gyropanel
