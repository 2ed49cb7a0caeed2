#pragma once
// A trainee's answers (ANSWERS.json, docs/lessons.md) read with their positions, and graded
// against the answer key.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/lesson/answer_key.hpp"
#include "gyropanel/lesson/lesson.hpp"
#include "gyropanel/model/diagnostic.hpp"

namespace gyropanel::lesson {

inline constexpr std::size_t kMaxAnswersFileBytes = std::size_t(1) << 20;

struct GivenAnswer {
  enum class Type { Number, Text, Words };
  std::string id;
  Type type = Type::Number;
  double number = 0.0;
  std::string text;
  std::vector<std::string> words;
  SourcePlace place;  // of the value
};

struct AnswersReadResult {
  std::optional<std::vector<GivenAnswer>> answers;  // set when there is no error
  std::vector<Diagnostic> diagnostics;
};
// {"answers": [{"id": "1", "value": 1650}, {"id": "2", "value": "vacuum"}, ...]}
AnswersReadResult read_answers_text(std::string_view text, const std::string& file_name);
AnswersReadResult read_answers_file(const std::string& path);

struct QuestionGrade {
  std::string id;
  bool correct = false;
  double points = 0.0;  // earned
  double max_points = 0.0;
  std::optional<GivenAnswer> given;  // absent: not answered (wrong)
};

struct Grade {
  double score = 0.0, max = 0.0;
  std::vector<QuestionGrade> questions;  // in the lesson's order
};

struct GradeResult {
  std::optional<Grade> grade;  // set when there is no error
  std::vector<Diagnostic> diagnostics;
};

// An answer of the wrong type for its question (a word for a reading, a choice out of range),
// or for a question the lesson has not, is an error in the answers file, not a wrong answer.
GradeResult grade_answers(const Lesson& lesson, const AnswerKey& key, const std::vector<GivenAnswer>& answers,
                          const std::string& answers_file);

// Whether a number is within tolerance of the key (headings on the circle: 359 and 1 are 2 apart).
bool within_tolerance(double given, const Answer& key);

}  // namespace gyropanel::lesson
