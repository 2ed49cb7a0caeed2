// The World Magnetic Model 2025 against NOAA's published test values (WMM2025_TEST_VALUES.txt,
// the table of the WMM2025 report: heights above the WGS84 ellipsoid, X north, Y east, Z down),
// the guide's places in mid-2026, and the field along a flight.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/magnetic_field.hpp"
#include "gyropanel/model/magnetic_field_path.hpp"
#include "gyropanel/model/real_environment.hpp"
#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel {
namespace {

struct NoaaRow {
  double year, height_km, lat, lon, x_nT, y_nT, z_nT, h_nT, f_nT, i_deg, d_deg;
};
// NOAA NCEI's WMM2025 test values (public domain), as published.
constexpr NoaaRow kNoaaRows[] = {
    {2025.0, 0, 80, 0, 6521.6, 145.9, 54791.5, 6523.2, 55178.5, 83.21, 1.28},
    {2025.0, 0, 0, 120, 39677.8, -109.6, -10580.2, 39677.9, 41064.3, -14.93, -0.16},
    {2025.0, 0, -80, 240, 6117.5, 15751.9, -52022.5, 16898.1, 54698.2, -72.00, 68.78},
    {2025.0, 100, 80, 0, 6216.0, 92.4, 52598.8, 6216.7, 52964.9, 83.26, 0.85},
    {2025.0, 100, 0, 120, 37688.6, -96.2, -10152.1, 37688.7, 39032.1, -15.08, -0.15},
    {2025.0, 100, -80, 240, 5907.6, 14780.3, -49540.7, 15917.1, 52035.0, -72.19, 68.21},
    {2027.5, 0, 80, 0, 6500.8, 294.5, 54869.4, 6507.5, 55253.9, 83.24, 2.59},
    {2027.5, 0, 0, 120, 39701.6, -167.4, -10381.8, 39702.0, 41036.9, -14.65, -0.24},
    {2027.5, 0, -80, 240, 6200.7, 15730.3, -51783.7, 16908.3, 54474.2, -71.92, 68.49},
    {2027.5, 100, 80, 0, 6196.7, 233.8, 52670.5, 6201.1, 53034.3, 83.29, 2.16},
    {2027.5, 100, 0, 120, 37711.5, -148.7, -9969.8, 37711.8, 39007.4, -14.81, -0.23},
    {2027.5, 100, -80, 240, 5984.0, 14760.1, -49317.7, 15927.0, 51825.7, -72.10, 67.93},
};

TEST(MagneticField, TheBundledModelIsWmm2025ToDegreeTwelve) {
  EXPECT_EQ(wmm2025().name(), "WMM-2025");
  EXPECT_EQ(wmm2025().epoch_year(), 2025.0);
  EXPECT_EQ(wmm2025().degree(), 12);
}

// The published values are rounded to 0.1 nT and 0.01 deg: half of that, and a little.
// The field's date: the default without one, and inside the model's five years always.
TEST(MagneticField, TheDateIsTheDefaultOrTheFlightsInsideTheModelsYears) {
  EXPECT_DOUBLE_EQ(magnetic_year(std::nullopt), decimal_year(kDefaultMagneticDateUnixMs));
  EXPECT_DOUBLE_EQ(magnetic_year(1396051200000), 2025.0);                       // 2014-03-29, the Cessna's track
  EXPECT_DOUBLE_EQ(magnetic_year(946684800000), 2025.0);                        // 2000-01-01
  EXPECT_DOUBLE_EQ(magnetic_year(2208988800000), 2030.0);                       // 2040-01-01
  EXPECT_DOUBLE_EQ(magnetic_year(1798761600000), decimal_year(1798761600000));  // 2027-01-01
  EXPECT_NEAR(magnetic_year(1798761600000), 2027.0, 1e-9);
}

TEST(MagneticField, GivesNoaasTestValues) {
  for (const NoaaRow& r : kNoaaRows) {
    const MagneticElements e = wmm2025().at(r.lat, r.lon, r.height_km * 1000.0, r.year);
    const std::string at = std::to_string(r.year) + " " + std::to_string(r.lat) + "," + std::to_string(r.lon);
    EXPECT_NEAR(e.north_nT, r.x_nT, 0.06) << at;
    EXPECT_NEAR(e.east_nT, r.y_nT, 0.06) << at;
    EXPECT_NEAR(e.down_nT, r.z_nT, 0.06) << at;
    EXPECT_NEAR(std::hypot(e.north_nT, e.east_nT), r.h_nT, 0.06) << at;
    EXPECT_NEAR(std::hypot(std::hypot(e.north_nT, e.east_nT), e.down_nT), r.f_nT, 0.06) << at;
    EXPECT_NEAR(e.inclination_deg, r.i_deg, 0.0051) << at;
    EXPECT_NEAR(e.declination_deg, r.d_deg, 0.0051) << at;
  }
}

// The guide's places at sea level in mid-2026 (the tilted dipole was 8-17 deg off at them).
TEST(MagneticField, TheGuidesPlacesInMid2026) {
  struct Place {
    const char* name;
    double lat, lon, variation_deg, dip_deg;
  };
  for (const Place& p :
       {Place{"central England", 52.5, -1.5, 1.0, 67.0}, Place{"the Alps", 46.5, 10.0, 3.0, 63.0},
        Place{"Florida", 28.0, -81.5, -7.0, 57.0}, Place{"New Zealand's South Island", -44.0, 170.5, 25.0, -69.0}}) {
    const MagneticElements e = wmm2025().at(p.lat, p.lon, 0.0, 2026.5);
    EXPECT_NEAR(e.declination_deg, p.variation_deg, 1.5) << p.name;
    EXPECT_NEAR(e.inclination_deg, p.dip_deg, 1.5) << p.name;
  }
}

TEST(MagneticField, TheDefaultPlaceHasTheTextbooksDipAndDateIsInsideTheModel) {
  const FlightEnvironment env;
  const double year = decimal_year(kDefaultMagneticDateUnixMs);
  EXPECT_GE(year, 2025.0);
  EXPECT_LT(year, 2030.0);
  EXPECT_GT(env.origin_lat_deg, 30.0);
  EXPECT_LT(env.origin_lat_deg, 60.0);
  EXPECT_GT(effective_dip_deg(env, year), 60.0);
  EXPECT_LT(effective_dip_deg(env, year), 70.0);
  EXPECT_EQ(env.field_elevation_m, 0.0);
}

TEST(MagneticField, AnExplicitVariationAndDipWin) {
  FlightEnvironment env;
  env.origin_lat_deg = -44.0;
  env.origin_lon_deg = 170.5;
  EXPECT_GT(effective_variation_deg(env, 2026.5), 20.0);
  env.variation_deg = -3.5;
  env.dip_deg = 64.0;
  EXPECT_EQ(effective_variation_deg(env, 2026.5), -3.5);
  EXPECT_EQ(effective_dip_deg(env, 2026.5), 64.0);
}

// Days counted by hand: 2026-07-02T12:00Z is day 182.5 of 365; 2028 is a leap year.
TEST(MagneticField, DecimalYears) {
  EXPECT_DOUBLE_EQ(decimal_year(1767225600000), 2026.0);  // 2026-01-01T00:00:00Z
  EXPECT_NEAR(decimal_year(1767225600000 + 182 * 86400000LL + 43200000LL), 2026.0 + 182.5 / 365.0, 1e-12);
  EXPECT_NEAR(decimal_year(1830297600000 + 366 * 86400000LL / 2), 2028.5, 1e-12);  // 2028-01-01 + 183 d
}

TEST(MagneticField, RefusesAMalformedCoefficientLineAtItsColumn) {
  std::vector<Diagnostic> d;
  const auto m = MagneticModel::parse("    2025.0  WMM-X  11/13/2024\n  1  0  -29351.8  0.0  12.x  0.0\n", "x.cof", d);
  EXPECT_FALSE(m);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(format_diagnostic(d[0]), "x.cof:2:24: error: '12.x' is not a number");
}

// A flight 100 km north from the Alps: the field along it is the model's at each place.
TEST(MagneticField, AlongAPathFollowsThePosition) {
  const char* table =
      "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n"
      "0,200,0,0,0\n"
      "1,200,0,0,30\n";
  TableReadResult read = read_table_text(table, "path.csv");
  ASSERT_TRUE(read.plan) << (read.diagnostics.empty() ? "" : format_diagnostic(read.diagnostics[0]));
  const Trajectory trajectory(*read.plan, default_aircraft_profile(), SimOptions{});
  FlightEnvironment env;
  env.origin_lat_deg = 46.5;
  env.origin_lon_deg = 10.0;
  const MagneticFieldAlongPath path(trajectory, env, wmm2025(), 2026.5);
  const double lat_end = 46.5 + 100000.0 / 111170.0;  // 100 km north, about 0.9 deg
  EXPECT_NEAR(path.dip_deg(0.0), wmm2025().at(46.5, 10.0, 0.0, 2026.5).inclination_deg, 1e-12);
  EXPECT_NEAR(path.dip_deg(1800.0), wmm2025().at(lat_end, 10.0, 0.0, 2026.5).inclination_deg, 0.01);
  EXPECT_NEAR(path.variation_deg(1800.0), wmm2025().at(lat_end, 10.0, 0.0, 2026.5).declination_deg, 0.01);
  EXPECT_GT(path.dip_deg(1800.0) - path.dip_deg(0.0), 0.5);  // about 0.7 deg per 100 km there
  env.dip_deg = 10.0;
  EXPECT_EQ(MagneticFieldAlongPath(trajectory, env, wmm2025(), 2026.5).dip_deg(900.0), 10.0);
}

// standard-rate-360.csv turns right from north at 285 s. At the default place (dip 67 deg) the
// compass first swings the other way and then lags (the northerly turning error); with no dip
// it follows the heading within the card's own lag.
TEST(MagneticField, TheDefaultPlaceShowsTheNortherlyTurningError) {
  TableReadResult read = read_table_file(test::flight_path("standard-rate-360.csv"));
  ASSERT_TRUE(read.plan);
  const auto traj = std::make_shared<const Trajectory>(*read.plan, default_aircraft_profile(), SimOptions{});
  const RealInstrumentParams& params = traj->profile().instrument_params;
  RealInstruments here(traj, FlightEnvironment{}, params, InstrumentMode::Real);
  const double variation = here.variation_deg(290.0);
  const auto error_deg = [&](RealInstruments& r, double t) {
    const double magnetic = traj->state_at(t).heading_deg - r.variation_deg(t);
    return std::remainder(r.readings_at(t).compass_ind_deg - magnetic, 360.0);
  };
  EXPECT_GT(variation, 0.0);
  EXPECT_LT(std::remainder(here.readings_at(290.0).compass_ind_deg, 360.0), 0.0);  // left of north
  EXPECT_LT(error_deg(here, 300.0), -30.0);
  FlightEnvironment no_dip;
  no_dip.dip_deg = 0.0;
  RealInstruments level(traj, no_dip, params, InstrumentMode::Real);
  EXPECT_LT(std::abs(error_deg(level, 300.0)), 6.0);
}

}  // namespace
}  // namespace gyropanel
