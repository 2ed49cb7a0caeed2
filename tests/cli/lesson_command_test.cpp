// gyropanel lesson check|grade: the answer key against trace, grading, and bad input.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/run_process.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string write(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The number after "answer": in the question whose id is `id` (the key's JSON is flat per question).
double answer_of(const std::string& json, const std::string& id) {
  const auto at = json.find("{\"id\": \"" + id + "\"");
  EXPECT_NE(at, std::string::npos) << id;
  const auto answer = json.find("\"answer\": ", at);
  return at == std::string::npos ? NAN : std::stod(json.substr(answer + 10));
}

// trace's row at time t as column -> text.
std::map<std::string, std::string> trace_row_at(const std::string& trace_csv, double t_s) {
  std::istringstream in(trace_csv);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream h(header);
  for (std::string n; std::getline(h, n, ',');) names.push_back(n);
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::map<std::string, std::string> row;
    std::size_t i = 0;
    for (std::string c; std::getline(cells, c, ',') && i < names.size(); ++i) row[names[i]] = c;
    if (std::abs(std::stod(row["t_s"]) - t_s) < 1e-6) return row;
  }
  ADD_FAILURE() << "no trace row at " << t_s;
  return {};
}

// One reading question per instrument reading, each id the trace column that gives it.
const char* const kEveryReading = R"(title = "Every reading"
flight = "FLIGHT"
[settings]
origin_lat_deg = -41.3
qnh_hpa = 1003
kollsman_hpa = 1013
[[fail]]
system = "vacuum"
at = "2:00"
)";

TEST(LessonCommand, TheKeyOfEveryReadingIsWhatTraceGivesWithTheLessonsSettings) {
  TempDir dir("lesson-key");
  const std::vector<std::pair<std::string, std::string>> readings = {{"ias_kt", "airspeed"},
                                                                     {"altimeter_ft", "altimeter"},
                                                                     {"vsi_ind_fpm", "vsi"},
                                                                     {"compass_ind_deg", "compass"},
                                                                     {"heading_ind_deg", "heading-indicator"},
                                                                     {"ai_roll_deg", "attitude\"\nreading = \"bank"},
                                                                     {"ai_pitch_deg", "attitude\"\nreading = \"pitch"},
                                                                     {"turn_ind_dps", "turn-slip"},
                                                                     {"ball_ind", "turn-slip\"\nreading = \"ball"},
                                                                     {"rpm_ind", "rpm"},
                                                                     {"fuel_ind_kg", "fuel"},
                                                                     {"oat_ind_c", "temperature"}};
  std::string lesson = kEveryReading;
  lesson.replace(lesson.find("FLIGHT"), 6, flight_path("standard-rate-360.csv"));
  for (const auto& [column, instrument] : readings)
    lesson += "[[question]]\nid = \"" + column + "\"\nat = \"5:15\"\nkind = \"reading\"\ninstrument = \"" + instrument +
              "\"\n";
  lesson +=
      "[[question]]\nid = \"later\"\nat = \"1:00\"\nwhen = \"6:20\"\nkind = \"predict\"\ninstrument = \"compass\"\n";
  const ProcessResult key = run_gyropanel("lesson check " + quoted(write(dir, "l.toml", lesson)) + " --json");
  ASSERT_EQ(key.exit_status, 0) << key.err;
  const ProcessResult trace =
      run_gyropanel("trace " + quoted(flight_path("standard-rate-360.csv")) +
                    " --every 5 --origin -41.3,0,0 --qnh 1003 --kollsman 1013 --fail vacuum@120");
  ASSERT_EQ(trace.exit_status, 0) << trace.err;
  const auto row = trace_row_at(trace.out, 315.0);
  for (const auto& [column, instrument] : readings)
    EXPECT_NEAR(answer_of(key.out, column), std::stod(row.at(column)), 5e-4) << column;
  EXPECT_NEAR(answer_of(key.out, "later"), std::stod(trace_row_at(trace.out, 380.0).at("compass_ind_deg")), 5e-4);
}

TEST(LessonCommand, FailedAndAttitudeKeysAgreeWithTrace) {
  TempDir dir("lesson-kinds");
  std::string lesson =
      "title = \"t\"\nflight = \"" + flight_path("standard-rate-360.csv") +
      "\"\n[[fail]]\nsystem = \"pitot\"\nat = 100\n[[question]]\nat = \"2:00\"\nkind = \"failed\"\n"
      "[[question]]\nat = \"5:30\"\nkind = \"attitude\"\n[[question]]\nat = \"1:00\"\nkind = \"attitude\"\n";
  const ProcessResult key = run_gyropanel("lesson check " + quoted(write(dir, "l.toml", lesson)) + " --json");
  ASSERT_EQ(key.exit_status, 0) << key.err;
  const ProcessResult trace =
      run_gyropanel("trace " + quoted(flight_path("standard-rate-360.csv")) + " --every 30 --fail pitot@100");
  EXPECT_EQ(trace_row_at(trace.out, 120.0).at("failures"), "pitot");
  EXPECT_THAT(key.out, HasSubstr("\"kind\": \"failed\", \"answer\": [\"pitot\"]"));
  // In the turn: level (v_vert 0) and banked right (coordinated roll > 3 deg).
  const auto turn = trace_row_at(trace.out, 330.0);
  EXPECT_EQ(std::stod(turn.at("v_vert_kmh")), 0.0);
  EXPECT_GT(std::stod(turn.at("roll_deg")), 3.0);
  EXPECT_THAT(key.out, HasSubstr("\"kind\": \"attitude\", \"answer\": [\"level\", \"right\"]"));
  EXPECT_GT(std::stod(trace_row_at(trace.out, 60.0).at("v_vert_kmh")), 0.0);
  EXPECT_THAT(key.out, HasSubstr("\"kind\": \"attitude\", \"answer\": [\"climbing\", \"wings-level\"]"));
}

TEST(LessonCommand, EveryBundledLessonChecks) {
  int lessons = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("lessons"))) {
    if (entry.path().extension() != ".toml") continue;
    ++lessons;
    const ProcessResult r = run_gyropanel("lesson check " + quoted(entry.path().string()));
    EXPECT_EQ(r.exit_status, 0) << entry.path() << "\n" << r.err;
    EXPECT_EQ(r.err, "") << entry.path();
    EXPECT_THAT(r.out, HasSubstr(": ok, ")) << entry.path();
  }
  EXPECT_GE(lessons, 3);
}

TEST(LessonCommand, GradesAnswersAndPrintsTheScore) {
  TempDir dir("lesson-grade");
  const std::string lesson = quoted(source_path("lessons/northerly-turning-error.toml"));
  const std::string answers = write(dir, "a.json", R"({"answers": [{"id": "1", "value": 2}, {"id": "6", "value": 2},
    {"id": "5", "value": ["level", "right"]}, {"id": "2", "value": 200}]})");
  const ProcessResult text = run_gyropanel("lesson grade " + lesson + " --answers " + quoted(answers));
  ASSERT_EQ(text.exit_status, 0) << text.err;
  EXPECT_THAT(text.out, StartsWith("Northerly turning error: 3 of 7 points\n"));
  EXPECT_THAT(text.out, HasSubstr("  2    wrong given 200, expected "));
  const ProcessResult json = run_gyropanel("lesson grade " + lesson + " --answers " + quoted(answers) + " --json");
  ASSERT_EQ(json.exit_status, 0) << json.err;
  EXPECT_THAT(json.out,
              StartsWith("{\"title\": \"Northerly turning error\", \"score\": 3, \"max\": 7, \"questions\": ["));
  EXPECT_THAT(json.out, HasSubstr("{\"id\": \"3\", \"correct\": false, \"expected\": "));
  EXPECT_THAT(json.out, HasSubstr("\"given\": null"));
}

// A lesson over the standard-rate turn with settings and a failure, and the same on the
// command line over the table.
const char* const kFlownLesson = R"(title = "Flown"
flight = "FLIGHT"
[settings]
origin_lat_deg = -41.3
qnh_hpa = 1003
[[fail]]
system = "vacuum"
at = "2:00"
)";
const char* const kLessonOnTheCommandLine = " --origin -41.3,0,0 --qnh 1003 --fail vacuum@120";

std::string flown_lesson(const TempDir& dir) {
  std::string lesson = kFlownLesson;
  lesson.replace(lesson.find("FLIGHT"), 6, flight_path("standard-rate-360.csv"));
  return write(dir, "flown.toml", lesson);
}

TEST(LessonCommand, TraceOfALessonIsTheTraceOfItsFlightWithItsSettingsAndFailures) {
  TempDir dir("lesson-trace");
  const std::string lesson = quoted(flown_lesson(dir));
  const std::string table = quoted(flight_path("standard-rate-360.csv"));
  const ProcessResult of_lesson = run_gyropanel("trace " + lesson + " --every 15");
  const ProcessResult of_table = run_gyropanel("trace " + table + " --every 15" + kLessonOnTheCommandLine);
  ASSERT_EQ(of_lesson.exit_status, 0) << of_lesson.err;
  EXPECT_EQ(of_lesson.err, "");
  EXPECT_EQ(of_lesson.out, of_table.out);
  EXPECT_EQ(trace_row_at(of_lesson.out, 150.0).at("failures"), "vacuum");
  // The command line's options go over the lesson's, as over a table's own settings.
  const ProcessResult over = run_gyropanel("trace " + lesson + " --every 15 --qnh 990 --instruments ideal");
  const ProcessResult over_table = run_gyropanel(
      "trace " + table + " --every 15 --origin -41.3,0,0 --qnh 990 --fail vacuum@120 --instruments ideal");
  ASSERT_EQ(over.exit_status, 0) << over.err;
  EXPECT_EQ(over.out, over_table.out);
  EXPECT_NE(over.out, of_lesson.out);
}

TEST(LessonCommand, SimulateAndExportOfALessonAreThoseOfItsFlightWithItsSettings) {
  TempDir dir("lesson-simulate");
  const std::string lesson_path = flown_lesson(dir);
  const std::string table_path = flight_path("standard-rate-360.csv");
  ProcessResult of_lesson = run_gyropanel("simulate " + quoted(lesson_path) + " --json");
  const ProcessResult of_table = run_gyropanel("simulate " + quoted(table_path) + " --json" + kLessonOnTheCommandLine);
  ASSERT_EQ(of_lesson.exit_status, 0) << of_lesson.err;
  // The same line but for the name of what was given.
  for (std::size_t at; (at = of_lesson.out.find(lesson_path)) != std::string::npos;)
    of_lesson.out.replace(at, lesson_path.size(), table_path);
  EXPECT_EQ(of_lesson.out, of_table.out);
  const std::string a = dir / "lesson.csv", b = dir / "table.csv";
  ASSERT_EQ(run_gyropanel("export " + quoted(lesson_path) + " --format csv --every 30 --out " + quoted(a)).exit_status,
            0);
  ASSERT_EQ(run_gyropanel("export " + quoted(table_path) + " --format csv --every 30 --out " + quoted(b) +
                          kLessonOnTheCommandLine)
                .exit_status,
            0);
  EXPECT_EQ(read_bytes(a), read_bytes(b));
  EXPECT_NE(read_bytes(a).find("vacuum"), std::string::npos);
}

TEST(LessonCommand, ABadLessonWhereAFlightGoesIsALocatedErrorAndNothingIsWritten) {
  TempDir dir("lesson-trace-bad");
  const std::string bad = write(dir, "bad.toml", "title = \"t\"\nflight = \"nowhere.csv\"\n");
  for (const char* command : {"trace", "simulate"}) {
    const ProcessResult r = run_gyropanel(std::string(command) + " " + quoted(bad));
    EXPECT_EQ(r.exit_status, 1) << command;
    EXPECT_EQ(r.out, "") << command;
    EXPECT_THAT(r.err, HasSubstr("bad.toml:2:10: error: the lesson's flight ")) << command;
  }
  const std::string out = dir / "never.gpx";
  const ProcessResult r = run_gyropanel("export " + quoted(bad) + " --format gpx --out " + quoted(out));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A question past the flight's end is an error wherever the lesson is flown, not only in
// `lesson check`: simulate, trace, render and export refuse it at the question's line.
TEST(LessonCommand, AQuestionPastTheFlightsEndIsALocatedErrorInEveryCommand) {
  TempDir dir("lesson-past-end");
  const std::string lesson = write(dir, "late.toml",
                                   "title = \"t\"\nflight = " + quoted(flight_path("standard-rate-360.csv")) +
                                       "\n\n[[question]]\nat = \"99:00\"\nkind = \"reading\"\n"
                                       "instrument = \"altimeter\"\n");
  const std::string png = dir / "never.png", gpx = dir / "never.gpx";
  const std::vector<std::pair<std::string, std::string>> commands = {{"lesson check", ""},
                                                                     {"simulate", ""},
                                                                     {"trace", ""},
                                                                     {"render", " --at 10 --out " + quoted(png)},
                                                                     {"export", " --format gpx --out " + quoted(gpx)}};
  for (const auto& [command, options] : commands) {
    const ProcessResult r = run_gyropanel(command + " " + quoted(lesson) + options);
    EXPECT_EQ(r.exit_status, 1) << command;
    EXPECT_EQ(r.out, "") << command;
    EXPECT_THAT(r.err, HasSubstr("late.toml:4:1: error: question 1: at 99:00 is past the end of the flight"))
        << command;
  }
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_FALSE(std::filesystem::exists(gpx));
}

// The gyro tumble lesson's flight rolls through 360 degrees: the aircraft is wings level after
// it (360 is 0 on the circle) while the tumbled attitude indicator shows a steep bank.
TEST(LessonCommand, TheGyroTumbleLessonsKeyIsALevelAircraftAndATumbledGyro) {
  const ProcessResult key =
      run_gyropanel("lesson check " + quoted(source_path("lessons/gyro-tumble-and-caging.toml")) + " --json");
  ASSERT_EQ(key.exit_status, 0) << key.err;
  EXPECT_THAT(key.out, HasSubstr("{\"id\": \"2\", \"at_s\": 330, \"kind\": \"attitude\", "
                                 "\"answer\": [\"level\", \"wings-level\"]"));
  EXPECT_NEAR(answer_of(key.out, "1"), 0.0, 1.0);                      // erect before the roll
  EXPECT_GT(answer_of(key.out, "3"), 60.0);                            // tumbled after it
  EXPECT_LT(answer_of(key.out, "6"), answer_of(key.out, "3") - 20.0);  // erecting at 15 deg/min
  EXPECT_THAT(key.out, HasSubstr("\"kind\": \"failed\", \"answer\": []"));
}

TEST(LessonCommand, BadLessonsAndAnswersAreLocatedErrorsThatPrintNothingElse) {
  TempDir dir("lesson-bad");
  const std::string bad = write(dir, "bad.toml", "title = \"t\"\nflight = \"nowhere.csv\"\n");
  ProcessResult r = run_gyropanel("lesson check " + quoted(bad));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("bad.toml:2:10: error: the lesson's flight "));
  EXPECT_THAT(r.err, HasSubstr("nowhere.csv"));
  const std::string lesson = quoted(source_path("lessons/northerly-turning-error.toml"));
  r = run_gyropanel("lesson grade " + lesson + " --answers " + quoted(write(dir, "a.json", "{\"answers\": [}")));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(r.err, HasSubstr("a.json:1:14: error: JSON syntax error"));
  r = run_gyropanel("lesson grade " + lesson);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_THAT(r.err, HasSubstr("--answers"));
  r = run_gyropanel("lesson quiz " + lesson);
  EXPECT_EQ(r.exit_status, 2);
}

}  // namespace
}  // namespace gyropanel::test
