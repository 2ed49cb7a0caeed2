// The table writer against literal text, and its text read back by the table reader.
#include "gyropanel/model/table_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

Maneuver row(double v_kmh, double vz_kmh, double heading_deg, double duration_min, const char* note) {
  Maneuver m;
  m.v_hor_mps = units::kmh_to_mps(v_kmh);
  m.v_vert_mps = units::kmh_to_mps(vz_kmh);
  m.heading_deg = heading_deg;
  m.duration_s = duration_min * 60;
  m.note = note;
  return m;
}

TEST(TableWriter, WritesCommentsTheHeaderAndOneRowPerManeuver) {
  FlightPlan plan;
  plan.maneuvers = {row(0, 0, 0, 0, "start"), row(120, -3.5, 90, 0.5, "turn, right"), row(180.0004, 0, -400.25, 2, "")};
  EXPECT_EQ(format_table_text(plan, {"first", "second"}),
            "# first\n# second\n"
            "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n"
            "0,0,0,0,0,start\n"
            "1,120,-3.5,90,0.5,\"turn, right\"\n"
            "2,180,0,-400.25,2,\n");
}

TEST(TableWriter, HeaderLineIsTheFirstLineOfATableWithoutComments) {
  const std::string text = format_table_text(FlightPlan{}, {});
  EXPECT_EQ(text, std::string(kTableHeaderLine) + "\n");
}

TEST(TableWriter, SpeedsReadBackAsTheThreeDecimalsWritten) {
  FlightPlan plan;
  plan.maneuvers = {row(0, 0, 0, 0, "a"), row(123.4564, 7.0006, 12.5, 1.25, "b")};
  const std::string text = format_table_text(plan, {});
  EXPECT_NE(text.find("1,123.456,7.001,12.5,1.25,b\n"), std::string::npos) << text;
  const TableReadResult back = read_table_text(text, "written.csv");
  ASSERT_TRUE(back.plan) << text;
  EXPECT_EQ(back.plan->maneuvers[1].v_hor_mps, units::kmh_to_mps(123.456));
  EXPECT_EQ(back.plan->maneuvers[1].heading_deg, 12.5);
  EXPECT_EQ(back.plan->maneuvers[1].note, "b");
}

// A roll given on some rows only (the track fit's wings level on the ground): the writer adds
// the column and leaves it empty where a row gives none; read back, a maneuver between two rows
// that give it is flown at their roll, the others coordinated (tan bank = V omega / g).
TEST(TableWriter, ARollOnSomeRowsOnlyIsWrittenAndReadBack) {
  FlightPlan plan;
  plan.maneuvers = {row(36, 0, 0, 0, "a"), row(36, 0, 90, 0.25, "taxi turn"), row(360, 0, 180, 1, "turn")};
  plan.maneuvers[0].roll_deg = 0.0;
  plan.maneuvers[1].roll_deg = 0.0;
  const std::string text = format_table_text(plan, {});
  EXPECT_NE(text.find("maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,roll_deg,note\n"
                      "0,36,0,0,0,0,a\n1,36,0,90,0.25,0,taxi turn\n2,360,0,180,1,,turn\n"),
            std::string::npos)
      << text;
  const TableReadResult back = read_table_text(text, "written.csv");
  ASSERT_TRUE(back.plan) << text;
  EXPECT_EQ(back.plan->maneuvers[1].roll_deg, std::optional<double>(0.0));
  EXPECT_FALSE(back.plan->maneuvers[2].roll_deg.has_value());
  const Trajectory t(*back.plan, default_aircraft_profile(), SimOptions{});
  EXPECT_EQ(t.state_at(7.5).roll_deg, 0.0);  // the taxi turn, 6 deg/s at 10 m/s: wings level
  // Half way through the last maneuver: 198 km/h (36 to 360), turning 1.5 deg/s.
  const double omega_rps = units::deg_to_rad(90.0 / 60.0), v_mps = units::kmh_to_mps(198);
  EXPECT_NEAR(t.state_at(15.0 + 30.0).roll_deg, units::rad_to_deg(std::atan(v_mps * omega_rps / 9.80665)), 1e-9);
  // Without a roll on any row, the table is as before.
  plan.maneuvers[0].roll_deg.reset();
  plan.maneuvers[1].roll_deg.reset();
  EXPECT_EQ(format_table_text(plan, {}).find("roll_deg"), std::string::npos);
}

TEST(TableWriter, RoundsToThreeDecimalsAsTheTextReadsBack) {
  EXPECT_EQ(round_to_3_decimals(123.4564), 123.456);
  EXPECT_EQ(round_to_3_decimals(-0.0004), 0.0);
  EXPECT_EQ(round_to_3_decimals(2.0005), 2.001);  // 2.0005 is just above: the text rounds up
}

// The same bits as the text "%.3f" writes, read back by strtod, for values near and far from a
// tie of thousandths, of either sign, small and large (and the sign of a zero).
TEST(TableWriter, RoundsToThreeDecimalsToTheTextsBits) {
  const auto by_text = [](double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.3f", v);
    return std::strtod(text, nullptr);
  };
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> values{0.0, -0.0, -0.0004, 0.0005, -0.0005, 2.0005, 0.0015, 1e6, 999999.9995, 1e300, -1e-300};
  for (int k = 0; k < 200000; ++k) {
    const double scale = std::pow(10.0, double(k % 12) - 3.0);
    values.push_back(unit(rng) * scale);
    values.push_back((std::round(unit(rng) * 1e6) + 0.5) / 1000.0);  // a tie, as near as a double is
    values.push_back(std::nextafter(values.back(), 1e9));
  }
  for (const double v : values) {
    const double a = round_to_3_decimals(v), b = by_text(v);
    EXPECT_EQ(std::signbit(a), std::signbit(b)) << v;
    ASSERT_EQ(a, b) << std::hexfloat << v;
  }
}

TEST(TableWriter, DurationsAreWrittenToFiveDecimalsOfAMinute) {
  FlightPlan plan;
  plan.maneuvers = {row(0, 0, 0, 0, "a"), row(100, 0, 0, 56.0 / 60.0, "b"), row(100, 0, 0, 1.5, "c")};
  const std::string text = format_table_text(plan, {});
  EXPECT_NE(text.find("1,100,0,0,0.93333,b\n"), std::string::npos) << text;  // not 0.9333333333333333
  EXPECT_NE(text.find("2,100,0,0,1.5,c\n"), std::string::npos) << text;      // a short duration stays as it is
}

TEST(TableWriter, RoundedDurationsDoNotAddUpAlongTheFlight) {
  // 3 000 rows of 20.0002 s (0.3333367 min): each rounded alone to 0.00001 min (0.6 ms) would
  // gain 0.2 ms a row, 0.6 s in all; rounded at their ends, every end is within 0.3 ms of the plan's.
  FlightPlan plan;
  plan.maneuvers.push_back(row(0, 0, 0, 0, "start"));
  for (int k = 0; k < 3000; ++k) plan.maneuvers.push_back(row(100, 0, 0, 20.0002 / 60.0, ""));
  const TableReadResult back = read_table_text(format_table_text(plan, {}), "written.csv");
  ASSERT_TRUE(back.plan);
  double planned_s = 0.0, read_s = 0.0, worst_s = 0.0;
  for (std::size_t k = 0; k < plan.maneuvers.size(); ++k) {
    planned_s += plan.maneuvers[k].duration_s;
    read_s += back.plan->maneuvers[k].duration_s;
    worst_s = std::max(worst_s, std::abs(read_s - planned_s));
  }
  EXPECT_LE(worst_s, 0.0003 + 1e-9);
  EXPECT_GT(worst_s, 0.0);  // rounded: the text is not the full double
}

TEST(TableWriter, AManeuverThatLastsKeepsAStepOfDuration) {
  FlightPlan plan;
  plan.maneuvers = {row(0, 0, 0, 0, "a"), row(100, 0, 0, 0.1 / 60000.0, "b"), row(100, 0, 0, 0, "c")};
  const std::vector<double> d = table_durations_min(plan);
  EXPECT_EQ(d, (std::vector<double>{0.0, 0.00001, 0.0}));  // 0.1 ms is a step (0.6 ms), 0 stays 0
  EXPECT_EQ(table_durations_min(plan, 7)[1], 0.0000017);
  EXPECT_EQ(table_durations_min(plan, kExactDurations)[1], 0.1 / 60000.0);
}

}  // namespace
}  // namespace gyropanel
