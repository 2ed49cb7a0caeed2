// The table writer against literal text, and its text read back by the table reader.
#include "gyropanel/model/table_writer.hpp"

#include <gtest/gtest.h>

#include "gyropanel/model/table_reader.hpp"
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

TEST(TableWriter, RoundsToThreeDecimalsAsTheTextReadsBack) {
  EXPECT_EQ(round_to_3_decimals(123.4564), 123.456);
  EXPECT_EQ(round_to_3_decimals(-0.0004), 0.0);
  EXPECT_EQ(round_to_3_decimals(2.0005), 2.001);  // 2.0005 is just above: the text rounds up
}

}  // namespace
}  // namespace gyropanel
