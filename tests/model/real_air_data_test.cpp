// The atmosphere of the day and the pitot-static relations, against published ISA values and
// closed forms written out here (not the code's helpers).
#include "gyropanel/model/real_air_data.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

// The constants as the guide gives them (reference-facts.md, instrument-models.md).
using test::kG, test::kR, test::kGamma, test::kT0, test::kP0, test::kL, test::kEarthR, test::kFt, test::kKt,
    test::geopotential;

// Troposphere of a day with sea-level pressure qnh_pa and a constant deviation dev:
// dp/p = -g dH / (R (T0 + dev - L H))  =>  p = qnh ((T0 + dev - L H) / (T0 + dev))^(g / (R L)).
double day_pressure(double h, double qnh_pa, double dev) {
  return qnh_pa * std::pow((kT0 + dev - kL * h) / (kT0 + dev), kG / (kR * kL));
}
double day_temperature(double h, double dev) { return kT0 + dev - kL * h; }

// Pressure altitude of p in the ISA troposphere, and what an altimeter set to K shows.
double pressure_altitude(double p) { return kT0 / kL * (1.0 - std::pow(p / kP0, kR * kL / kG)); }
double altimeter(double p, double k_pa) { return pressure_altitude(p) - pressure_altitude(k_pa); }

// St Venant, then the CAS relation, each written from the guide.
double cas(double tas, double p, double t) {
  const double m = tas / std::sqrt(kGamma * kR * t);
  const double qc = p * (std::pow(1.0 + 0.2 * m * m, 3.5) - 1.0);
  const double a0 = std::sqrt(kGamma * kR * kT0);
  return a0 * std::sqrt(5.0 * (std::pow(qc / kP0 + 1.0, 1.0 / 3.5) - 1.0));
}

// ---- the standard day against the published table (US Std Atm 1976) ----

TEST(RealAirData, StandardDayMatchesTheIsaTable) {
  const air::DayAtmosphere day;
  struct Row {
    double h, t, p, rho;
  };
  // reference-facts.md gives p to 0.1 Pa and rho to 1e-5 (their rounding).
  for (const Row& r :
       {Row{0, 288.15, 101325.0, 1.22500}, Row{1000, 281.65, 89874.6, 1.11164}, Row{5000, 255.65, 54019.9, 0.73612},
        Row{11000, 216.65, 22632.1, 0.36392}, Row{20000, 216.65, 5474.9, 0.08803}}) {
    const IsaState s = day.at_geopotential(r.h);
    EXPECT_NEAR(s.temperature_k, r.t, 1e-9) << r.h;
    EXPECT_NEAR(s.pressure_pa, r.p, 0.1) << r.h;
    EXPECT_NEAR(s.density_kgm3, r.rho, 1e-5) << r.h;
  }
}

TEST(RealAirData, DaysFollowTheHydrostaticClosedForm) {
  for (double qnh : {990.0, 1013.25, 1030.0}) {
    for (double dev : {-20.0, -10.0, 0.0, 15.0, 25.0}) {
      const air::DayAtmosphere day(qnh, dev);
      for (double h : {-300.0, 0.0, 1500.0, 3000.0, 8000.0, 10999.0}) {
        const IsaState s = day.at_geopotential(h);
        EXPECT_NEAR(s.temperature_k, day_temperature(h, dev), 1e-9);
        EXPECT_NEAR(s.pressure_pa / day_pressure(h, qnh * 100.0, dev), 1.0, 1e-6) << qnh << " " << dev << " " << h;
        EXPECT_NEAR(s.density_kgm3, s.pressure_pa / (kR * s.temperature_k), 1e-5 * s.density_kgm3);
        EXPECT_NEAR(s.speed_of_sound_mps, std::sqrt(kGamma * kR * s.temperature_k), 1e-5);
      }
      // Above the tropopause the layer is isothermal at 216.65 K + dev: exponential decay.
      const double p11 = day_pressure(11000.0, qnh * 100.0, dev);
      const double expected = p11 * std::exp(-kG * 4000.0 / (kR * (216.65 + dev)));
      EXPECT_NEAR(day.at_geopotential(15000.0).pressure_pa / expected, 1.0, 1e-6);
    }
  }
}

TEST(RealAirData, ColdDayHasLowerPressureAloftWarmDayHigher) {
  const air::DayAtmosphere cold(1013.25, -15.0), standard, warm(1013.25, 15.0);
  for (double h : {500.0, 3000.0, 6000.0}) {
    EXPECT_LT(cold.at_geopotential(h).pressure_pa, standard.at_geopotential(h).pressure_pa);
    EXPECT_GT(warm.at_geopotential(h).pressure_pa, standard.at_geopotential(h).pressure_pa);
  }
}

TEST(RealAirData, GeometricHeightIsConvertedToGeopotential) {
  const air::DayAtmosphere day(1005.0, 7.0);
  for (double z : {100.0, 3000.0, 9000.0}) {
    const double h = geopotential(z);
    EXPECT_LT(h, z);
    EXPECT_NEAR(day.at_geometric(z).pressure_pa / day_pressure(h, 100500.0, 7.0), 1.0, 1e-6) << z;
  }
  // At 3000 m the difference is 1.4 m, i.e. 17 Pa: enough to see.
  EXPECT_NEAR(3000.0 - geopotential(3000.0), 1.4152, 1e-3);
  EXPECT_NEAR(air::geopotential_m(3000.0), geopotential(3000.0), 1e-9);
}

// ---- airspeed ----

TEST(RealAirData, IasAt3000mStandardDayIs83Point8Knots) {
  const air::DayAtmosphere day;
  const IsaState s = day.at_geopotential(3000.0);
  const double ias = air::cas_from_impact_pressure_mps(air::impact_pressure_pa(50.0, s.pressure_pa, s.temperature_k));
  EXPECT_NEAR(ias / kKt, 83.8, 0.05);  // the guide's and the check value
  EXPECT_NEAR(ias, cas(50.0, day_pressure(3000.0, kP0, 0.0), day_temperature(3000.0, 0.0)), 1e-6);
  EXPECT_LT(ias / kKt, 50.0 / kKt - 10.0);  // not the 97.2 kt of the TAS
}

TEST(RealAirData, IasEqualsTasAtSeaLevelOnAStandardDay) {
  for (double v : {10.0, 50.0, 120.0, 300.0, 400.0, 600.0}) {  // both sides of Mach 1
    const double qc = air::impact_pressure_pa(v, kP0, kT0);
    EXPECT_NEAR(air::cas_from_impact_pressure_mps(qc), v, 1e-6 * v) << v;
  }
}

TEST(RealAirData, IasAtSeveralHeightsAndDays) {
  for (double dev : {-20.0, 0.0, 20.0}) {
    for (double qnh : {980.0, 1013.25, 1040.0}) {
      const air::DayAtmosphere day(qnh, dev);
      for (double h : {0.0, 1000.0, 3000.0, 6000.0}) {
        for (double v : {30.0, 60.0, 90.0}) {
          const IsaState s = day.at_geopotential(h);
          const double got =
              air::cas_from_impact_pressure_mps(air::impact_pressure_pa(v, s.pressure_pa, s.temperature_k));
          const double want = cas(v, day_pressure(h, qnh * 100.0, dev), day_temperature(h, dev));
          EXPECT_NEAR(got, want, 1e-5 * want) << dev << " " << qnh << " " << h << " " << v;
        }
      }
    }
  }
  // Physics: at one height and TAS, IAS is lower in thinner air (warm day, low pressure).
  const auto ias_at = [](double qnh, double dev) {
    const IsaState s = air::DayAtmosphere(qnh, dev).at_geopotential(2000.0);
    return air::cas_from_impact_pressure_mps(air::impact_pressure_pa(60.0, s.pressure_pa, s.temperature_k));
  };
  EXPECT_LT(ias_at(1013.25, 20.0), ias_at(1013.25, 0.0));
  EXPECT_LT(ias_at(990.0, 0.0), ias_at(1013.25, 0.0));
}

// ---- altimeter ----

TEST(RealAirData, AltimeterReadsTheIsaTableHeightsOnAStandardDay) {
  // The table's pressures at 1000 and 5000 m geopotential read those heights.
  EXPECT_NEAR(air::altimeter_indicated_m(89874.6, 1013.25), 1000.0, 0.02);
  EXPECT_NEAR(air::altimeter_indicated_m(54019.9, 1013.25), 5000.0, 0.02);
  EXPECT_NEAR(air::altimeter_indicated_m(101325.0, 1013.25), 0.0, 1e-9);
  // Above the tropopause, through the isothermal layer.
  EXPECT_NEAR(air::standard_pressure_altitude_m(22632.1), 11000.0, 0.05);
  EXPECT_NEAR(air::standard_pressure_altitude_m(5474.9), 20000.0, 0.1);
}

TEST(RealAirData, AltimeterOnColdWarmAndLowPressureDays) {
  for (double dev : {-30.0, -10.0, 0.0, 10.0, 30.0}) {
    for (double qnh : {960.0, 1013.25, 1045.0}) {
      for (double kollsman : {qnh, 1013.25}) {
        for (double h : {0.0, 1000.0, 3000.0, 6000.0}) {
          const double p = air::DayAtmosphere(qnh, dev).at_geopotential(h).pressure_pa;
          const double want = altimeter(day_pressure(h, qnh * 100.0, dev), kollsman * 100.0);
          EXPECT_NEAR(air::altimeter_indicated_m(p, kollsman), want, 1e-3) << dev << " " << qnh << " " << h;
        }
      }
    }
  }
  // Signs: cold reads high, warm low ("high to low, look out below"), about 4 % per 10 C;
  // a low with the altimeter left on the standard setting reads high.
  const double h = 3000.0;
  const auto reading = [&](double qnh, double dev, double k) {
    return air::altimeter_indicated_m(air::DayAtmosphere(qnh, dev).at_geopotential(h).pressure_pa, k);
  };
  const double cold = reading(1013.25, -10.0, 1013.25), warm = reading(1013.25, 10.0, 1013.25);
  EXPECT_GT(cold, h);
  EXPECT_LT(warm, h);
  EXPECT_GT((cold - h) / h, 0.03);
  EXPECT_LT((cold - h) / h, 0.045);
  EXPECT_GT(reading(990.0, 0.0, 1013.25), h + 150.0);  // 23 hPa x ~8.5 m/hPa
  EXPECT_NEAR(reading(990.0, 0.0, 990.0), h, 25.0);    // set to the QNH: near right again
  EXPECT_LT(reading(1035.0, 0.0, 1013.25), h - 150.0);
}

TEST(RealAirData, OneHectopascalIsAbout27To30FeetNearSeaLevel) {
  const double per_hpa_ft = (air::altimeter_indicated_m(kP0, 1014.25) - air::altimeter_indicated_m(kP0, 1013.25)) / kFt;
  EXPECT_GT(per_hpa_ft, 27.0);
  EXPECT_LT(per_hpa_ft, 30.0);
}

// ---- OAT probe ----

TEST(RealAirData, RamRiseIsVSquaredOverTwoCp) {
  const double cp = kGamma * kR / (kGamma - 1.0);
  for (double v : {50.0, 160.0}) {
    const double m = v / std::sqrt(kGamma * kR * kT0);
    const double rise = air::ram_temperature_k(kT0, m, 1.0) - kT0;
    EXPECT_NEAR(rise, v * v / (2.0 * cp), 1e-4) << v;
  }
  // The guide's figures: about +1.2 K at 50 m/s (full recovery) and about +10 K at 160 m/s
  // (its recovery factor of about 0.8).
  EXPECT_NEAR(air::ram_temperature_k(kT0, 50.0 / std::sqrt(kGamma * kR * kT0), 1.0) - kT0, 1.24, 0.01);
  EXPECT_NEAR(air::ram_temperature_k(kT0, 160.0 / std::sqrt(kGamma * kR * kT0), 0.8) - kT0, 10.2, 0.1);
}

}  // namespace
}  // namespace gyropanel
