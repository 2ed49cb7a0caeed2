// The lesson file: what it holds when it is right, and a located message for each mistake.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyropanel/lesson/lesson_reader.hpp"

namespace gyropanel::lesson {
namespace {

using ::testing::HasSubstr;

const char* const kGood = R"(title = "Turns"
summary = "A turn"
flight = "../flights/standard-rate-360.csv"
instruments = "ideal"

[settings]
origin_lat_deg = 52.0
qnh_hpa = 1003

[[cover]]
instruments = ["attitude", "heading-indicator"]
from = "3:00"

[[fail]]
system = "vacuum"
at = "2:30"

[[question]]
at = "5:30"
kind = "reading"
instrument = "altimeter"
tolerance = 50
points = 2

[[question]]
id = "bank"
at = 200
kind = "predict"
when = "4:00"
instrument = "attitude"
reading = "bank"

[[question]]
at = "1:00"
kind = "choice"
choices = ["a", "b", "c"]
answer = 3
)";

LessonReadResult read(const std::string& text) { return read_lesson_text(text, "lessons/x.toml"); }

// The one message, as FILE:LINE:COL: error: ..., of a lesson that has exactly one mistake.
std::string only_error(const std::string& text) {
  const LessonReadResult r = read(text);
  EXPECT_FALSE(r.lesson);
  EXPECT_EQ(r.diagnostics.size(), 1u);
  return r.diagnostics.empty() ? "" : format_diagnostic(r.diagnostics.front());
}

std::string with_question(const std::string& question) {
  return "title = \"t\"\nflight = \"f.csv\"\n[[question]]\n" + question;
}

TEST(LessonReader, ReadsEveryPartOfAGoodLesson) {
  const LessonReadResult r = read(kGood);
  ASSERT_TRUE(r.lesson) << (r.diagnostics.empty() ? "" : format_diagnostic(r.diagnostics[0]));
  const Lesson& l = *r.lesson;
  EXPECT_EQ(l.title, "Turns");
  EXPECT_EQ(l.flight_path, "flights/standard-rate-360.csv");  // relative to the lesson's folder
  EXPECT_EQ(l.mode, InstrumentMode::Ideal);
  EXPECT_EQ(l.settings.origin_lat_deg, 52.0);
  EXPECT_EQ(l.settings.qnh_hpa, 1003.0);
  EXPECT_FALSE(l.settings.origin_lon_deg);  // not given: the table's own stays
  ASSERT_EQ(l.covers.size(), 1u);
  EXPECT_EQ(l.covers[0].from_s, 180.0);
  EXPECT_FALSE(l.covers[0].to_s);
  EXPECT_EQ(l.covers[0].instruments[1], (LessonInstrument{Dial::HeadingIndicator, Part::Main}));
  ASSERT_TRUE(l.settings.failures);
  EXPECT_EQ(l.settings.failures->front().kind, FailureKind::Vacuum);
  EXPECT_EQ(l.settings.failures->front().from_s, 150.0);
  ASSERT_EQ(l.questions.size(), 3u);
  EXPECT_EQ(l.questions[0].id, "1");
  EXPECT_EQ(l.questions[0].at_s, 330.0);
  EXPECT_EQ(l.questions[0].points, 2.0);
  EXPECT_EQ(l.questions[1].id, "bank");
  EXPECT_EQ(*l.questions[1].when_s, 240.0);
  EXPECT_EQ(*l.questions[1].instrument, (LessonInstrument{Dial::Attitude, Part::Bank}));
  EXPECT_EQ(l.questions[2].id, "3");  // its number in the file
  EXPECT_EQ(l.questions[2].answer_choice, 3);
  EXPECT_EQ(question_text(l.questions[0]), "What does the altimeter read?");
}

TEST(LessonReader, ReadsTimesAsSecondsOrMinutesAndSeconds) {
  EXPECT_EQ(parse_flight_time("5:30"), 330.0);
  EXPECT_EQ(parse_flight_time("1:02:03"), 3723.0);
  EXPECT_EQ(parse_flight_time("90"), 90.0);
  EXPECT_EQ(parse_flight_time("0:12.5"), 12.5);
  for (const char* bad : {"", "5:", ":30", "5:60", "1:2:3:4", "-3", "5.5:00", "abc", "1e3x"})
    EXPECT_FALSE(parse_flight_time(bad)) << bad;
}

TEST(LessonReader, ReportsATomlSyntaxErrorAtItsPlace) {
  EXPECT_THAT(only_error("title = \"t\"\nflight = \n"), HasSubstr("lessons/x.toml:2:"));
  EXPECT_THAT(only_error("title = \"t\"\nflight = \n"), HasSubstr("TOML syntax error"));
}

TEST(LessonReader, RefusesANonAsciiCharacterOutsideAStringBeforeTomlSeesIt) {
  EXPECT_THAT(only_error("title = \"Virages \xc3\xa0 cap\"\nflight = \"f.csv\"\nexpliqu\xc3\xa9 = 1\n"),
              HasSubstr("lessons/x.toml:1:18: error: a character beyond ASCII"));
}

TEST(LessonReader, SuggestsTheKeyAMisspeltKeyMeant) {
  EXPECT_EQ(only_error("title = \"t\"\nflight = \"f.csv\"\nsumary = \"s\"\n"),
            "lessons/x.toml:3:1: error: unknown key sumary; did you mean summary?");
  EXPECT_EQ(only_error(with_question("at = 1\nkind = \"failed\"\nexplian = \"x\"\n")),
            "lessons/x.toml:6:1: error: unknown key explian in [[question]]; did you mean explain?");
}

TEST(LessonReader, SuggestsTheInstrumentAMisspeltNameMeant) {
  EXPECT_EQ(only_error(with_question("at = 1\nkind = \"reading\"\ninstrument = \"altimter\"\n")),
            "lessons/x.toml:6:14: error: unknown instrument \"altimter\"; did you mean altimeter?");
  EXPECT_THAT(only_error(with_question("at = 1\nkind = \"reading\"\ninstrument = \"attitude\"\nreading = \"roll\"\n")),
              HasSubstr(":7:11: error: unknown reading \"roll\" of attitude"));
  EXPECT_THAT(only_error(with_question("at = 1\nkind = \"reading\"\ninstrument = \"pressure\"\n")),
              HasSubstr("pressure has no reading to ask for"));
}

TEST(LessonReader, RefusesAPredictionWhoseMomentIsNotAfterTheQuestion) {
  EXPECT_EQ(only_error(with_question("at = \"3:00\"\nkind = \"predict\"\ninstrument = \"vsi\"\nwhen = \"2:59\"\n")),
            "lessons/x.toml:7:8: error: when must be after at");
  EXPECT_THAT(only_error(with_question("at = \"3:00\"\nkind = \"predict\"\ninstrument = \"vsi\"\n")),
              HasSubstr("a predict question needs when"));
}

TEST(LessonReader, RefusesAChoiceOutOfRange) {
  EXPECT_EQ(only_error(with_question("at = 1\nkind = \"choice\"\nchoices = [\"a\", \"b\"]\nanswer = 3\n")),
            "lessons/x.toml:7:10: error: answer = 3 is out of range: there are 2 choices");
  EXPECT_THAT(only_error(with_question("at = 1\nkind = \"choice\"\nchoices = [\"a\"]\nanswer = 1\n")),
              HasSubstr("two or more"));
}

TEST(LessonReader, RefusesAnUnknownSystemKindOrSetting) {
  EXPECT_EQ(only_error("title = \"t\"\nflight = \"f.csv\"\n[[fail]]\nsystem = \"vaccum\"\n"),
            "lessons/x.toml:4:10: error: unknown system \"vaccum\"; did you mean vacuum?");
  EXPECT_THAT(only_error(with_question("at = 1\nkind = \"readng\"\n")),
              HasSubstr(":5:8: error: unknown kind \"readng\"; did you mean reading?"));
  EXPECT_THAT(only_error("title = \"t\"\nflight = \"f.csv\"\n[settings]\nqhn_hpa = 1000\n"),
              HasSubstr(":4:1: error: unknown setting qhn_hpa; did you mean qnh_hpa?"));
  // The table reader's range check, at the lesson's line (and its warning about the window).
  const LessonReadResult r = read("title = \"t\"\nflight = \"f.csv\"\n[settings]\nqnh_hpa = 5000\n");
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(format_diagnostic(r.diagnostics[0]), "lessons/x.toml:4: error: QNH 5000 hPa is outside 850 .. 1100 hPa");
}

TEST(LessonReader, RefusesKeysThatDoNotBelongToTheKind) {
  EXPECT_EQ(only_error(with_question("at = 1\nkind = \"failed\"\ntolerance = 3\n")),
            "lessons/x.toml:6:1: error: tolerance does not belong to a failed question");
}

TEST(LessonReader, RefusesBadTimesAndMissingParts) {
  EXPECT_THAT(only_error(with_question("at = \"5:75\"\nkind = \"failed\"\n")),
              HasSubstr(":4:6: error: at must be a flight time"));
  EXPECT_THAT(only_error(with_question("kind = \"failed\"\n")), HasSubstr("a question needs at ="));
  EXPECT_THAT(only_error("flight = \"f.csv\"\n"), HasSubstr("lessons/x.toml: error: missing title"));
}

TEST(LessonReader, RefusesTwoQuestionsWithOneId) {
  EXPECT_EQ(only_error(with_question("id = \"a\"\nat = 1\nkind = \"failed\"\n[[question]]\nid = \"a\"\nat = 2\n"
                                     "kind = \"failed\"\n")),
            "lessons/x.toml:8:6: error: question id \"a\" is already used by the question at line 3");
}

}  // namespace
}  // namespace gyropanel::lesson
