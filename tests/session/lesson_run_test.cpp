// The lesson flow without a window: the question due at a time, the time the replay may not
// pass, answers, the grade, the result file and the instructor's appended question.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gyropanel/lesson/json_reader.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/session/lesson_authoring.hpp"
#include "gyropanel/session/lesson_results.hpp"
#include "gyropanel/session/lesson_run.hpp"
#include "gyropanel/session/sha256.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::session {
namespace {

namespace fs = std::filesystem;
using lesson::GivenAnswer;

// Questions out of time order: the one at 1:20 comes first in the replay.
constexpr const char* kLesson = R"(title = "Flow"
flight = "flight.csv"

[[fail]]
system = "vacuum"
at = "1:00"

[[question]]
at = "2:00"
kind = "reading"
instrument = "altimeter"
tolerance = 50

[[question]]
at = "1:20"
kind = "failed"

[[question]]
at = "5:20"
kind = "attitude"
points = 2

[[question]]
at = "6:00"
kind = "choice"
ask = "Which?"
choices = ["this", "that"]
answer = 2
)";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

GivenAnswer number(double v) {
  GivenAnswer g;
  g.number = v;
  return g;
}
GivenAnswer text(std::string t) {
  GivenAnswer g;
  g.type = GivenAnswer::Type::Text;
  g.text = std::move(t);
  return g;
}
GivenAnswer words(std::string a, std::string b) {
  GivenAnswer g;
  g.type = GivenAnswer::Type::Words;
  g.words = {std::move(a), std::move(b)};
  return g;
}

class LessonFlow : public testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(test::flight_path("standard-rate-360.csv"), dir_ / "flight.csv");
    std::ofstream(path_, std::ios::binary) << kLesson;
    std::vector<Diagnostic> out;
    run_ = LessonRun::open(path_, out);
    ASSERT_TRUE(run_) << (out.empty() ? "" : format_diagnostic(out[0]));
  }
  test::TempDir dir_{"lesson-flow"};
  std::string path_ = dir_ / "flow.toml";
  std::optional<LessonRun> run_;
};

TEST_F(LessonFlow, TheEarliestUnansweredQuestionIsDueAndLimitsTheReplay) {
  EXPECT_EQ(run_->limit_s(), 80.0);
  EXPECT_FALSE(run_->question_due(79.9));
  EXPECT_EQ(run_->question_due(80.0), 1u);
  EXPECT_EQ(run_->question_due(500.0), 1u);  // the first unanswered, whatever the time
  ASSERT_TRUE(run_->answer(1, text("vacuum")));
  EXPECT_EQ(run_->limit_s(), 120.0);
  EXPECT_FALSE(run_->question_due(100.0));
  EXPECT_EQ(run_->question_due(120.0), 0u);
  EXPECT_FALSE(run_->answer(1, text("pitot")));  // answered once
  EXPECT_EQ(run_->given(1)->text, "vacuum");
}

TEST_F(LessonFlow, AnswersOfTheWrongTypeAreRefused) {
  EXPECT_FALSE(run_->answer(0, text("vacuum")));
  EXPECT_FALSE(run_->answer(1, text("hydraulic")));
  EXPECT_FALSE(run_->answer(2, words("left", "level")));  // the vertical word first
  EXPECT_FALSE(run_->answer(3, number(3)));               // two choices
  EXPECT_FALSE(run_->answer(3, number(1.5)));
  EXPECT_EQ(run_->limit_s(), 80.0);
}

TEST_F(LessonFlow, TheGradeAndTheDebriefAtTheEnd) {
  const double altimeter_ft = run_->key().answers[0].value;
  ASSERT_TRUE(run_->answer(1, text("vacuum")));
  ASSERT_TRUE(run_->answer(0, number(altimeter_ft + 50.0)));  // on the tolerance's edge: right
  EXPECT_FALSE(run_->finished(run_->duration_s()));
  ASSERT_TRUE(run_->answer(2, words("level", "right")));  // what the bundled vacuum lesson's key says
  ASSERT_TRUE(run_->answer(3, number(1)));                // wrong
  EXPECT_FALSE(run_->limit_s());
  EXPECT_FALSE(run_->finished(run_->duration_s() - 1.0));
  EXPECT_TRUE(run_->finished(run_->duration_s()));
  const lesson::Grade g = run_->grade();
  EXPECT_EQ(g.score, 4.0);
  EXPECT_EQ(g.max, 5.0);
  ASSERT_EQ(g.questions.size(), 4u);
  EXPECT_TRUE(g.questions[0].correct);
  EXPECT_TRUE(g.questions[1].correct);
  EXPECT_TRUE(g.questions[2].correct);
  EXPECT_FALSE(g.questions[3].correct);
}

TEST_F(LessonFlow, TheResultIsTheGradeSchemaWithDateHashAndTime) {
  ASSERT_TRUE(run_->answer(1, text("pitot")));
  const std::string json = run_->result_json("2026-12-21T21:30:05Z", 312.5);
  lesson::json::ParseError e;
  const std::optional<lesson::json::Value> doc = lesson::json::parse(json, e);
  ASSERT_TRUE(doc) << e.message << "\n" << json;
  EXPECT_EQ(doc->member("title")->string, "Flow");
  EXPECT_EQ(doc->member("score")->number, 0.0);
  EXPECT_EQ(doc->member("max")->number, 5.0);
  EXPECT_EQ(doc->member("date")->string, "2026-12-21T21:30:05Z");
  EXPECT_EQ(doc->member("time_taken_s")->number, 312.5);
  EXPECT_EQ(doc->member("lesson_sha256")->string, sha256_hex(kLesson));
  const lesson::json::Value& qs = *doc->member("questions");
  ASSERT_EQ(qs.items.size(), 4u);
  EXPECT_EQ(qs.items[1].member("id")->string, "2");
  EXPECT_EQ(qs.items[1].member("given")->string, "pitot");
  EXPECT_EQ(qs.items[1].member("expected")->items.at(0).string, "vacuum");
  EXPECT_FALSE(qs.items[1].member("correct")->boolean);
  EXPECT_EQ(qs.items[0].member("given")->type, lesson::json::Value::Type::Null);
  EXPECT_EQ(run_->result_file_name("20261221T213005Z"), "flow-20261221T213005Z.json");
}

TEST(LessonResults, TheFolderFollowsXdgDataHome) {
  {
    test::ScopedEnv xdg("XDG_DATA_HOME", "/data/x");
    EXPECT_EQ(results_dir(), "/data/x/gyropanel/results");
  }
  test::ScopedEnv xdg("XDG_DATA_HOME", "relative");  // not absolute: the default
  test::ScopedEnv home("HOME", "/home/p");
  EXPECT_EQ(results_dir(), "/home/p/.local/share/gyropanel/results");
  // As `date -u -d @1798320605` gives it.
  EXPECT_EQ(utc_stamp(1798320605000), "20261226T213005Z");
  EXPECT_EQ(utc_date(1798320605000), "2026-12-26T21:30:05Z");
}

TEST(LessonResults, WrittenOnceListedNewestFirstAndAnUnwritableFolderSaysWhy) {
  test::TempDir dir("results");
  const std::string folder = dir / "a/b/results";
  ASSERT_TRUE(write_result(folder + "/x-20261221T100000Z.json", "{\"title\": \"X\", \"score\": 1, \"max\": 2}").ok);
  ASSERT_TRUE(write_result(folder + "/y-20261221T110000Z.json", "{\"title\": \"Y\", \"score\": 2, \"max\": 2}").ok);
  EXPECT_FALSE(write_result(folder + "/y-20261221T110000Z.json", "{}").ok);  // never over another
  const std::vector<RecentResult> recent = recent_results(folder, 10);
  ASSERT_EQ(recent.size(), 2u);
  EXPECT_EQ(recent[0].title, "Y");
  EXPECT_EQ(recent[0].score, "2 of 2");
  EXPECT_EQ(recent[1].title, "X");
  std::ofstream(dir / "file") << "not a folder";
  const ResultWrite w = write_result(dir / "file/results/r.json", "{}");
  EXPECT_FALSE(w.ok);
  EXPECT_NE(w.message.find("file"), std::string::npos) << w.message;
}

TEST_F(LessonFlow, AQuestionAppendedKeepsTheFileByteForByteAndUndoRestoresIt) {
  LessonEdits edits;
  NewQuestion q;
  q.at_s = 200.04;
  q.instrument = lesson::instrument_with_part(lesson::Dial::Attitude, "pitch");
  const AddedQuestion added = edits.add_question(path_, q, run_->duration_s());
  ASSERT_TRUE(added.run) << (added.errors.empty() ? "" : added.errors[0]);
  const std::string after = read_text(path_);
  ASSERT_EQ(after.substr(0, std::string(kLesson).size()), kLesson);
  EXPECT_EQ(after.substr(std::string(kLesson).size()),
            "\n[[question]]\nat = \"3:20\"\nkind = \"reading\"\ninstrument = \"attitude\"\nreading = \"pitch\"\n");
  const lesson::LessonReadResult read = lesson::read_lesson_text(after, path_);
  ASSERT_TRUE(read.lesson);
  ASSERT_EQ(read.lesson->questions.size(), 5u);
  EXPECT_EQ(read.lesson->questions[4].at_s, 200.0);
  EXPECT_EQ(read.lesson->questions[4].instrument, q.instrument);
  std::string error;
  ASSERT_TRUE(edits.undo(path_, &error)) << error;
  EXPECT_EQ(read_text(path_), kLesson);
  EXPECT_FALSE(edits.can_undo());
}

TEST(LessonAuthoring, ALastLineWithoutItsNewlineGetsOne) {
  NewQuestion q;
  q.at_s = 75.0;
  q.kind = lesson::QuestionKind::Failed;
  EXPECT_EQ(with_question_appended("title = \"t\"", q),
            "title = \"t\"\n\n[[question]]\nat = \"1:15\"\nkind = \"failed\"\n");
}

}  // namespace
}  // namespace gyropanel::session
