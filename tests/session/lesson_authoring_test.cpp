// The instructor's added question (Instructor > Add question here) without a window: the
// [[question]] text written for each kind, read back by the lesson reader with the answer key
// `lesson check` computes, TOML strings escaped (quotes, backslashes, text beyond ASCII), the
// rest of the file kept byte for byte, the refusals before anything is written, the file put
// back when the lesson no longer checks, and undo.
#include <gtest/gtest.h>

#include <filesystem>

#include "gyropanel/lesson/answer_key.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/session/lesson_authoring.hpp"
#include "gyropanel/session/toml_text.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::session {
namespace {

namespace fs = std::filesystem;
using lesson::QuestionKind;

// A comment, odd spacing, an escape and no newline at the end: all kept as they are.
constexpr const char* kAuthoredLesson =
    "# written by hand\n"
    "title   = \"Virages \\u00e0 cap\"\n"
    "flight = \"flight.csv\"\n\n"
    "[[fail]]\nsystem = \"vacuum\"\nat = \"1:00\"\n\n"
    "[[question]]\nat = \"1:20\"\nkind = \"failed\"   # the gyros\n\n"
    "[[question]]\nat = 150\nkind = \"reading\"\ninstrument = \"altimeter\"";

class LessonAuthoringFile : public testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(test::flight_path("standard-rate-360.csv"), dir_ / "flight.csv");
    write(kAuthoredLesson);
    std::vector<Diagnostic> out;
    const std::optional<LessonRun> run = LessonRun::open(path_, out);
    ASSERT_TRUE(run) << (out.empty() ? "" : format_diagnostic(out[0]));
    duration_s_ = run->duration_s();
  }
  void write(const std::string& text) const { std::ofstream(path_, std::ios::binary) << text; }
  std::string file() const { return test::read_bytes(path_); }
  // Adds q, checks that the file is the lesson with block after it, byte for byte, and that
  // the run's key is what `lesson check` computes from the file read back.
  LessonRun added(const NewQuestion& q, const std::string& block) {
    AddedQuestion a = edits_.add_question(path_, q, duration_s_);
    EXPECT_TRUE(a.run) << (a.errors.empty() ? "" : a.errors[0]);
    EXPECT_EQ(file(), std::string(kAuthoredLesson) + "\n\n" + block);
    const lesson::LessonReadResult read = lesson::read_lesson_text(file(), path_);
    EXPECT_TRUE(read.lesson) << (read.diagnostics.empty() ? "" : format_diagnostic(read.diagnostics[0]));
    const lesson::AnswerKeyResult key = lesson::make_answer_key(*read.lesson);
    EXPECT_TRUE(key.key);
    EXPECT_EQ(read.lesson->questions.size(), 3u);
    const lesson::Answer& mine = a.run->key().answers.at(2);
    const lesson::Answer& check = key.key->answers.at(2);
    EXPECT_EQ(mine.value, check.value);
    EXPECT_EQ(mine.systems, check.systems);
    EXPECT_EQ(mine.attitude, check.attitude);
    EXPECT_EQ(a.run->lesson().questions[2].at_s, read.lesson->questions[2].at_s);
    return std::move(*a.run);
  }

  test::TempDir dir_{"lesson-authoring"};
  std::string path_ = dir_ / "lesson.toml";
  double duration_s_ = 0.0;
  LessonEdits edits_;
};

TEST_F(LessonAuthoringFile, AReadingWithItsTextExplanationAndPoints) {
  NewQuestion q;
  q.at_s = 200.04;  // to a tenth of a second
  q.instrument = lesson::instrument_with_part(lesson::Dial::Attitude, "pitch");
  q.ask = "Nose up or down?";
  q.explain = "Read the pitch\nagainst the horizon bar.";
  q.points = 2;
  const LessonRun run =
      added(q,
            "[[question]]\nat = \"3:20\"\nkind = \"reading\"\ninstrument = \"attitude\"\nreading = \"pitch\"\n"
            "ask = \"Nose up or down?\"\nexplain = \"Read the pitch\\nagainst the horizon bar.\"\npoints = 2\n");
  const lesson::Question& back = run.lesson().questions[2];
  EXPECT_EQ(back.at_s, 200.0);
  EXPECT_EQ(back.instrument, q.instrument);
  EXPECT_EQ(back.ask, q.ask);
  EXPECT_EQ(back.explain, q.explain);
  EXPECT_EQ(back.points, 2.0);
  EXPECT_EQ(added_question_text(run, 2), "Question 3 added at 3:20: the attitude indicator's pitch reads " +
                                             number_text(run.key().answers[2].value, 1) + " deg (+/- 5)");
}

// The prediction's answer is the instrument's reading at `when`: the key of a reading question
// asked then (a second question of the same lesson, read the same way).
TEST_F(LessonAuthoringFile, APredictionIsTheReadingAtItsWhen) {
  NewQuestion q;
  q.at_s = 330.0;
  q.kind = QuestionKind::Predict;
  q.instrument = lesson::LessonInstrument{lesson::Dial::Compass, lesson::Part::Main};
  q.when_s = 390.0;
  const LessonRun run =
      added(q, "[[question]]\nat = \"5:30\"\nkind = \"predict\"\nwhen = \"6:30\"\ninstrument = \"compass\"\n");
  ASSERT_EQ(run.lesson().questions[2].when_s, 390.0);
  lesson::Question then;
  then.at_s = 390.0;
  then.instrument = q.instrument;
  const lesson::Answer at_when = lesson::answer_of(then, run.key().flight);
  EXPECT_EQ(run.key().answers[2].value, at_when.value);
  EXPECT_EQ(added_question_text(run, 2), "Question 3 added at 5:30: the magnetic compass will read " +
                                             number_text(at_when.value, 1) + " deg at 6:30 (+/- 10)");
}

TEST_F(LessonAuthoringFile, WhichSystemHasFailed) {
  NewQuestion q;
  q.at_s = 95.0;
  q.kind = QuestionKind::Failed;
  const LessonRun run = added(q, "[[question]]\nat = \"1:35\"\nkind = \"failed\"\n");
  EXPECT_EQ(run.key().answers[2].systems, std::vector<std::string>{"vacuum"});  // the lesson's [[fail]] at 1:00
  EXPECT_EQ(added_question_text(run, 2), "Question 3 added at 1:35: failed by then: vacuum");
}

TEST_F(LessonAuthoringFile, WhatTheAircraftIsDoing) {
  NewQuestion q;
  q.at_s = 10.0;  // on the take-off run: level, wings level
  q.kind = QuestionKind::Attitude;
  q.explain = "Look through the gyro.";
  const LessonRun run =
      added(q, "[[question]]\nat = \"0:10\"\nkind = \"attitude\"\nexplain = \"Look through the gyro.\"\n");
  EXPECT_EQ(added_question_text(run, 2), "Question 3 added at 0:10: the aircraft is " +
                                             run.key().answers[2].attitude[0] + ", " +
                                             run.key().answers[2].attitude[1]);
}

// Quotes, backslashes, a tab and characters beyond ASCII (one beyond the 16-bit plane) written
// as TOML escapes, read back by the lesson reader as the very text typed.
TEST_F(LessonAuthoringFile, AChoiceQuestionsTextRoundTripsThroughTheReader) {
  NewQuestion q;
  q.at_s = 300.0;
  q.kind = QuestionKind::Choice;
  q.ask = "Which \"lag\" is it?";
  q.choices = {"C:\\temp \"quoted\"", "D\xC3\xBCsseldorf \xE2\x9C\x93", "a\ttab", "plane \xF0\x9F\x9B\xA9"};
  q.answer_choice = 2;
  const LessonRun run = added(q,
                              "[[question]]\nat = \"5:00\"\nkind = \"choice\"\nask = \"Which \\\"lag\\\" is it?\"\n"
                              "choices = [\"C:\\\\temp \\\"quoted\\\"\", \"D\\u00FCsseldorf \\u2713\", \"a\\ttab\", "
                              "\"plane \\U0001F6E9\"]\nanswer = 2\n");
  const lesson::Question& back = run.lesson().questions[2];
  EXPECT_EQ(back.ask, q.ask);
  EXPECT_EQ(back.choices, q.choices);
  EXPECT_EQ(back.answer_choice, 2);
  EXPECT_EQ(run.key().answers[2].value, 2.0);
  EXPECT_EQ(added_question_text(run, 2), "Question 3 added at 5:00: the right answer is 2, \"" + q.choices[1] + "\"");
}

TEST_F(LessonAuthoringFile, EachRefusalSaysWhyAndWritesNothing) {
  NewQuestion predict;
  predict.at_s = 330.0;
  predict.kind = QuestionKind::Predict;
  predict.instrument = lesson::LessonInstrument{lesson::Dial::Vsi, lesson::Part::Main};
  NewQuestion choice;
  choice.at_s = 60.0;
  choice.kind = QuestionKind::Choice;
  choice.ask = "Which?";
  choice.choices = {"one", "two"};
  choice.answer_choice = 1;
  const auto with = [](NewQuestion q, auto change) {
    change(q);
    return q;
  };
  const std::vector<std::pair<NewQuestion, std::string>> cases = {
      {with(predict, [](NewQuestion& q) { q.when_s = 330.0; }), "must be after the question's time (5:30)"},
      {with(predict, [](NewQuestion& q) { q.when_s = 320.0; }), "must be after"},
      {with(predict, [&](NewQuestion& q) { q.when_s = duration_s_ + 1.0; }), "is past the end of the flight"},
      {with(predict, [](NewQuestion&) {}), "Give the time"},
      {with(predict, [&](NewQuestion& q) { q.at_s = duration_s_ + 5.0, q.when_s = duration_s_ + 9.0; }),
       "is past the end of the flight"},
      {with(predict, [](NewQuestion& q) { q.when_s = 400.0, q.instrument.reset(); }), "Choose the instrument"},
      {with(choice, [](NewQuestion& q) { q.choices = {"one"}; }), "at least 2 choices"},
      {with(choice, [](NewQuestion& q) { q.choices.assign(7, "x"); }), "at most 6 choices"},
      {with(choice, [](NewQuestion& q) { q.choices[1] = "  "; }), "Choice 2 is empty"},
      {with(choice, [](NewQuestion& q) { q.answer_choice = 0; }), "Mark the right choice"},
      {with(choice, [](NewQuestion& q) { q.answer_choice = 3; }), "Mark the right choice"},
      {with(choice, [](NewQuestion& q) { q.ask = ""; }), "Type the question"},
      {with(choice, [](NewQuestion& q) { q.points = 0.0; }), "Points must be a number more than 0"},
      {with(choice, [](NewQuestion& q) { q.choices[0] = "bad \xC3"; }), "not UTF-8"},
  };
  for (const auto& [q, reason] : cases) {
    const std::string problem = question_problem(q, duration_s_);
    EXPECT_NE(problem.find(reason), std::string::npos) << "expected \"" << reason << "\", got \"" << problem << "\"";
    const AddedQuestion a = edits_.add_question(path_, q, duration_s_);
    EXPECT_FALSE(a.run);
    ASSERT_EQ(a.errors.size(), 1u);
    EXPECT_EQ(a.errors[0], problem);
    EXPECT_EQ(file(), kAuthoredLesson);
  }
  EXPECT_FALSE(edits_.can_undo());
  EXPECT_EQ(question_problem(with(predict, [](NewQuestion& q) { q.when_s = 330.1; }), duration_s_), "");
  EXPECT_EQ(question_problem(choice, duration_s_), "");
}

// A file that no longer checks with the question in it (here an earlier question took the id
// "3" the new one gets from its place): the file is put back byte for byte and the error is
// the one `lesson check` gives, at its line and column.
TEST_F(LessonAuthoringFile, ALessonThatNoLongerChecksIsPutBackByteForByte) {
  const std::string text = std::string(kAuthoredLesson) + "\nid = \"3\"\n";
  write(text);
  NewQuestion q;
  q.at_s = 100.0;
  q.kind = QuestionKind::Attitude;
  const AddedQuestion a = edits_.add_question(path_, q, duration_s_);
  EXPECT_FALSE(a.run);
  ASSERT_FALSE(a.errors.empty());
  EXPECT_EQ(a.errors[0].rfind(path_ + ":19:1: error: question id \"3\" is already used", 0), 0u) << a.errors[0];
  EXPECT_EQ(file(), text);
  EXPECT_FALSE(edits_.can_undo());
}

TEST_F(LessonAuthoringFile, UndoWritesEachEditsBytesBack) {
  NewQuestion q;
  q.at_s = 100.0;
  q.kind = QuestionKind::Attitude;
  ASSERT_TRUE(edits_.add_question(path_, q, duration_s_).run);
  const std::string one = file();
  q.kind = QuestionKind::Failed;
  ASSERT_TRUE(edits_.add_question(path_, q, duration_s_).run);
  EXPECT_EQ(file(), one + "\n[[question]]\nat = \"1:40\"\nkind = \"failed\"\n");
  std::string error;
  ASSERT_TRUE(edits_.undo(path_, &error)) << error;
  EXPECT_EQ(file(), one);
  ASSERT_TRUE(edits_.undo(path_, &error)) << error;
  EXPECT_EQ(file(), kAuthoredLesson);
  EXPECT_FALSE(edits_.can_undo());
  EXPECT_FALSE(edits_.undo(path_, &error));
}

TEST(TomlText, BasicStringsEscapeWhatTomlNeedsAndEverythingBeyondAscii) {
  EXPECT_EQ(toml_basic_string("plain"), "\"plain\"");
  EXPECT_EQ(toml_basic_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(toml_basic_string("\n\t\r\b\f"), "\"\\n\\t\\r\\b\\f\"");
  EXPECT_EQ(toml_basic_string(std::string("\x01\x1F\x7F", 3)), "\"\\u0001\\u001F\\u007F\"");
  EXPECT_EQ(toml_basic_string("\xC3\xA0"), "\"\\u00E0\"");
  EXPECT_EQ(toml_basic_string("\xF0\x9F\x9B\xA9"), "\"\\U0001F6E9\"");
  EXPECT_EQ(toml_basic_string("x\xC3"), "\"x\\uFFFD\"");  // a cut character
}

TEST(TomlText, Utf8IsCheckedAsRfc3629SaysIt) {
  EXPECT_TRUE(is_utf8(""));
  EXPECT_TRUE(is_utf8("D\xC3\xBCsseldorf \xE2\x9C\x93 \xF0\x9F\x9B\xA9"));
  EXPECT_FALSE(is_utf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(is_utf8("\xED\xA0\x80"));      // a surrogate
  EXPECT_FALSE(is_utf8("\xF4\x90\x80\x80"));  // past U+10FFFF
  EXPECT_FALSE(is_utf8("\xE2\x9C"));          // cut short
  EXPECT_FALSE(is_utf8("\x80"));              // a continuation byte alone
}

}  // namespace
}  // namespace gyropanel::session
