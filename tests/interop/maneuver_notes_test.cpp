// The notes an imported table's rows get on and near the ground: standing, taxi, the take-off
// roll, the climb away, the descent onto the field and the landing roll, on rows whose meaning is
// plain, and on the Cessna's take-off and the glider's landing as imported.
#include <gtest/gtest.h>

#include <string>

#include "gyropanel/interop/fit_notes.hpp"
#include "gyropanel/interop/track_import.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

// A row's end: at t_s, at height z_m above the field, v_kmh and heading_deg.
Knot row_end(double t_s, double z_m, double v_kmh, double heading_deg) {
  Knot k;
  k.t_s = t_s;
  k.position_m = Vec3{0.0, 0.0, z_m};
  k.values.v_hor_mps = units::kmh_to_mps(v_kmh);
  k.values.heading_deg = heading_deg;
  return k;
}

bool starts_with(const std::string& text, const std::string& start) { return text.rfind(start, 0) == 0; }

TEST(ManeuverNotes, StandingAndTaxiingAreOnTheGroundWhateverTheHeightsNoise) {
  EXPECT_EQ(maneuver_note(row_end(0, 1.0, 0, 90), row_end(60, 1.5, 0.5, 90)), "still on the ground");
  // 2 m up in 3 s (0.7 m/s) at 10 to 20 km/h is GPS noise, not a take-off.
  EXPECT_EQ(maneuver_note(row_end(0, 0.0, 10, 90), row_end(3, 2.0, 20, 95)), "taxi");
  EXPECT_EQ(maneuver_note(row_end(0, 2.0, 20, 90), row_end(30, 0.0, 15, 180)), "taxi, right turn 90°");
}

TEST(ManeuverNotes, TheTakeOffRollThenTheClimbAway) {
  // From standing to 120 km/h in 30 s on the runway (flight 1's first row reaches 100 km/h).
  EXPECT_EQ(maneuver_note(row_end(0, 0.0, 0, 270), row_end(30, 0.4, 120, 271)), "take-off roll, straight, speeding up");
  EXPECT_EQ(maneuver_note(row_end(0, 0.0, 0, -5), row_end(150, 0.1, 100, -5)), "take-off roll, straight, speeding up");
  EXPECT_EQ(maneuver_note(row_end(30, 0.4, 120, 271), row_end(40, 14.0, 130, 271)), "take-off, climb, straight");
  EXPECT_EQ(maneuver_note(row_end(40, 14.0, 130, 271), row_end(100, 200.0, 160, 300)),
            "climb, right turn 29°, speeding up");
}

TEST(ManeuverNotes, TheDescentOntoTheFieldThenTheLandingRoll) {
  EXPECT_EQ(maneuver_note(row_end(0, 14.0, 110, 30), row_end(12, 0.5, 100, 30)), "descent to the ground, straight");
  EXPECT_EQ(maneuver_note(row_end(12, 0.5, 100, 30), row_end(24, 0.0, 59, 31)), "landing roll, straight, slowing down");
  // The glider's row in its wind that was noted "take-off, climb": 59 to 4 km/h in 19 s,
  // its height 10 m up on the landing field (the fixes' noise).
  EXPECT_EQ(maneuver_note(row_end(24, 0.0, 59, 31), row_end(43, 10.5, 4.1, 60)),
            "landing roll, right turn 29°, slowing down");
  EXPECT_EQ(maneuver_note(row_end(43, 10.5, 4.1, 60), row_end(62, 12.0, 4.0, 60)), "taxi");
}

std::string bundled_track(const std::string& name) {
  return std::string(GYROPANEL_SOURCE_DIR) + "/tests/data/tracks/" + name;
}

// The Cessna taxis, stands, lines up and takes off: the taxi rows are taxi or standing, one row
// is the take-off roll (from taxiing speed to flying speed on the runway), the rows after climb.
TEST(ManeuverNotes, TheCessnasTaxiTakeOffRollAndClimb) {
  const TrackImport r = import_track(bundled_track("gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx"),
                                     TrackFormat::Gpx, {}, "c.gpx", "c.csv", "a test");
  ASSERT_TRUE(r.ok());
  const auto& rows = r.plan.maneuvers;
  std::size_t roll = 0;
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (starts_with(rows[k].note, "take-off roll")) {
      EXPECT_EQ(roll, 0u) << "a second take-off roll: row " << k;
      roll = k;
    }
  ASSERT_GT(roll, 0u);
  EXPECT_LT(units::mps_to_kmh(rows[roll - 1].v_hor_mps), 54.0);
  EXPECT_GT(units::mps_to_kmh(rows[roll].v_hor_mps), 100.0);
  for (std::size_t k = 1; k < roll; ++k)
    EXPECT_TRUE(starts_with(rows[k].note, "taxi") || rows[k].note == "still on the ground")
        << k << ": " << rows[k].note;
  for (std::size_t k = roll + 1; k < rows.size(); ++k)
    EXPECT_TRUE(starts_with(rows[k].note, "climb") || starts_with(rows[k].note, "take-off, climb"))
        << k << ": " << rows[k].note;
}

// The glider lands: after its last row at flying speed the next decelerates on the field (the
// landing roll) and the rest taxi or stand; none is a take-off, in calm air or in its wind.
void expect_landing_roll_then_the_ground(const FlightPlan& plan) {
  const auto& rows = plan.maneuvers;
  std::size_t last_fast = 0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (units::mps_to_kmh(rows[k].v_hor_mps) >= 54.0) last_fast = k;
  ASSERT_GT(last_fast, 0u);
  ASSERT_LT(last_fast + 1, rows.size());
  EXPECT_TRUE(starts_with(rows[last_fast + 1].note, "landing roll")) << rows[last_fast + 1].note;
  for (std::size_t k = last_fast + 2; k < rows.size(); ++k)
    EXPECT_TRUE(starts_with(rows[k].note, "taxi") || rows[k].note == "still on the ground")
        << k << ": " << rows[k].note;
  EXPECT_EQ(rows.back().note, "still on the ground");
}

TEST(ManeuverNotes, TheGlidersLandingRollInCalmAirAndInItsWind) {
  const std::string igc = bundled_track("igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc");
  const TrackImport calm = import_track(igc, TrackFormat::Igc, {}, "g.igc", "g.csv", "a test", {}, std::nullopt,
                                        ImportWindChoice{ImportWindChoice::Kind::None, {}});
  ASSERT_TRUE(calm.ok());
  expect_landing_roll_then_the_ground(calm.plan);
  const TrackImport windy = import_track(igc, TrackFormat::Igc, {}, "g.igc", "g.csv", "a test", {}, std::nullopt,
                                         ImportWindChoice{ImportWindChoice::Kind::Given, WindLayer{203, 12.3, {}}});
  ASSERT_TRUE(windy.ok());
  expect_landing_roll_then_the_ground(windy.plan);
}

}  // namespace
}  // namespace gyropanel::interop::fit
