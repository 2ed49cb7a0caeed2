// End-to-end: every command, its output contract and its exit status.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/run_process.hpp"
#include "support/test_support.hpp"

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
  const ProcessResult r =
      run_gyropanel("converge " + flight("flight3.csv") + " --steps 10:1000:3 --json --integrator rk4");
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
  // Today's columns, then the instruments' in the contract's order, then the ground's and the wind's.
  EXPECT_EQ(lines[0],
            "t_s,maneuver,x_m,y_m,z_m,v_hor_kmh,v_vert_kmh,heading_deg,compass_deg,pitch_deg,roll_deg,"
            "turn_rate_dps,slip_ball,rpm,airspeed_kt,vsi_fpm,altitude_ft,mach,oat_c,pressure_hpa,fuel_kg,"
            "ias_kt,tas_kt,altimeter_ft,kollsman_hpa,vsi_ind_fpm,compass_ind_deg,heading_ind_deg,ai_pitch_deg,"
            "ai_roll_deg,turn_ind_dps,ball_ind,oat_ind_c,rpm_ind,fuel_flow_kgph,fuel_ind_kg,failures,"
            "gs_kt,track_deg,drift_deg,wind_from_deg,wind_kt,gust_u_mps,gust_v_mps,gust_w_mps");
  // 2769 s: rows at 0, 60, ..., 2760 (47 rows) and one at the end.
  ASSERT_EQ(lines.size(), 1u + 47u + 1u);
  EXPECT_THAT(lines[1], StartsWith("0.000,0,"));
  EXPECT_THAT(lines[2], StartsWith("60.000,1,"));
  EXPECT_THAT(lines.back(), StartsWith("2769.000,7,"));
  // Columns per row match the header.
  for (const auto& line : lines) EXPECT_EQ(std::count(line.begin(), line.end(), ','), 44) << line;
}

std::vector<std::vector<std::string>> cells_of(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : lines_of(csv)) {
    std::vector<std::string> row;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) row.push_back(cell);
    if (!line.empty() && line.back() == ',') row.push_back("");  // an empty last cell
    rows.push_back(row);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return std::size_t(it - header.begin());
}

TEST(CliTrace, IdealInstrumentsEqualTheirCounterpartsCellForCell) {
  for (const char* name : {"flight1.csv", "flight2.csv", "flight3.csv", "standard-rate-360.csv"}) {
    const ProcessResult r = run_gyropanel("trace " + flight(name) + " --every 7 --steps 500 --instruments ideal");
    ASSERT_EQ(r.exit_status, 0) << r.err;
    const auto rows = cells_of(r.out);
    const auto& h = rows[0];
    for (const auto& [ind, today] : std::vector<std::pair<std::string, std::string>>{{"ias_kt", "airspeed_kt"},
                                                                                     {"altimeter_ft", "altitude_ft"},
                                                                                     {"vsi_ind_fpm", "vsi_fpm"},
                                                                                     {"compass_ind_deg", "compass_deg"},
                                                                                     {"ai_roll_deg", "roll_deg"},
                                                                                     {"ai_pitch_deg", "pitch_deg"},
                                                                                     {"turn_ind_dps", "turn_rate_dps"},
                                                                                     {"ball_ind", "slip_ball"},
                                                                                     {"rpm_ind", "rpm"}}) {
      const std::size_t a = column(h, ind), b = column(h, today);
      for (std::size_t i = 1; i < rows.size(); ++i)
        ASSERT_EQ(rows[i][a], rows[i][b]) << name << " " << ind << " row " << i;
    }
  }
}

// The default (real) instruments leave today's columns exactly as they were.
TEST(CliTrace, RealInstrumentsLeaveTodaysColumnsAlone) {
  const ProcessResult ideal = run_gyropanel("trace " + flight("flight2.csv") + " --every 30 --instruments ideal");
  const ProcessResult real = run_gyropanel("trace " + flight("flight2.csv") + " --every 30");
  ASSERT_EQ(ideal.exit_status, 0) << ideal.err;
  ASSERT_EQ(real.exit_status, 0) << real.err;
  const auto a = cells_of(ideal.out), b = cells_of(real.out);
  ASSERT_EQ(a.size(), b.size());
  bool some_reading_differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t c = 0; c < 21; ++c) ASSERT_EQ(a[i][c], b[i][c]) << "row " << i << " column " << c;
    some_reading_differs |= a[i][21] != b[i][21];  // IAS is not TAS in a climb
  }
  EXPECT_TRUE(some_reading_differs);
}

// Instrument dynamics run at a fixed step of their own: a row for time t reads the same
// whatever the interval of the rows before it.
TEST(CliTrace, ReadingsDoNotDependOnTheInterval) {
  std::map<std::string, std::vector<std::string>> by_time[2];
  int k = 0;
  for (const char* every : {"--every 3", "--every 45"}) {
    const ProcessResult r = run_gyropanel("trace " + flight("flight3.csv") + " " + every + " --steps 800");
    ASSERT_EQ(r.exit_status, 0) << r.err;
    for (const auto& row : cells_of(r.out)) by_time[k][row[0]] = row;
    ++k;
  }
  int shared = 0;
  for (const auto& [t, row] : by_time[1]) {
    if (!by_time[0].count(t)) continue;
    EXPECT_EQ(by_time[0][t], row) << "t = " << t;
    ++shared;
  }
  EXPECT_GT(shared, 10);
}

TEST(CliTrace, AFailureIsListedFromItsTimeOn) {
  const ProcessResult r =
      run_gyropanel("trace " + flight("flight1.csv") + " --every 30 --fail vacuum@600 --fail pitot@900");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto rows = cells_of(r.out);
  const std::size_t t = 0, f = column(rows[0], "failures");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double t_s = std::stod(rows[i][t]);
    const std::string want = t_s < 600 ? "" : t_s < 900 ? "vacuum" : "vacuum;pitot";
    EXPECT_EQ(rows[i][f], want) << "t = " << t_s;
  }
}

TEST(CliTrace, BadEnvironmentOptionsAreUsageErrors) {
  for (const std::string& bad :
       std::vector<std::string>{"--origin 95,0,0", "--origin 47,11", "--origin a,b,c", "--fail smoke@10",
                                "--fail vacuum@-5", "--qnh 2000", "--instruments fancy"}) {
    const ProcessResult r = run_gyropanel("trace " + flight("flight1.csv") + " " + bad);
    EXPECT_EQ(r.exit_status, 2) << bad;
    EXPECT_FALSE(r.err.empty()) << bad;
    EXPECT_TRUE(r.out.empty()) << bad;
  }
}

TEST(CliTrace, CompassIsTheHeadingWrapped) {
  const ProcessResult r = run_gyropanel("trace " + flight("flight1.csv") + " --every 1000 --steps 100");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto lines = lines_of(r.out);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<double> v;
    std::istringstream row(lines[i]);
    for (std::string cell; v.size() < 9 && std::getline(row, cell, ',');) v.push_back(std::stod(cell));
    const double heading = v[7], compass = v[8];
    EXPECT_GE(compass, 0.0);
    EXPECT_LT(compass, 360.0);
    EXPECT_NEAR(std::fmod(std::fmod(heading, 360.0) + 360.0, 360.0), compass, 1e-5);
  }
}

// Flight 1's table says heading -5 (not wrapped); the trace writes the true heading in [0, 360).
TEST(CliTrace, TheHeadingColumnIsInZeroTo360) {
  const ProcessResult r = run_gyropanel("trace " + flight("flight1.csv") + " --every 60 --steps 100");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto rows = cells_of(r.out);
  const std::size_t h = column(rows[0], "heading_deg");
  EXPECT_EQ(rows[1][h], "355.000000");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_GE(std::stod(rows[i][h]), 0.0) << i;
    EXPECT_LT(std::stod(rows[i][h]), 360.0) << i;
  }
}

TEST(CliCheck, SummarisesValidFilesAndFailsOnABadOne) {
  const ProcessResult ok = run_gyropanel("check " + flight("flight1.csv") + " " + flight("flight2.csv"));
  EXPECT_EQ(ok.exit_status, 0) << ok.err;
  EXPECT_EQ(lines_of(ok.out).size(), 2u);
  EXPECT_THAT(ok.out, HasSubstr("flight1.csv: ok, 7 maneuvers"));
  const std::string bad =
      write_temp("check-bad.csv", "v_hor_kmh,v_vert_kmh,headng_deg,duration_min\n0,0,0,0\n1,0,0,1\n");
  const ProcessResult r = run_gyropanel("check " + flight("flight1.csv") + " " + quoted(bad));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_THAT(r.out, HasSubstr("flight1.csv: ok"));
  EXPECT_THAT(r.err, HasSubstr("did you mean \"heading_deg\"?"));
}

}  // namespace
}  // namespace gyropanel::test
