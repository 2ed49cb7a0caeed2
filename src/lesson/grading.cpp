// The answers file read and graded.
#include "gyropanel/lesson/grading.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gyropanel/lesson/json_reader.hpp"
#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/number_text.hpp"

namespace gyropanel::lesson {
namespace {

Diagnostic answers_error_at(const std::string& file, int line, int column, std::string message) {
  return {file, line, column, Severity::Error, std::move(message)};
}

std::optional<GivenAnswer> given_of(const json::Value& entry, std::size_t index, const std::string& file,
                                    std::vector<Diagnostic>& out) {
  const std::string which = "answers[" + std::to_string(index) + "]";
  if (entry.type != json::Value::Type::Object) {
    out.push_back(
        answers_error_at(file, entry.line, entry.column, which + " must be an object {\"id\": ..., \"value\": ...}"));
    return std::nullopt;
  }
  for (const auto& [key, v] : entry.members)
    if (key != "id" && key != "value")
      out.push_back(answers_error_at(file, v.line, v.column,
                                     "unknown key \"" + key + "\" in " + which + " (expected id and value)"));
  const json::Value* id = entry.member("id");
  const json::Value* value = entry.member("value");
  GivenAnswer g;
  if (id && id->type == json::Value::Type::String)
    g.id = id->string;
  else if (id && id->type == json::Value::Type::Number && id->is_integer)
    g.id = number_text(id->number);
  else
    out.push_back(answers_error_at(file, (id ? id : &entry)->line, (id ? id : &entry)->column,
                                   which + " needs an \"id\" (a string)"));
  if (!value) {
    out.push_back(answers_error_at(file, entry.line, entry.column, which + " needs a \"value\""));
    return std::nullopt;
  }
  g.place = {value->line, value->column};
  if (value->type == json::Value::Type::Number) {
    g.number = value->number;
  } else if (value->type == json::Value::Type::String) {
    g.type = GivenAnswer::Type::Text;
    g.text = value->string;
  } else if (value->type == json::Value::Type::Array &&
             std::all_of(value->items.begin(), value->items.end(),
                         [](const json::Value& w) { return w.type == json::Value::Type::String; })) {
    g.type = GivenAnswer::Type::Words;
    for (const json::Value& w : value->items) g.words.push_back(w.string);
  } else {
    out.push_back(answers_error_at(file, value->line, value->column,
                                   which + "'s value must be a number, a string or a list of strings"));
    return std::nullopt;
  }
  return g;
}

// Why a given answer cannot be an answer to the question, or "" if it can.
std::string type_problem(const Question& q, const GivenAnswer& g) {
  switch (q.kind) {
    case QuestionKind::Reading:
    case QuestionKind::Predict:
      if (g.type != GivenAnswer::Type::Number) return std::string("a number (") + unit_of(*q.instrument) + ")";
      return "";
    case QuestionKind::Failed:
      if (g.type != GivenAnswer::Type::Text || (g.text != "none" && !parse_failure_name(g.text)))
        return "one of \"vacuum\", \"pitot\", \"static\", \"electrical\" or \"none\"";
      return "";
    case QuestionKind::Attitude: {
      const auto one_of = [&](std::initializer_list<const char*> words) {
        return std::count_if(g.words.begin(), g.words.end(), [&](const std::string& w) {
                 return std::find_if(words.begin(), words.end(), [&](const char* x) { return w == x; }) != words.end();
               }) == 1;
      };
      if (g.type != GivenAnswer::Type::Words || g.words.size() != 2 || !one_of({"climbing", "level", "descending"}) ||
          !one_of({"left", "wings-level", "right"}))
        return "[\"climbing\" | \"level\" | \"descending\", \"left\" | \"wings-level\" | \"right\"]";
      return "";
    }
    case QuestionKind::Choice:
      if (g.type != GivenAnswer::Type::Number || g.number != std::floor(g.number) || g.number < 1 ||
          g.number > double(q.choices.size()))
        return "a choice from 1 to " + std::to_string(q.choices.size());
      return "";
  }
  return "";
}

bool is_correct(const Question& q, const Answer& key, const GivenAnswer& g) {
  switch (q.kind) {
    case QuestionKind::Reading:
    case QuestionKind::Predict: return within_tolerance(g.number, key);
    case QuestionKind::Failed:
      if (g.text == "none") return key.systems.empty();
      return std::find(key.systems.begin(), key.systems.end(), g.text) != key.systems.end();
    case QuestionKind::Attitude:
      return std::find(g.words.begin(), g.words.end(), key.attitude[0]) != g.words.end() &&
             std::find(g.words.begin(), g.words.end(), key.attitude[1]) != g.words.end();
    case QuestionKind::Choice: return g.number == key.value;
  }
  return false;
}

std::string read_small_file(const std::string& path, std::size_t limit, std::string& error) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) {
    error = "cannot read the answers: " + ec.message();
    return {};
  }
  if (size > limit) {
    error = "the answers file is larger than " + std::to_string(limit >> 20) + " MiB";
    return {};
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) error = "cannot read the answers";
  return text.str();
}

}  // namespace

bool within_tolerance(double given, const Answer& key) {
  if (!std::isfinite(given)) return false;
  const double off = key.on_circle ? std::abs(wrap_180(given - key.value)) : std::abs(given - key.value);
  return off <= key.tolerance;
}

AnswersReadResult read_answers_text(std::string_view text, const std::string& file_name) {
  AnswersReadResult result;
  json::ParseError e;
  const std::optional<json::Value> doc = json::parse(text, e);
  if (!doc) {
    result.diagnostics.push_back(answers_error_at(file_name, e.line, e.column, "JSON syntax error: " + e.message));
    return result;
  }
  const json::Value* list = doc->type == json::Value::Type::Object ? doc->member("answers") : nullptr;
  if (!list || list->type != json::Value::Type::Array) {
    result.diagnostics.push_back(answers_error_at(file_name, (list ? list : &*doc)->line, (list ? list : &*doc)->column,
                                                  "expected {\"answers\": [{\"id\": \"1\", \"value\": ...}, ...]}"));
    return result;
  }
  std::vector<GivenAnswer> answers;
  for (std::size_t i = 0; i < list->items.size(); ++i)
    if (auto g = given_of(list->items[i], i, file_name, result.diagnostics)) answers.push_back(std::move(*g));
  if (!has_errors(result.diagnostics)) result.answers = std::move(answers);
  return result;
}

AnswersReadResult read_answers_file(const std::string& path) {
  std::string error;
  const std::string text = read_small_file(path, kMaxAnswersFileBytes, error);
  if (!error.empty()) {
    AnswersReadResult result;
    result.diagnostics.push_back(answers_error_at(path, 0, 0, error));
    return result;
  }
  return read_answers_text(text, path);
}

GradeResult grade_answers(const Lesson& lesson, const AnswerKey& key, const std::vector<GivenAnswer>& answers,
                          const std::string& answers_file) {
  GradeResult result;
  Grade grade;
  std::vector<const GivenAnswer*> by_question(lesson.questions.size(), nullptr);
  for (const GivenAnswer& g : answers) {
    const auto q =
        std::find_if(lesson.questions.begin(), lesson.questions.end(), [&](const Question& x) { return x.id == g.id; });
    const std::size_t i = std::size_t(q - lesson.questions.begin());
    if (q == lesson.questions.end())
      result.diagnostics.push_back(
          answers_error_at(answers_file, g.place.line, g.place.column, "the lesson has no question \"" + g.id + "\""));
    else if (by_question[i])
      result.diagnostics.push_back(
          answers_error_at(answers_file, g.place.line, g.place.column, "question \"" + g.id + "\" is answered twice"));
    else if (const std::string want = type_problem(*q, g); !want.empty())
      result.diagnostics.push_back(answers_error_at(
          answers_file, g.place.line, g.place.column,
          "the answer to question \"" + g.id + "\" (" + question_kind_name(q->kind) + ") must be " + want));
    else
      by_question[i] = &g;
  }
  if (has_errors(result.diagnostics)) return result;
  for (std::size_t i = 0; i < lesson.questions.size(); ++i) {
    const Question& q = lesson.questions[i];
    QuestionGrade qg{q.id, false, 0.0, q.points, std::nullopt};
    if (by_question[i]) {
      qg.given = *by_question[i];
      qg.correct = is_correct(q, key.answers[i], *by_question[i]);
    }
    qg.points = qg.correct ? q.points : 0.0;
    grade.score += qg.points;
    grade.max += q.points;
    grade.questions.push_back(std::move(qg));
  }
  result.grade = std::move(grade);
  return result;
}

}  // namespace gyropanel::lesson
