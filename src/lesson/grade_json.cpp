// The answer key's and the grade's JSON, shared by the command line and the window.
#include "gyropanel/lesson/grade_json.hpp"

#include <cmath>
#include <cstdio>

#include "gyropanel/model/number_text.hpp"

namespace gyropanel::lesson {

namespace {

std::string word_list(const std::vector<std::string>& words) {
  std::string out = "[";
  for (const std::string& w : words) out += (out.size() > 1 ? ", " : "") + json_string(w);
  return out + "]";
}

}  // namespace

std::string expected_json(const Question& q, const Answer& a) {
  switch (q.kind) {
    case QuestionKind::Failed: return word_list(a.systems);
    case QuestionKind::Attitude: return word_list(std::vector<std::string>(a.attitude.begin(), a.attitude.end()));
    default: return json_number(a.value);
  }
}

std::string given_json(const std::optional<GivenAnswer>& g) {
  if (!g) return "null";
  if (g->type == GivenAnswer::Type::Number) return json_number(g->number);
  if (g->type == GivenAnswer::Type::Text) return json_string(g->text);
  return word_list(g->words);
}

std::string grade_json_members(const Lesson& lesson, const AnswerKey& key, const Grade& grade) {
  std::string out = "\"title\": " + json_string(lesson.title) + ", \"score\": " + json_number(grade.score) +
                    ", \"max\": " + json_number(grade.max) + ", \"questions\": [";
  for (std::size_t i = 0; i < grade.questions.size(); ++i) {
    const QuestionGrade& g = grade.questions[i];
    out += std::string(i ? ", " : "") + "{\"id\": " + json_string(g.id) +
           ", \"correct\": " + (g.correct ? "true" : "false") +
           ", \"expected\": " + expected_json(lesson.questions[i], key.answers[i]) +
           ", \"given\": " + given_json(g.given) + ", \"points\": " + json_number(g.points) +
           ", \"max_points\": " + json_number(g.max_points) + "}";
  }
  return out + "]";
}

}  // namespace gyropanel::lesson
