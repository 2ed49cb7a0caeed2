// The answer key: the lesson's flight flown once, each answer read off the model.
#include "gyropanel/lesson/answer_key.hpp"

#include <cmath>
#include <cstdio>

#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::lesson {
namespace {

Diagnostic error_at(const Lesson& lesson, SourcePlace place, std::string message) {
  return {lesson.file, place.line, place.column, Severity::Error, std::move(message)};
}

// What needs the flight's length: every question and cover inside the flight.
void check_times(const Lesson& lesson, double duration_s, std::vector<Diagnostic>& out) {
  const std::string end = " is past the end of the flight (" + flight_time_text(duration_s) + ")";
  for (const Question& q : lesson.questions) {
    if (q.at_s > duration_s)
      out.push_back(error_at(lesson, q.place, "question " + q.id + ": at " + flight_time_text(q.at_s) + end));
    if (q.when_s && *q.when_s > duration_s)
      out.push_back(error_at(lesson, q.place, "question " + q.id + ": when " + flight_time_text(*q.when_s) + end));
  }
  for (const Cover& c : lesson.covers)
    if (c.from_s > duration_s)
      out.push_back(error_at(lesson, c.place, "cover: from " + flight_time_text(c.from_s) + end));
  if (lesson.settings.failures)
    for (const Failure& f : *lesson.settings.failures)
      if (f.from_s > duration_s)
        out.push_back(error_at(lesson, lesson.flight_place,
                               std::string(failure_name(f.kind)) + " fails at " + flight_time_text(f.from_s) + end));
}

std::optional<LessonFlight> fly(const Lesson& lesson, std::vector<Diagnostic>& out) {
  std::optional<FlightPlan> plan = lesson_flight_plan(lesson, out);
  if (!plan) return std::nullopt;
  LessonFlight flight;
  flight.settings = plan->settings;
  AircraftProfile profile = default_aircraft_profile();
  const RealInstrumentParams params = profile.instrument_params;
  flight.trajectory = std::make_shared<const Trajectory>(std::move(*plan), std::move(profile), SimOptions{});
  flight.instruments =
      std::make_shared<RealInstruments>(flight.trajectory, flight.settings.environment, params, lesson.mode);
  return flight;
}

}  // namespace

std::optional<FlightPlan> lesson_flight_plan(const Lesson& lesson, std::vector<Diagnostic>& out) {
  TableReadResult table = read_table_file(lesson.flight_path);
  if (!table.plan) {
    out.push_back(
        error_at(lesson, lesson.flight_place, "the lesson's flight " + lesson.flight_path + " cannot be flown:"));
    for (Diagnostic& d : table.diagnostics)
      if (d.severity == Severity::Error) out.push_back(std::move(d));
    return std::nullopt;
  }
  FlightPlan plan = std::move(*table.plan);
  plan.settings = lesson.settings.applied_to(plan.settings);
  bool bad = false;
  for (const EnvironmentProblem& p : validate_environment(plan.settings.environment))
    if (p.severity == Severity::Error) {
      out.push_back(error_at(lesson, lesson.flight_place, "settings: " + p.message));
      bad = true;
    }
  // A question, cover or failure past the end is an error wherever the lesson is flown.
  const std::size_t before = out.size();
  check_times(lesson, plan.total_duration_s(), out);
  if (bad || out.size() > before) return std::nullopt;
  return plan;
}

Answer answer_of(const Question& q, const LessonFlight& flight) {
  Answer a;
  switch (q.kind) {
    case QuestionKind::Reading:
    case QuestionKind::Predict: {
      const RealReadings r = flight.instruments->evaluate_at(q.kind == QuestionKind::Predict ? *q.when_s : q.at_s);
      a.value = indicated_value(*q.instrument, r);
      a.unit = unit_of(*q.instrument);
      a.tolerance = q.tolerance.value_or(default_tolerance(*q.instrument));
      a.on_circle = is_heading(*q.instrument);
      break;
    }
    case QuestionKind::Failed: {
      const FailureMask failed = active_failures(flight.settings.environment, q.at_s);
      for (FailureKind k : {FailureKind::Vacuum, FailureKind::Pitot, FailureKind::Static, FailureKind::Electrical})
        if (failed & failure_bit(k)) a.systems.emplace_back(failure_name(k));
      break;
    }
    case QuestionKind::Attitude: {
      // What the aircraft does, not what a gyro shows: the flight path's climb rate and the
      // aircraft's own bank (rolled in at a finite rate in the real model), on the circle: a
      // table's roll of 360 after a full roll is wings level.
      const double climb_fpm = units::mps_to_fpm(flight.trajectory->state_at(q.at_s).v_vert_mps);
      const double bank_deg = wrap_180(flight.instruments->evaluate_at(q.at_s).bank_deg);
      a.attitude[0] = climb_fpm > kLevelBandFpm ? "climbing" : climb_fpm < -kLevelBandFpm ? "descending" : "level";
      a.attitude[1] = bank_deg > kWingsLevelBandDeg ? "right" : bank_deg < -kWingsLevelBandDeg ? "left" : "wings-level";
      break;
    }
    case QuestionKind::Choice: a.value = q.answer_choice; break;
  }
  return a;
}

AnswerKeyResult make_answer_key(const Lesson& lesson) {
  AnswerKeyResult result;
  std::optional<LessonFlight> flight = fly(lesson, result.diagnostics);
  if (!flight) return result;
  if (has_errors(result.diagnostics)) return result;
  AnswerKey key;
  key.flight = std::move(*flight);
  for (const Question& q : lesson.questions) key.answers.push_back(answer_of(q, key.flight));
  result.key = std::move(key);
  return result;
}

}  // namespace gyropanel::lesson
