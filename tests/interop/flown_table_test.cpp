// A flown path recorded as a maneuver table: replayed with the exact scheme, the table stays
// within 5 m / 3 m of the flown path at every 0.1 s sample, with no more rows than the pilot's
// control changes plus one per turn entry and exit; the flight's settings are kept.
#include "gyropanel/interop/flown_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "support/test_constants.hpp"

namespace gyropanel::interop {
namespace {

using test::kPi;
constexpr double kHeightM = 1000.0;

// The throttle that holds v at load factor n on a path climbing at gamma.
double throttle_for(const PointMassAircraft& a, double v, double n, double gamma_rad = 0.0) {
  const double rho = isa_at(kHeightM).density_kgm3;
  const double weight_n = a.mass_kg * isa::kG0_mps2 * std::sin(gamma_rad);
  return point_mass_throttle_for_thrust(a, point_mass_drag_n(a, v, rho, n) + weight_n, v, rho);
}

struct Flown {
  FlownPath path;
  ControlSchedule schedule;
  int turn_entries_and_exits = 0;
};

// Level, a 30 degree right turn of a minute, level again, then a 3 degree climb, each at a
// steady speed (the throttle set for it).
Flown flight(bool with_climb) {
  const PointMassAircraft a = point_mass_aircraft(default_aircraft_profile());
  const PointMassState start = point_mass_trim(a, Vec3{0, 0, kHeightM}, 55.0, 0.0, 0.0);
  const double level = start.throttle, turn = throttle_for(a, 55.0, 1.0 / std::cos(30.0 * kPi / 180.0));
  const double climb = throttle_for(a, 55.0, 1.0, 3.0 * kPi / 180.0);
  Flown f;
  f.schedule.rows = {{0.0, {0, 0, level}, 2},   {20.0, {1, 0, turn}, 3},  {22.0, {0, 0, turn}, 4},
                     {82.0, {-1, 0, turn}, 5},  {84.0, {0, 0, level}, 6}, {124.0, {0, -0.3, climb}, 7},
                     {125.0, {0, 0, climb}, 8}, {185.0, {0, 0, climb}, 9}};
  if (!with_climb) f.schedule.rows.resize(6);  // ends at 124 s, level
  f.turn_entries_and_exits = 2;
  f.path = fly_schedule(a, start, f.schedule, 0.0);
  return f;
}

int control_changes(const ControlSchedule& s) { return int(s.rows.size()) - 2; }  // the first sets, the last ends

// Replayed independently of the fit's own measure: the exact scheme's trajectory, at every
// 0.1 s sample of the flown path.
void expect_replay_within_tolerance(const FlownTable& t, const FlownPath& path) {
  const Trajectory replay(t.plan, default_aircraft_profile(), SimOptions{10000, Integrator::Exact});
  const Vec3 start = path.samples.front().position_m;
  for (const PointMassState& s : path.samples) {
    const Vec3 at = replay.state_at(s.t_s).position;
    ASSERT_LE(std::hypot(at.x - (s.position_m.x - start.x), at.y - (s.position_m.y - start.y)), 5.0 + 1e-6) << s.t_s;
    ASSERT_LE(std::abs(at.z - (s.position_m.z - start.z)), 3.0 + 1e-6) << s.t_s;
  }
}

// The row count: at most one row per control change plus one per turn entry and exit
// (6; the fit's search gives 5 when this was written, the walks of the fit before it 11).
TEST(FlownTable, ASteadyTurnIsOneRowWithOneForItsEntryAndOneForItsExit) {
  const Flown f = flight(false);
  const FlownTable t = record_flown_table(f.path, {}, 0.0, kFlownTolerance, "flown.csv", "Flown.");
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.deviation.fixes_outside, 0);
  EXPECT_LE(t.plan.maneuver_count(), control_changes(f.schedule) + f.turn_entries_and_exits) << t.table_text;
  expect_replay_within_tolerance(t, f.path);
}

// With the climb (its pull-up and the steady climb) the fit takes 7 rows, within the issue's
// count of 8 (docs/flying.md).
TEST(FlownTable, TheTableReplaysTheFlownPathWithinFiveAndThreeMetresAndKeepsTheSettings) {
  const Flown f = flight(true);
  FlightSettings settings;
  settings.environment.qnh_hpa = 1002.0;
  settings.environment.failures = {Failure{FailureKind::Vacuum, 100.0}};
  settings.start_time_unix_ms = 1782864000000;  // 2026-07-01T00:00:00Z
  const FlownTable t = record_flown_table(f.path, settings, 30.0, kFlownTolerance, "flown.csv", "Flown.");
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.deviation.fixes_outside, 0);
  expect_replay_within_tolerance(t, f.path);
  EXPECT_EQ(t.plan.settings.environment.qnh_hpa, 1002.0);
  EXPECT_EQ(t.plan.settings.environment.field_elevation_m, kHeightM);  // the table starts at height 0
  ASSERT_EQ(t.plan.settings.environment.failures.size(), 1u);
  EXPECT_EQ(t.plan.settings.environment.failures[0].from_s, 70.0);       // moved with the start
  EXPECT_EQ(t.plan.settings.start_time_unix_ms, 1782864000000 + 30000);  // moved with the start too
  EXPECT_EQ(t.plan.maneuvers[0].note, "start of the flight");
}

TEST(FlownTable, TheTurnAloneReplaysWithinFiveAndThreeMetres) {
  const Flown f = flight(false);
  const FlownTable t = record_flown_table(f.path, {}, 0.0, kFlownTolerance, "flown.csv", "Flown.");
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.deviation.fixes_outside, 0);
  expect_replay_within_tolerance(t, f.path);
}

TEST(FlownTable, TheSamePathGivesTheSameBytes) {
  const Flown f = flight(true);
  const FlownTable one = record_flown_table(f.path, {}, 0.0, kFlownTolerance, "a.csv", "Flown.");
  const FlownTable two = record_flown_table(f.path, {}, 0.0, kFlownTolerance, "a.csv", "Flown.");
  EXPECT_EQ(one.table_text, two.table_text);
}

// A flight flown from its origin keeps the origin as its table wrote it, not the local frame's
// round trip (51.49999999999999 for 51.5).
TEST(FlownTable, AFlightFromItsOriginKeepsTheOriginAsWritten) {
  const Flown f = flight(false);
  FlightSettings settings;
  settings.environment.origin_lat_deg = 51.5;
  settings.environment.origin_lon_deg = -1.3;
  const FlownTable t = record_flown_table(f.path, settings, 0.0, kFlownTolerance, "flown.csv", "Flown.");
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(t.plan.settings.environment.origin_lat_deg, 51.5);
  EXPECT_EQ(t.plan.settings.environment.origin_lon_deg, -1.3);
  EXPECT_NE(t.table_text.find("#! origin_lat_deg = 51.5\n"), std::string::npos) << t.table_text;
}

}  // namespace
}  // namespace gyropanel::interop
