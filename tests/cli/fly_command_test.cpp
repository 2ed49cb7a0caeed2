// gyropanel fly as a user runs it: a table and a trace written, the same controls giving the
// same bytes, the start from a replay, and bad input (exit 1 or 2, FILE:LINE:COL, nothing
// written, an existing table left as it was).
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/run_process.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr const char* kControls =
    "t_s,aileron,elevator,throttle\n0,0,0,0.55\n20,1,0,0.6\n22,0,0,0.6\n82,-1,0,0.6\n84,0,0,0.55\n120,0,0,0.55\n";

TEST(FlyCommand, WritesTheTableAndTheTraceAndSaysRowsAndDeviation) {
  TempDir dir("fly");
  write_bytes(dir / "c.csv", kControls);
  const ProcessResult r = run_gyropanel("fly --controls " + quoted(dir / "c.csv") + " --out " + quoted(dir / "t.csv") +
                                        " --trace " + quoted(dir / "flown.csv"));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(" maneuvers written, 02:00.0 of flight"));
  EXPECT_THAT(r.out, HasSubstr("deviation from the 1201 flown samples"));
  EXPECT_THAT(r.out, HasSubstr("tolerance 5 m and 3 m"));
  const std::vector<std::string> trace = lines_of(read_bytes(dir / "flown.csv"));
  ASSERT_EQ(trace.size(), 1202u);
  EXPECT_EQ(trace[0], "t_s,x_m,y_m,z_m,tas_kt,heading_deg,bank_deg,pitch_deg,vs_fpm,throttle");
  EXPECT_THAT(trace[1], ::testing::StartsWith("0.00,0.00,0.00,1000.00,107.99,0.00,0.00,"));  // 200 km/h
  EXPECT_THAT(trace[221], ::testing::StartsWith("22.00,"));
  EXPECT_THAT(trace[221], HasSubstr(",30.00,"));  // 2 s of full aileron at 15 deg/s
  const ProcessResult check = run_gyropanel("check " + quoted(dir / "t.csv"));
  EXPECT_EQ(check.exit_status, 0) << check.all();
  // Flown without a date, the table has none (the fit's own is 2000-01-01, which would put the
  // magnetic field a quarter of a century before its model).
  EXPECT_THAT(read_bytes(dir / "t.csv"), ::testing::Not(HasSubstr("start_time_utc")));
}

TEST(FlyCommand, TheSameControlsGiveTheSameBytes) {
  TempDir dir("fly-same");
  write_bytes(dir / "c.csv", kControls);
  for (const char* n : {"1", "2"})
    ASSERT_EQ(run_gyropanel("fly --controls " + quoted(dir / "c.csv") + " --out " +
                            quoted(dir / ("t" + std::string(n))) + " --trace " + quoted(dir / ("f" + std::string(n))))
                  .exit_status,
              0);
  EXPECT_EQ(read_bytes(dir / "t1"), read_bytes(dir / "t2"));
  EXPECT_EQ(read_bytes(dir / "f1"), read_bytes(dir / "f2"));
}

TEST(FlyCommand, StartsFromAReplaysMomentWithItsSettings) {
  TempDir dir("fly-from");
  write_bytes(dir / "c.csv", "t_s,aileron,elevator,throttle\n0,0,0,0.6\n30,0,0,0.6\n");
  const ProcessResult r = run_gyropanel("fly --controls " + quoted(dir / "c.csv") + " --out " + quoted(dir / "t.csv") +
                                        " --from " + quoted(flight_path("flight1.csv")) + " --at 6:00");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string table = read_bytes(dir / "t.csv");
  EXPECT_THAT(table, ::testing::Not(HasSubstr("start_time_utc")));  // flight 1 has no date: none is made up
  EXPECT_THAT(table, HasSubstr("#! origin_lat_deg = "));            // where the replay was at 6:00
  const ProcessResult beyond =
      run_gyropanel("fly --controls " + quoted(dir / "c.csv") + " --out " + quoted(dir / "u.csv") + " --from " +
                    quoted(flight_path("flight1.csv")) + " --at 999:00");
  EXPECT_EQ(beyond.exit_status, 2);
  EXPECT_FALSE(fs::exists(dir / "u.csv"));
}

TEST(FlyCommand, ABadControlFileIsAnErrorAtItsLineAndNothingIsWritten) {
  TempDir dir("fly-bad");
  write_bytes(dir / "c.csv", "t_s,aileron,elevator,throttle\n0,0,0,0.5\n5,1.5,0,0.5\n");
  write_bytes(dir / "t.csv", "mine\n");
  const ProcessResult r = run_gyropanel("fly --controls " + quoted(dir / "c.csv") + " --out " + quoted(dir / "t.csv") +
                                        " --trace " + quoted(dir / "f.csv"));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_THAT(r.err, HasSubstr("c.csv:3:3: error: aileron must be in -1 .. 1, got 1.5"));
  EXPECT_EQ(read_bytes(dir / "t.csv"), "mine\n");
  EXPECT_FALSE(fs::exists(dir / "f.csv"));
}

TEST(FlyCommand, NeverWritesOverItsInputsAndRefusesBadOptions) {
  TempDir dir("fly-usage");
  write_bytes(dir / "c.csv", kControls);
  const std::string controls = " --controls " + quoted(dir / "c.csv");
  EXPECT_EQ(run_gyropanel("fly" + controls + " --out " + quoted(dir / "c.csv")).exit_status, 2);
  EXPECT_EQ(read_bytes(dir / "c.csv"), kControls);
  EXPECT_EQ(run_gyropanel("fly" + controls + " --out " + quoted(dir / "t.csv") + " --tolerance 0").exit_status, 2);
  EXPECT_EQ(run_gyropanel("fly" + controls + " --out " + quoted(dir / "t.csv") + " --at 10").exit_status, 2);
  EXPECT_FALSE(fs::exists(dir / "t.csv"));
}

}  // namespace
}  // namespace gyropanel::test
