// End-to-end: every command, its output contract and its exit status.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/run_process.hpp"

namespace gyropanel::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string flight(const std::string& name) { return quoted(flight_path(name)); }

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("gyropanel-cli-test-" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// Pulls a number that follows `"key": ` out of JSON text (enough for our flat objects).
double json_value(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  EXPECT_NE(at, std::string::npos) << key;
  if (at == std::string::npos) return NAN;
  return std::stod(json.substr(at + key.size() + 4));
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(CliSimulate, PrintsTheTable2Line) {
  const ProcessResult r = run_gyropanel("simulate " + flight("flight1.csv"));
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("euler, n_p = 10000 (70000 steps)"));
  EXPECT_THAT(r.out, HasSubstr("final position"));
  EXPECT_THAT(r.out, HasSubstr("path length"));
  EXPECT_THAT(r.out, HasSubstr("extents"));
  EXPECT_THAT(r.out, HasSubstr("max altitude"));
  EXPECT_THAT(r.out, HasSubstr("fuel used"));
}

TEST(CliSimulate, JsonHasTheContractFieldsAndMatchesTheClosedFormClosely) {
  const ProcessResult euler = run_gyropanel("simulate " + flight("flight2.csv") + " --json --steps 10000");
  const ProcessResult exact = run_gyropanel("simulate " + flight("flight2.csv") + " --json --integrator exact");
  ASSERT_EQ(euler.exit_status, 0) << euler.err;
  ASSERT_EQ(exact.exit_status, 0) << exact.err;
  EXPECT_THAT(euler.out, StartsWith("{"));
  EXPECT_THAT(euler.out, HasSubstr("\"integrator\": \"euler\""));
  EXPECT_THAT(exact.out, HasSubstr("\"integrator\": \"exact\""));
  EXPECT_EQ(json_value(euler.out, "steps"), 10000);
  EXPECT_EQ(json_value(euler.out, "duration_s"), 1884.0);
  // Euler at 10 000 steps is within a metre or so of the closed form on a 50 km flight.
  EXPECT_NEAR(json_value(euler.out, "x_m"), json_value(exact.out, "x_m"), 2.0);
  EXPECT_NEAR(json_value(euler.out, "y_m"), json_value(exact.out, "y_m"), 2.0);
  EXPECT_NEAR(json_value(euler.out, "z_m"), json_value(exact.out, "z_m"), 0.5);
  EXPECT_GT(json_value(euler.out, "path_length_m"), 60000);
}

TEST(CliSimulate, BadTableExitsOneWithLocatedErrorsAndNoOutput) {
  const std::string bad = write_temp("bad.csv",
                                     "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n"
                                     "0,0,0,0\n"
                                     "100,0,0,-2\n");
  const ProcessResult r = run_gyropanel("simulate " + quoted(bad));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr(bad + ":3:"));
  EXPECT_THAT(r.err, HasSubstr("error: duration_min must be > 0, got -2"));
}

TEST(CliSimulate, MissingFileExitsOne) {
  const ProcessResult r = run_gyropanel("simulate /nonexistent/flight.csv");
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/flight.csv"));
}

TEST(CliSimulate, UsageErrorsExitTwo) {
  EXPECT_EQ(run_gyropanel("simulate").exit_status, 2);
  EXPECT_EQ(run_gyropanel("simulate " + flight("flight1.csv") + " --integrator verlet").exit_status, 2);
  EXPECT_EQ(run_gyropanel("simulate " + flight("flight1.csv") + " --steps 0").exit_status, 2);
  EXPECT_EQ(run_gyropanel("simulate " + flight("flight1.csv") + " --steps ten").exit_status, 2);
  EXPECT_EQ(run_gyropanel("simulate " + flight("flight1.csv") + " --no-such-flag").exit_status, 2);
  EXPECT_EQ(run_gyropanel("frobnicate").exit_status, 2);
}

TEST(CliSimulate, MistypedCommandSuggestsTheRightOne) {
  const ProcessResult r = run_gyropanel("simulat " + flight("flight1.csv"));
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown command \"simulat\"; did you mean \"simulate\"?"));
}

TEST(CliSimulate, AircraftOptionPicksAnotherProfile) {
  const ProcessResult def = run_gyropanel("simulate " + flight("flight1.csv") + " --json");
  const ProcessResult other = run_gyropanel("simulate " + flight("flight1.csv") + " --json --aircraft " +
                                            quoted(source_path("assets/aircraft/fast-trainer.toml")));
  ASSERT_EQ(other.exit_status, 0) << other.err;
  EXPECT_NE(json_value(def.out, "fuel_used_kg"), json_value(other.out, "fuel_used_kg"));
  EXPECT_EQ(json_value(def.out, "x_m"), json_value(other.out, "x_m"));  // the path does not depend on it
  EXPECT_EQ(run_gyropanel("simulate " + flight("flight1.csv") + " --aircraft /nonexistent.toml").exit_status, 1);
}

TEST(CliHelp, EveryCommandHasHelp) {
  for (const char* cmd : {"", "simulate ", "converge ", "trace ", "check "}) {
    const ProcessResult r = run_gyropanel(std::string(cmd) + "--help");
    EXPECT_EQ(r.exit_status, 0) << cmd;
    EXPECT_THAT(r.out, HasSubstr("Usage")) << cmd;
  }
}

TEST(CliConverge, CsvHasOneRowPerStepCountAndFirstOrder) {
  const ProcessResult r = run_gyropanel("converge " + flight("flight1.csv") + " --steps 10,100,1000 --csv");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_THAT(lines[0], StartsWith("steps,x_m,y_m,z_m,path_length_m"));
  EXPECT_THAT(lines[1], StartsWith("10,"));
  EXPECT_THAT(lines[3], StartsWith("1000,"));
  const double order = std::stod(lines[3].substr(lines[3].rfind(',') + 1));
  EXPECT_NEAR(order, 1.0, 0.05);
}

TEST(CliConverge, LogSpacedRangeAndJson) {
  const ProcessResult r = run_gyropanel("converge " + flight("flight3.csv") + " --steps 10:1000:3 --json --integrator rk4");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\"steps\": 10,"));
  EXPECT_THAT(r.out, HasSubstr("\"steps\": 100,"));
  EXPECT_THAT(r.out, HasSubstr("\"steps\": 1000,"));
  EXPECT_THAT(r.out, HasSubstr("\"integrator\": \"rk4\""));
  EXPECT_THAT(r.out, HasSubstr("\"observed_order\": "));
}

TEST(CliConverge, BadStepListIsAUsageError) {
  const ProcessResult r = run_gyropanel("converge " + flight("flight1.csv") + " --steps 10,x");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_THAT(r.err, HasSubstr("expected a whole number, got \"x\""));
}

TEST(CliTrace, RowsAtEveryIntervalAndAtTheEnd) {
  const ProcessResult r = run_gyropanel("trace " + flight("flight1.csv") + " --every 60 --steps 1000");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto lines = lines_of(r.out);
  EXPECT_EQ(lines[0],
            "t_s,maneuver,x_m,y_m,z_m,v_hor_kmh,v_vert_kmh,heading_deg,compass_deg,pitch_deg,roll_deg,"
            "turn_rate_dps,slip_ball,rpm,airspeed_kt,vsi_fpm,altitude_ft,mach,oat_c,pressure_hpa,fuel_kg");
  // 2769 s: rows at 0, 60, ..., 2760 (47 rows) and one at the end.
  ASSERT_EQ(lines.size(), 1u + 47u + 1u);
  EXPECT_THAT(lines[1], StartsWith("0.000,0,"));
  EXPECT_THAT(lines[2], StartsWith("60.000,1,"));
  EXPECT_THAT(lines.back(), StartsWith("2769.000,7,"));
  // Columns per row match the header.
  for (const auto& line : lines) EXPECT_EQ(std::count(line.begin(), line.end(), ','), 20) << line;
}

TEST(CliTrace, CompassIsTheHeadingWrapped) {
  const ProcessResult r = run_gyropanel("trace " + flight("flight1.csv") + " --every 1000 --steps 100");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto lines = lines_of(r.out);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<double> v;
    std::istringstream row(lines[i]);
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
    const double heading = v[7], compass = v[8];
    EXPECT_GE(compass, 0.0);
    EXPECT_LT(compass, 360.0);
    EXPECT_NEAR(std::fmod(std::fmod(heading, 360.0) + 360.0, 360.0), compass, 1e-5);
  }
}

TEST(CliCheck, SummarisesValidFilesAndFailsOnABadOne) {
  const ProcessResult ok = run_gyropanel("check " + flight("flight1.csv") + " " + flight("flight2.csv"));
  EXPECT_EQ(ok.exit_status, 0) << ok.err;
  EXPECT_EQ(lines_of(ok.out).size(), 2u);
  EXPECT_THAT(ok.out, HasSubstr("flight1.csv: ok, 7 maneuvers"));
  const std::string bad = write_temp("check-bad.csv", "v_hor_kmh,v_vert_kmh,headng_deg,duration_min\n0,0,0,0\n1,0,0,1\n");
  const ProcessResult r = run_gyropanel("check " + flight("flight1.csv") + " " + quoted(bad));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_THAT(r.out, HasSubstr("flight1.csv: ok"));
  EXPECT_THAT(r.err, HasSubstr("did you mean \"heading_deg\"?"));
}

}  // namespace
}  // namespace gyropanel::test
