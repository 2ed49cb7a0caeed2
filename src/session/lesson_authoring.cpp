// A question appended to a lesson file, checked before and after, and undone.
#include "gyropanel/session/lesson_authoring.hpp"

#include <cmath>

#include "gyropanel/document/atomic_file.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/session/toml_text.hpp"

namespace gyropanel::session {

using lesson::QuestionKind;

namespace {

double tenths(double t_s) { return std::round(t_s * 10.0) / 10.0; }

bool blank(const std::string& text) { return text.find_first_not_of(" \t\r\n") == std::string::npos; }

std::string choice_problem(const NewQuestion& q) {
  if (blank(q.ask)) return "Type the question the choices answer.";
  if (q.choices.size() < kMinChoices) return "A choice question needs at least 2 choices.";
  if (q.choices.size() > kMaxChoices) return "A choice question has at most 6 choices.";
  for (std::size_t k = 0; k < q.choices.size(); ++k)
    if (blank(q.choices[k])) return "Choice " + std::to_string(k + 1) + " is empty.";
  if (q.answer_choice < 1 || q.answer_choice > int(q.choices.size())) return "Mark the right choice.";
  return "";
}

std::string time_problem(const NewQuestion& q, double duration_s) {
  const std::string end = " is past the end of the flight (" + lesson::flight_time_text(duration_s) + ").";
  const double at = tenths(q.at_s);
  if (!(at >= 0.0) || at > duration_s) return "The question's time " + lesson::flight_time_text(at) + end;
  if (q.kind != QuestionKind::Predict) return "";
  if (!q.when_s) return "Give the time the prediction is about (when).";
  const double when = tenths(*q.when_s);
  if (!(when > at))
    return "When (" + lesson::flight_time_text(when) + ") must be after the question's time (" +
           lesson::flight_time_text(at) + ").";
  if (when > duration_s) return "When " + lesson::flight_time_text(when) + end;
  return "";
}

}  // namespace

std::string question_problem(const NewQuestion& q, double duration_s) {
  if (std::string p = time_problem(q, duration_s); !p.empty()) return p;
  const bool dial = q.kind == QuestionKind::Reading || q.kind == QuestionKind::Predict;
  if (dial && (!q.instrument || !lesson::is_readable(*q.instrument))) return "Choose the instrument to read.";
  if (q.kind == QuestionKind::Choice)
    if (std::string p = choice_problem(q); !p.empty()) return p;
  if (q.points && !(std::isfinite(*q.points) && *q.points > 0.0)) return "Points must be a number more than 0.";
  bool text_ok = is_utf8(q.ask) && is_utf8(q.explain);
  for (const std::string& c : q.choices) text_ok = text_ok && is_utf8(c);
  return text_ok ? "" : "The text is not UTF-8.";
}

std::string question_block(const NewQuestion& q) {
  std::string out = "[[question]]\nat = \"" + lesson::flight_time_text(tenths(q.at_s)) + "\"\nkind = \"" +
                    lesson::question_kind_name(q.kind) + "\"\n";
  if (q.when_s) out += "when = \"" + lesson::flight_time_text(tenths(*q.when_s)) + "\"\n";
  if (q.instrument) {
    out += "instrument = \"" + std::string(lesson::dial_name(q.instrument->dial)) + "\"\n";
    if (q.instrument->part != lesson::Part::Main && !lesson::part_names(q.instrument->dial).empty())
      out += "reading = \"" + std::string(lesson::part_name(q.instrument->part)) + "\"\n";
  }
  if (!q.ask.empty()) out += "ask = " + toml_basic_string(q.ask) + "\n";
  if (q.kind == QuestionKind::Choice) {
    out += "choices = [";
    for (std::size_t k = 0; k < q.choices.size(); ++k) out += (k ? ", " : "") + toml_basic_string(q.choices[k]);
    out += "]\nanswer = " + std::to_string(q.answer_choice) + "\n";
  }
  if (!q.explain.empty()) out += "explain = " + toml_basic_string(q.explain) + "\n";
  if (q.points) out += "points = " + number_text(*q.points) + "\n";
  return out;
}

std::string with_question_appended(const std::string& bytes, const NewQuestion& q) {
  std::string out = bytes;
  if (!out.empty() && out.back() != '\n') out += '\n';
  if (!out.empty()) out += '\n';
  return out + question_block(q);
}

std::string added_question_text(const LessonRun& run, std::size_t i) {
  const lesson::Question& q = run.lesson().questions[i];
  const lesson::Answer& a = run.key().answers[i];
  const std::string head = "Question " + q.id + " added at " + lesson::flight_time_text(q.at_s) + ": ";
  const std::string value = number_text(a.value, 1) + " " + a.unit;
  const std::string tolerance = " (+/- " + number_text(a.tolerance) + ")";
  switch (q.kind) {
    case QuestionKind::Reading: return head + lesson::instrument_phrase(*q.instrument) + " reads " + value + tolerance;
    case QuestionKind::Predict:
      return head + lesson::instrument_phrase(*q.instrument) + " will read " + value + " at " +
             lesson::flight_time_text(*q.when_s) + tolerance;
    case QuestionKind::Failed: {
      std::string systems;
      for (const std::string& s : a.systems) systems += (systems.empty() ? "" : " and ") + s;
      return head + (systems.empty() ? "no system has failed by then" : "failed by then: " + systems);
    }
    case QuestionKind::Attitude: return head + "the aircraft is " + a.attitude[0] + ", " + a.attitude[1];
    case QuestionKind::Choice:
      return head + "the right answer is " + std::to_string(int(a.value)) + ", \"" +
             q.choices[std::size_t(a.value) - 1] + "\"";
  }
  return head;
}

namespace {

bool write(const std::string& path, const std::string& bytes, std::string* error) {
  SaveOptions options;
  options.keep_backup = false;  // the edit is undone from memory
  const SaveResult r = save_file_atomically(path, bytes, options);
  if (!r.ok && error) *error = r.message;
  return r.ok;
}

}  // namespace

AddedQuestion LessonEdits::add_question(const std::string& path, const NewQuestion& q, double duration_s) {
  AddedQuestion out;
  if (std::string problem = question_problem(q, duration_s); !problem.empty()) {
    out.errors.push_back(std::move(problem));
    return out;
  }
  const ReadResult now = read_whole_file(path, lesson::kMaxLessonFileBytes);
  std::string error;
  if (!now.ok || !write(path, with_question_appended(now.bytes, q), &error)) {
    out.errors.push_back(now.ok ? error : now.message);
    return out;
  }
  std::vector<Diagnostic> diagnostics;
  out.run = LessonRun::open(path, diagnostics);
  if (out.run) {
    before_.push_back(now.bytes);
    return out;
  }
  for (const Diagnostic& d : diagnostics)
    if (d.severity == Severity::Error) out.errors.push_back(format_diagnostic(d));
  if (!write(path, now.bytes, &error)) out.errors.push_back("and the file could not be put back as it was: " + error);
  return out;
}

bool LessonEdits::undo(const std::string& path, std::string* error) {
  if (before_.empty()) return false;
  if (!write(path, before_.back(), error)) return false;
  before_.pop_back();
  return true;
}

}  // namespace gyropanel::session
