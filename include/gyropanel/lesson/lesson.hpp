#pragma once
// A lesson: a flight to replay, the panel a trainee sees (covered instruments, failures) and
// questions at moments of the flight whose answers the instrument model computes. Read from
// a TOML file beside its flight (lesson_reader.hpp); docs/lessons.md is the file's contract.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/lesson/lesson_instruments.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/real_instruments.hpp"

namespace gyropanel::lesson {

// Where something was written in the lesson file, for the messages about it.
struct SourcePlace {
  int line = 0, column = 0;
};

// Instruments covered from..to (flight time, s), as an instructor's suction-cup cover.
struct Cover {
  std::vector<LessonInstrument> instruments;
  double from_s = 0.0;
  std::optional<double> to_s;  // absent: to the end of the flight
  SourcePlace place;
};

enum class QuestionKind { Reading, Predict, Failed, Attitude, Choice };
const char* question_kind_name(QuestionKind kind);  // "reading", "predict", ...

struct Question {
  std::string id;  // the number in the file (1-based) unless the file gives one
  QuestionKind kind = QuestionKind::Reading;
  double at_s = 0.0;                           // the replay pauses here
  std::optional<double> when_s;                // predict: the moment whose reading is asked
  std::optional<LessonInstrument> instrument;  // reading, predict
  std::optional<double> tolerance;             // in the answer's unit; absent: the instrument's default
  std::vector<std::string> choices;            // choice
  int answer_choice = 0;                       // choice: 1-based
  std::string ask;                             // the text shown; "" = the kind's default
  std::string explain;                         // shown in the debrief
  double points = 1.0;
  SourcePlace place;
};

struct Lesson {
  std::string file;  // as named by the user
  std::string title, summary;
  std::string flight_file;   // as written in the lesson (relative to it)
  std::string flight_path;   // resolved against the lesson's folder
  SourcePlace flight_place;  // of the flight key, for the messages about the flight
  InstrumentMode mode = InstrumentMode::Real;
  SettingsOverride settings;  // [settings] and [[fail]] over the table's own
  std::vector<Cover> covers;
  std::vector<Question> questions;
};

// The question's text: the author's, or the kind's default for its instrument.
std::string question_text(const Question& q);

// Whether one of the lesson's covers is over the dial at flight time t_s (from <= t <= to).
bool is_covered_at(const Lesson& lesson, Dial dial, double t_s);

// Whether a path where a flight goes names a lesson instead: it ends in ".toml".
bool is_lesson_path(std::string_view path);

}  // namespace gyropanel::lesson
