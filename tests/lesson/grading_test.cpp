// Answers read with their places, and graded: right, at the tolerance's edge, wrong, missing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyropanel/lesson/grading.hpp"
#include "gyropanel/lesson/json_reader.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"
#include "support/test_support.hpp"

namespace gyropanel::lesson {
namespace {

using ::testing::HasSubstr;

// A lesson on the standard-rate turn with one question of each kind, and its key.
struct Fixture {
  Lesson lesson;
  AnswerKey key;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    const std::string text = R"(title = "All kinds"
flight = "flights/standard-rate-360.csv"
[[fail]]
system = "vacuum"
at = 60
[[question]]
at = "3:00"
kind = "reading"
instrument = "altimeter"
tolerance = 50
[[question]]
at = "5:15"
kind = "reading"
instrument = "heading-indicator"
[[question]]
at = "2:00"
kind = "failed"
[[question]]
at = "5:30"
kind = "attitude"
[[question]]
at = "1:00"
kind = "choice"
choices = ["a", "b"]
answer = 2
points = 3
)";
    LessonReadResult r = read_lesson_text(text, test::source_path("lesson.toml"));
    AnswerKeyResult k = make_answer_key(*r.lesson);
    return Fixture{*r.lesson, *k.key};
  }();
  return f;
}

GradeResult grade(const std::string& json) {
  const AnswersReadResult a = read_answers_text(json, "answers.json");
  EXPECT_TRUE(a.answers) << (a.diagnostics.empty() ? "" : format_diagnostic(a.diagnostics[0]));
  return grade_answers(fixture().lesson, fixture().key, a.answers.value_or(std::vector<GivenAnswer>{}), "answers.json");
}

std::string answer(const std::string& id, const std::string& value) {
  return "{\"answers\": [{\"id\": \"" + id + "\", \"value\": " + value + "}]}";
}

bool correct(const std::string& id, const std::string& value) {
  const GradeResult g = grade(answer(id, value));
  EXPECT_TRUE(g.grade);
  for (const QuestionGrade& q : g.grade->questions)
    if (q.id == id) return q.correct;
  return false;
}

std::string number(double v) { return std::to_string(v); }

TEST(Grading, ANumberIsRightUpToItsToleranceAndWrongJustBeyond) {
  const double key = fixture().key.answers[0].value;
  EXPECT_TRUE(correct("1", number(key)));
  EXPECT_TRUE(correct("1", number(key + 49.999)));
  EXPECT_TRUE(correct("1", number(key - 49.999)));
  EXPECT_FALSE(correct("1", number(key + 50.001)));
  EXPECT_FALSE(correct("1", number(key - 50.001)));
}

TEST(Grading, HeadingsAreComparedOnTheCircle) {
  Answer north;
  north.value = 359.0;
  north.tolerance = 2.0;
  north.on_circle = true;
  EXPECT_TRUE(within_tolerance(1.0, north));  // 359 and 001 are 2 degrees apart
  EXPECT_FALSE(within_tolerance(2.5, north));
  north.on_circle = false;
  EXPECT_FALSE(within_tolerance(1.0, north));
  // Question 2 asks the heading indicator, with the default 10 degrees.
  const double key = fixture().key.answers[1].value;
  EXPECT_TRUE(correct("2", number(key + 9.9 - 360.0)));
}

TEST(Grading, AFailedAnswerNamesAFailedSystemOrNone) {
  EXPECT_EQ(fixture().key.answers[2].systems, std::vector<std::string>{"vacuum"});
  EXPECT_TRUE(correct("3", "\"vacuum\""));
  EXPECT_FALSE(correct("3", "\"pitot\""));
  EXPECT_FALSE(correct("3", "\"none\""));
}

TEST(Grading, AnAttitudeAnswerNeedsBothWordsInAnyOrder) {
  const auto& words = fixture().key.answers[3].attitude;
  EXPECT_EQ(words[0], "level");
  EXPECT_EQ(words[1], "right");  // in the turn
  EXPECT_TRUE(correct("4", "[\"level\", \"right\"]"));
  EXPECT_TRUE(correct("4", "[\"right\", \"level\"]"));
  EXPECT_FALSE(correct("4", "[\"climbing\", \"right\"]"));
}

TEST(Grading, ScoresPointsAndCountsAMissingAnswerWrong) {
  const GradeResult g = grade("{\"answers\": [{\"id\": \"5\", \"value\": 2}, {\"id\": \"3\", \"value\": \"vacuum\"}]}");
  ASSERT_TRUE(g.grade);
  EXPECT_EQ(g.grade->score, 4.0);
  EXPECT_EQ(g.grade->max, 7.0);
  EXPECT_FALSE(g.grade->questions[0].given);
  EXPECT_FALSE(g.grade->questions[0].correct);
  EXPECT_EQ(g.grade->questions[4].points, 3.0);
}

TEST(Grading, AnAnswerOfTheWrongTypeIsAnErrorAtItsPlace) {
  const auto error = [](const std::string& json) {
    const AnswersReadResult a = read_answers_text(json, "answers.json");
    if (!a.answers) return format_diagnostic(a.diagnostics.at(0));
    const GradeResult g = grade_answers(fixture().lesson, fixture().key, *a.answers, "answers.json");
    EXPECT_FALSE(g.grade);
    return g.diagnostics.empty() ? std::string("no error") : format_diagnostic(g.diagnostics[0]);
  };
  EXPECT_EQ(error(answer("1", "\"high\"")),
            "answers.json:1:35: error: the answer to question \"1\" (reading) must be a number (ft)");
  EXPECT_THAT(error(answer("5", "3")), HasSubstr("must be a choice from 1 to 2"));
  EXPECT_THAT(error(answer("4", "[\"up\", \"right\"]")), HasSubstr("(attitude) must be [\"climbing\""));
  EXPECT_THAT(error(answer("3", "\"engine\"")), HasSubstr("one of \"vacuum\""));
  EXPECT_THAT(error(answer("9", "1")), HasSubstr("the lesson has no question \"9\""));
  EXPECT_THAT(error("{\"answers\": [{\"id\": \"1\", \"value\": 1}, {\"id\": \"1\", \"value\": 2}]}"),
              HasSubstr("answered twice"));
  EXPECT_EQ(error("{\"answers\": [\n{\"id\": \"1\", \"value\": 1,}]}"),
            "answers.json:2:24: error: JSON syntax error: expected a key in quotes");
  EXPECT_THAT(error("[1, 2]"), HasSubstr("expected {\"answers\""));
}

TEST(JsonReader, ReadsValuesWithTheirPlaces) {
  json::ParseError e;
  const auto v = json::parse("{\"a\": [1, -2.5e1, \"x\\u00e9\\n\"],\n \"b\": true, \"c\": null}", e);
  ASSERT_TRUE(v) << e.message;
  const json::Value* a = v->member("a");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->items[1].number, -25.0);
  EXPECT_FALSE(a->items[1].is_integer);
  EXPECT_EQ(a->items[2].string, "x\xc3\xa9\n");
  EXPECT_EQ(v->member("b")->line, 2);
  EXPECT_EQ(v->member("b")->column, 7);
  for (const char* bad : {"", "{", "[1,]", "01", "1.", ".5", "\"a", "{\"a\" 1}", "[1] 2", "nul", "\"\\x\""})
    EXPECT_FALSE(json::parse(bad, e)) << bad;
}

}  // namespace
}  // namespace gyropanel::lesson
