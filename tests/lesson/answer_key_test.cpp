// The answer key: the flight flown with the lesson's settings, every answer from the model.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyropanel/lesson/answer_key.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"
#include "support/test_support.hpp"

namespace gyropanel::lesson {
namespace {

using ::testing::HasSubstr;

Lesson lesson_of(const std::string& body) {
  const std::string text = "title = \"t\"\nflight = \"flights/standard-rate-360.csv\"\n" + body;
  LessonReadResult r = read_lesson_text(text, test::source_path("lesson.toml"));
  EXPECT_TRUE(r.lesson) << (r.diagnostics.empty() ? "" : format_diagnostic(r.diagnostics[0]));
  return r.lesson.value_or(Lesson{});
}

TEST(AnswerKey, ReadingsAreTheInstrumentModelsAtTheQuestionsTime) {
  const Lesson l = lesson_of(
      "[settings]\nqnh_hpa = 1003\n[[question]]\nat = \"3:00\"\nkind = \"reading\"\n"
      "instrument = \"altimeter\"\n[[question]]\nat = \"1:00\"\nkind = \"predict\"\n"
      "when = \"3:00\"\ninstrument = \"altimeter\"\n");
  const AnswerKeyResult k = make_answer_key(l);
  ASSERT_TRUE(k.key);
  // The lesson's QNH flies: a second flight of the table with that setting reads the same.
  EXPECT_EQ(k.key->flight.settings.environment.qnh_hpa, 1003.0);
  EXPECT_EQ(k.key->answers[0].value, k.key->flight.instruments->evaluate_at(180.0).altimeter_ft);
  EXPECT_EQ(k.key->answers[0].value, k.key->answers[1].value);  // predicting 3:00 from 1:00
  EXPECT_EQ(k.key->answers[0].unit, "ft");
  EXPECT_EQ(k.key->answers[0].tolerance, 100.0);  // the practical test standards' altitude
}

TEST(AnswerKey, TheAltimeterOverReadsOnALowPressureDayLeftAtTheStandardSetting) {
  // 10 hPa less at sea level and the altimeter left at 1013.25: it reads about 280 ft (27 ft a
  // hPa) above the aircraft's height ("high to low, look out below").
  const auto altimeter = [](const std::string& settings) {
    const Lesson l =
        lesson_of(settings + "[[question]]\nat = \"4:00\"\nkind = \"reading\"\ninstrument = \"altimeter\"\n");
    return make_answer_key(l).key->answers[0].value;
  };
  const double standard = altimeter("[settings]\nqnh_hpa = 1013.25\nkollsman_hpa = 1013.25\n");
  const double low = altimeter("[settings]\nqnh_hpa = 1003.25\nkollsman_hpa = 1013.25\n");
  EXPECT_NEAR(low - standard, 277.0, 15.0);
}

TEST(AnswerKey, FailedSystemsAreThoseFailedByTheQuestionsTime) {
  const Lesson l = lesson_of(
      "[[fail]]\nsystem = \"pitot\"\nat = 100\n[[fail]]\nsystem = \"vacuum\"\nat = 200\n"
      "[[question]]\nat = 50\nkind = \"failed\"\n[[question]]\nat = 150\nkind = \"failed\"\n"
      "[[question]]\nat = 250\nkind = \"failed\"\n");
  const AnswerKeyResult k = make_answer_key(l);
  ASSERT_TRUE(k.key);
  EXPECT_TRUE(k.key->answers[0].systems.empty());
  EXPECT_EQ(k.key->answers[1].systems, std::vector<std::string>{"pitot"});
  EXPECT_EQ(k.key->answers[2].systems, (std::vector<std::string>{"vacuum", "pitot"}));
}

TEST(AnswerKey, AttitudeIsWhatTheAircraftDoesWhateverTheGyroShows) {
  // The vacuum fails on the runway: the attitude gyro spins down and wanders; the answer is
  // still the flight's: climbing at 2:00 (656 fpm), level in the turn at 5:30, right wing down.
  const Lesson l = lesson_of(
      "[[fail]]\nsystem = \"vacuum\"\nat = 0\n[[question]]\nat = \"2:00\"\nkind = \"attitude\"\n"
      "[[question]]\nat = \"5:30\"\nkind = \"attitude\"\n[[question]]\nat = \"7:40\"\n"
      "kind = \"attitude\"\n");
  const AnswerKeyResult k = make_answer_key(l);
  ASSERT_TRUE(k.key);
  EXPECT_EQ(k.key->answers[0].attitude, (std::array<std::string, 2>{"climbing", "wings-level"}));
  EXPECT_EQ(k.key->answers[1].attitude, (std::array<std::string, 2>{"level", "right"}));
  EXPECT_EQ(k.key->answers[2].attitude, (std::array<std::string, 2>{"level", "wings-level"}));
}

TEST(AnswerKey, IsTheSameOnEveryRun) {
  const std::string body = "[[question]]\nat = \"5:07.3\"\nkind = \"reading\"\ninstrument = \"compass\"\n";
  const double first = make_answer_key(lesson_of(body)).key->answers[0].value;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(make_answer_key(lesson_of(body)).key->answers[0].value, first);
}

TEST(AnswerKey, AQuestionPastTheFlightsEndIsAnErrorAtItsLine) {
  const AnswerKeyResult k = make_answer_key(lesson_of("[[question]]\nat = \"9:00\"\nkind = \"failed\"\n"));
  ASSERT_FALSE(k.key);
  ASSERT_EQ(k.diagnostics.size(), 1u);
  EXPECT_THAT(format_diagnostic(k.diagnostics[0]),
              HasSubstr("lesson.toml:3:1: error: question 1: at 9:00 is past the end of the flight (7:45)"));
}

TEST(AnswerKey, AMissingFlightNamesTheLessonAndTheFlight) {
  Lesson l = lesson_of("");
  l.flight_path = test::source_path("flights/no-such-flight.csv");
  const AnswerKeyResult k = make_answer_key(l);
  ASSERT_FALSE(k.key);
  ASSERT_GE(k.diagnostics.size(), 2u);
  EXPECT_THAT(format_diagnostic(k.diagnostics[0]), HasSubstr("lesson.toml:2:10: error: the lesson's flight"));
  EXPECT_THAT(format_diagnostic(k.diagnostics[1]), HasSubstr("no-such-flight.csv"));
}

}  // namespace
}  // namespace gyropanel::lesson
