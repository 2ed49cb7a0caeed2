// The answer key's and the grade's JSON, shared by the command line and the window.
#include "gyropanel/lesson/grade_json.hpp"

#include <cmath>
#include <cstdio>

#include "gyropanel/model/number_text.hpp"

namespace gyropanel::lesson {

std::string json_quoted(std::string_view text) {
  std::string out = "\"";
  for (const unsigned char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += char(c);
        }
    }
  }
  return out + "\"";
}

std::string json_number_text(double value) { return std::isfinite(value) ? number_text(value) : "null"; }

namespace {

std::string word_list(const std::vector<std::string>& words) {
  std::string out = "[";
  for (const std::string& w : words) out += (out.size() > 1 ? ", " : "") + json_quoted(w);
  return out + "]";
}

}  // namespace

std::string expected_json(const Question& q, const Answer& a) {
  switch (q.kind) {
    case QuestionKind::Failed: return word_list(a.systems);
    case QuestionKind::Attitude: return word_list(std::vector<std::string>(a.attitude.begin(), a.attitude.end()));
    default: return json_number_text(a.value);
  }
}

std::string given_json(const std::optional<GivenAnswer>& g) {
  if (!g) return "null";
  if (g->type == GivenAnswer::Type::Number) return json_number_text(g->number);
  if (g->type == GivenAnswer::Type::Text) return json_quoted(g->text);
  return word_list(g->words);
}

std::string grade_json_members(const Lesson& lesson, const AnswerKey& key, const Grade& grade) {
  std::string out = "\"title\": " + json_quoted(lesson.title) + ", \"score\": " + json_number_text(grade.score) +
                    ", \"max\": " + json_number_text(grade.max) + ", \"questions\": [";
  for (std::size_t i = 0; i < grade.questions.size(); ++i) {
    const QuestionGrade& g = grade.questions[i];
    out += std::string(i ? ", " : "") + "{\"id\": " + json_quoted(g.id) +
           ", \"correct\": " + (g.correct ? "true" : "false") +
           ", \"expected\": " + expected_json(lesson.questions[i], key.answers[i]) +
           ", \"given\": " + given_json(g.given) + ", \"points\": " + json_number_text(g.points) +
           ", \"max_points\": " + json_number_text(g.max_points) + "}";
  }
  return out + "]";
}

}  // namespace gyropanel::lesson
