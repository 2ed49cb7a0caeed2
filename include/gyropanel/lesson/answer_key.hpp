#pragma once
// The answer key of a lesson: its flight flown with the lesson's settings and failures, and
// each question's answer read off the instrument model at the question's time. The same on
// every machine and every run (the real instruments' fixed step, never a frame rate).
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/lesson/lesson.hpp"
#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/model/trajectory.hpp"

namespace gyropanel::lesson {

// The aircraft is "climbing" or "descending" beyond this vertical speed, else "level"; it is
// banked "left" or "right" beyond this bank, else "wings-level".
inline constexpr double kLevelBandFpm = 100.0;
inline constexpr double kWingsLevelBandDeg = 3.0;

struct Answer {
  double value = 0.0;                   // reading, predict: the indicated value; choice: the number
  std::string unit;                     // reading, predict
  double tolerance = 0.0;               // reading, predict
  bool on_circle = false;               // headings: compared on the circle
  std::vector<std::string> systems;     // failed: the systems failed by then ([] = none)
  std::array<std::string, 2> attitude;  // attitude: climbing|level|descending, left|wings-level|right
};

// The lesson's flight, flown as the lesson says.
struct LessonFlight {
  FlightSettings settings;  // the table's, with the lesson's over them
  std::shared_ptr<const Trajectory> trajectory;
  std::shared_ptr<RealInstruments> instruments;
};

struct AnswerKey {
  LessonFlight flight;
  std::vector<Answer> answers;  // one a question, in the lesson's order
};

struct AnswerKeyResult {
  std::optional<AnswerKey> key;  // set when there is no error
  std::vector<Diagnostic> diagnostics;
};

// The lesson's flight table with the lesson's settings and failures put over the table's own,
// checked: a flight that cannot be read names both files, settings out of range are errors at
// the lesson's flight line, a question, cover or failure past the flight's end is an error at
// its line. What make_answer_key flies, and what render, simulate, trace and
// export fly for a lesson.
std::optional<FlightPlan> lesson_flight_plan(const Lesson& lesson, std::vector<Diagnostic>& out);

// Flies the lesson's flight (errors about the flight file name both files; a question or a
// cover past the flight's end is an error at its line) and computes every answer.
AnswerKeyResult make_answer_key(const Lesson& lesson);

// The answer to one question on a flown flight.
Answer answer_of(const Question& question, const LessonFlight& flight);

}  // namespace gyropanel::lesson
