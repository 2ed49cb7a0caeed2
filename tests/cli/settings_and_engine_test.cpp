// The flight's settings from its file under every command that reads instruments, options
// over them, and the real engine running the tanks dry in simulate and check.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/run_process.hpp"

namespace gyropanel::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string write_settings_test_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("gyropanel-settings-test-" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// A long cruise that empties the default aircraft's 150 kg (about 27 kg/h at 220 km/h).
constexpr const char* kLongCruise =
    "v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n"
    "0,0,0,0,\n"
    "200,0,0,10,take-off and accelerate\n"
    "220,0,0,5,\n"
    "220,0,0,900,cruise until dry\n";

std::string cell(const std::string& csv_row, int column) {
  std::stringstream in(csv_row);
  std::string c;
  for (int i = 0; i <= column && std::getline(in, c, ',');) ++i;
  return c;
}

int column_of(const std::string& header, const std::string& name) {
  std::stringstream in(header);
  std::string c;
  for (int i = 0; std::getline(in, c, ','); ++i)
    if (c == name) return i;
  return -1;
}

// The named column of trace's row at t (the rows are every 60 s).
std::string trace_value(const std::string& out, const std::string& name, int row) {
  std::stringstream in(out);
  std::string header, line;
  std::getline(in, header);
  for (int i = 0; i <= row; ++i) std::getline(in, line);
  return cell(line, column_of(header, name));
}

TEST(CliSettings, TraceFliesTheDayWrittenInTheFile) {
  const std::string flight1 = test::read_bytes(test::flight_path("flight1.csv"));
  const std::string cold = write_settings_test_file("cold.csv", "#! isa_dev_c = -20\n#! qnh_hpa = 1000\n" + flight1);
  const ProcessResult in_file = run_gyropanel("trace " + quoted(cold) + " --every 60");
  const ProcessResult by_options =
      run_gyropanel("trace " + quoted(test::flight_path("flight1.csv")) + " --every 60 --isa-dev -20 --qnh 1000");
  const ProcessResult standard = run_gyropanel("trace " + quoted(test::flight_path("flight1.csv")) + " --every 60");
  ASSERT_EQ(in_file.exit_status, 0) << in_file.err;
  ASSERT_EQ(by_options.exit_status, 0) << by_options.err;
  EXPECT_EQ(in_file.out, by_options.out);
  EXPECT_NE(in_file.out, standard.out);
  // 20 degrees colder at the start: the probe reads -5 C on the ground.
  EXPECT_EQ(trace_value(in_file.out, "oat_ind_c", 0), "-5.0000");
}

TEST(CliSettings, AnOptionOverridesTheFilesSetting) {
  const std::string flight1 = test::read_bytes(test::flight_path("flight1.csv"));
  const std::string cold = write_settings_test_file("cold2.csv", "#! isa_dev_c = -20\n#! fail = vacuum@0\n" + flight1);
  const ProcessResult r = run_gyropanel("trace " + quoted(cold) + " --every 60 --isa-dev 0 --fail pitot@120");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(trace_value(r.out, "oat_ind_c", 0), "15.0000");
  EXPECT_EQ(trace_value(r.out, "failures", 0), "vacuum");        // the file's, from 0 s
  EXPECT_EQ(trace_value(r.out, "failures", 2), "vacuum;pitot");  // and the option's, from 120 s
}

TEST(CliSettings, CheckReportsABadSettingAtItsLineAndColumn) {
  const std::string bad = write_settings_test_file("bad.csv", "#! qnh_hpa = 700\n" + std::string(kLongCruise));
  const ProcessResult r = run_gyropanel("check " + quoted(bad));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_THAT(r.err, HasSubstr(bad + ":1:14: error: QNH 700 hPa is outside 850 .. 1100 hPa"));
  const ProcessResult s = run_gyropanel("simulate " + quoted(bad));
  EXPECT_EQ(s.exit_status, 1);
  EXPECT_EQ(s.out, "");
}

// The first maneuver starts at rest on the field and speeds up there: a take-off roll, flown at
// full throttle for its 10 minutes.
TEST(CliEngine, SimulateSaysWhenTheFuelIsExhausted) {
  const std::string path = write_settings_test_file("long.csv", kLongCruise);
  const ProcessResult r = run_gyropanel("simulate " + quoted(path));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(
      r.out, testing::ContainsRegex("real engine +fuel exhausted at 5:[0-9][0-9]:[0-9][0-9] \\(19[0-9]{3}\\.[0-9] s\\) "
                                    "in maneuver 3; the engine stopped"));
  const ProcessResult json = run_gyropanel("simulate " + quoted(path) + " --json");
  EXPECT_THAT(json.out, testing::ContainsRegex("\"fuel_exhausted_s\": 19[0-9]{3}"));
  // The seed's ideal model has no engine to stop.
  const ProcessResult ideal = run_gyropanel("simulate " + quoted(path) + " --instruments ideal");
  EXPECT_THAT(ideal.out, Not(HasSubstr("exhausted")));
  EXPECT_THAT(ideal.out, Not(HasSubstr("real engine")));
}

TEST(CliEngine, SimulateOfAShortFlightSaysWhatIsLeft) {
  const ProcessResult r = run_gyropanel("simulate " + quoted(test::flight_path("flight1.csv")) + " --json");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\"fuel_exhausted_s\": null"));
}

TEST(CliEngine, TheTraceAgreesWithSimulatesTime) {
  const std::string path = write_settings_test_file("long2.csv", kLongCruise);
  const ProcessResult sim = run_gyropanel("simulate " + quoted(path) + " --json");
  const auto at = sim.out.find("\"fuel_exhausted_s\": ");
  ASSERT_NE(at, std::string::npos);
  const double t_dry = std::stod(sim.out.substr(at + 20));
  const ProcessResult trace = run_gyropanel("trace " + quoted(path) + " --every 60");
  std::stringstream in(trace.out);
  std::string header, line;
  std::getline(in, header);
  const int t_col = column_of(header, "t_s"), rpm_col = column_of(header, "rpm_ind"),
            flow_col = column_of(header, "fuel_flow_kgph");
  int checked = 0;
  while (std::getline(in, line)) {
    const double t = std::stod(cell(line, t_col));
    if (t < t_dry - 60 || t > t_dry + 120) continue;
    const double flow = std::stod(cell(line, flow_col));
    if (t < t_dry) {
      EXPECT_GT(flow, 10.0) << t;
    }
    if (t > t_dry + 60) {
      EXPECT_EQ(flow, 0.0) << t;
      EXPECT_LT(std::stod(cell(line, rpm_col)), 1500.0) << t;  // windmilling
    }
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(CliEngine, CheckWarnsAndStillSucceeds) {
  const std::string path = write_settings_test_file("long3.csv", kLongCruise);
  const ProcessResult r = run_gyropanel("check " + quoted(path));
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.err,
              testing::ContainsRegex(":5: warning: the fuel is exhausted at 5:[0-9:]+ \\([0-9.]+ s\\), in maneuver 3"));
  EXPECT_THAT(r.out, HasSubstr("1 warning(s)"));
  const ProcessResult ok = run_gyropanel("check " + quoted(test::flight_path("flight1.csv")));
  EXPECT_THAT(ok.err, Not(HasSubstr("exhausted")));
}

}  // namespace
}  // namespace gyropanel::test

namespace gyropanel::test {
namespace {

// 50 hours of cruise: longer than the real instruments are run for.
constexpr const char* kVeryLong =
    "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n"
    "0,0,0,0\n"
    "200,0,0,10\n"
    "200,0,0,2990\n";

TEST(CliEngine, AFlightLongerThanTheRealInstrumentsRunIsSaidAndNotHung) {
  const auto path = std::filesystem::temp_directory_path() / "gyropanel-settings-test-verylong.csv";
  std::ofstream(path, std::ios::binary) << kVeryLong;
  const ProcessResult sim = run_gyropanel("simulate " + quoted(path.string()));
  EXPECT_EQ(sim.exit_status, 0) << sim.err;
  EXPECT_THAT(sim.out, HasSubstr("real engine      not run: the flight is longer than the 48 hours"));
  const ProcessResult json = run_gyropanel("simulate " + quoted(path.string()) + " --json");
  EXPECT_THAT(json.out, HasSubstr("\"real_engine\": null"));
  const ProcessResult check = run_gyropanel("check " + quoted(path.string()));
  EXPECT_EQ(check.exit_status, 0);
  EXPECT_THAT(check.err, HasSubstr("warning: the fuel is not checked"));
  const ProcessResult trace = run_gyropanel("trace " + quoted(path.string()) + " --every 36000");
  EXPECT_EQ(trace.exit_status, 0);
  EXPECT_THAT(trace.err, HasSubstr("the instrument columns are the ideal ones"));
}

// ---- the aircraft by name, and the glider without an engine ----

TEST(CliAircraft, SimulateOfTheGliderPrintsNoFuelLine) {
  const std::string flight1 = quoted(test::flight_path("flight1.csv"));
  const ProcessResult r = run_gyropanel("simulate " + flight1 + " --aircraft glider");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.out, Not(HasSubstr("fuel used")));
  EXPECT_THAT(r.out, Not(HasSubstr("real engine")));
  EXPECT_THAT(r.out, HasSubstr("engine           none (no fuel, RPM 0)\n"));
  const ProcessResult json = run_gyropanel("simulate " + flight1 + " --aircraft glider --json");
  ASSERT_EQ(json.exit_status, 0) << json.err;
  EXPECT_THAT(json.out, HasSubstr("\"engine\": \"none\""));
  EXPECT_THAT(json.out, Not(HasSubstr("fuel")));
  // The trainer's lines are there without the option.
  const ProcessResult trainer = run_gyropanel("simulate " + flight1);
  EXPECT_THAT(trainer.out, HasSubstr("fuel used"));
  EXPECT_EQ(trainer.out, run_gyropanel("simulate " + flight1 + " --aircraft trainer").out);
}

TEST(CliAircraft, TraceOfTheGliderWritesNoRpmAndNoFuelFlow) {
  for (const char* model : {"real", "ideal"}) {
    const ProcessResult r = run_gyropanel("trace " + quoted(test::flight_path("flight2.csv")) +
                                          " --every 60 --aircraft glider --instruments " + model);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    for (int row = 0; row < 5; ++row) {
      EXPECT_EQ(trace_value(r.out, "rpm", row), "0.000") << model << " row " << row;
      if (std::string(model) == "ideal") continue;  // the ideal trace has no indicated columns
      EXPECT_EQ(trace_value(r.out, "rpm_ind", row), "0.000") << row;
      EXPECT_EQ(trace_value(r.out, "fuel_flow_kgph", row), "0.0000") << row;
    }
  }
  const ProcessResult trainer = run_gyropanel("trace " + quoted(test::flight_path("flight2.csv")) + " --every 60");
  EXPECT_NE(trace_value(trainer.out, "rpm_ind", 3), "0.000");  // the probe could fail
}

TEST(CliAircraft, CheckGivesTheGliderNoFuelWarning) {
  const std::string path = write_settings_test_file("long-glide.csv", kLongCruise);
  const ProcessResult trainer = run_gyropanel("check " + quoted(path));
  EXPECT_THAT(trainer.err, HasSubstr("the fuel is exhausted"));
  const ProcessResult glider = run_gyropanel("check " + quoted(path) + " --aircraft glider");
  EXPECT_EQ(glider.exit_status, 0) << glider.err;
  EXPECT_THAT(glider.err, Not(HasSubstr("fuel")));
  EXPECT_THAT(glider.out, HasSubstr("glider: ok, aircraft \"Standard-class glider (15 m)\", no engine\n"));
  EXPECT_THAT(glider.out, HasSubstr(path + ": ok, 3 maneuvers"));
  // The table's own setting does the same.
  const std::string in_file =
      write_settings_test_file("long-glide-setting.csv", "#! aircraft = glider\n" + std::string(kLongCruise));
  const ProcessResult setting = run_gyropanel("check " + quoted(in_file));
  EXPECT_EQ(setting.exit_status, 0) << setting.err;
  EXPECT_THAT(setting.err, Not(HasSubstr("fuel")));
}

TEST(CliAircraft, TheOptionWinsOverTheTablesSetting) {
  const std::string flight1 = test::read_bytes(test::flight_path("flight1.csv"));
  const std::string glider = write_settings_test_file("glider1.csv", "#! aircraft = glider\n" + flight1);
  EXPECT_THAT(run_gyropanel("simulate " + quoted(glider)).out, HasSubstr("engine           none"));
  const ProcessResult trainer = run_gyropanel("simulate " + quoted(glider) + " --aircraft trainer");
  EXPECT_THAT(trainer.out, HasSubstr("fuel used"));
}

TEST(CliAircraft, AnUnknownNameIsAUsageErrorThatListsTheNames) {
  const ProcessResult r = run_gyropanel("simulate " + quoted(test::flight_path("flight1.csv")) + " --aircraft gldier");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("unknown aircraft 'gldier' (the bundled ones are trainer, glider, fast-trainer"));
  EXPECT_THAT(r.err, HasSubstr("did you mean glider?"));
  EXPECT_EQ(run_gyropanel("check " + quoted(test::flight_path("flight1.csv")) + " --aircraft gldier").exit_status, 2);
  // A file is still a file.
  const ProcessResult file = run_gyropanel("simulate " + quoted(test::flight_path("flight1.csv")) + " --aircraft " +
                                           quoted(test::source_path("assets/aircraft/fast-trainer.toml")));
  EXPECT_EQ(file.exit_status, 0) << file.err;
  EXPECT_THAT(file.out, HasSubstr("of 500.0 kg"));
}

}  // namespace
}  // namespace gyropanel::test
