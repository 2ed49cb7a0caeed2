#pragma once
// A lesson being taken (docs/lessons.md, "In the window"), without a window: the lesson and its
// answer key, the answers given so far, the time the replay may not pass (the earliest
// unanswered question: no peeking), the question due at a replay time, the debrief's grade
// and the result file's text. The window is a thin layer over this; tests drive it directly.
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/lesson/answer_key.hpp"
#include "gyropanel/lesson/grading.hpp"
#include "gyropanel/lesson/lesson.hpp"
#include "gyropanel/model/diagnostic.hpp"

namespace gyropanel::session {

// The words a `failed` question's buttons give, and an `attitude` question's two rows.
const std::vector<std::string>& failed_choices();             // vacuum, pitot, static, electrical, none
const std::vector<std::string>& attitude_vertical_choices();  // climbing, level, descending
const std::vector<std::string>& attitude_bank_choices();      // left, wings-level, right

class LessonRun {
 public:
  // Reads the lesson at `path` and flies its answer key. nullopt, with the messages in `out`
  // (FILE:LINE:COL), when the lesson or its flight cannot be read.
  static std::optional<LessonRun> open(const std::string& path, std::vector<Diagnostic>& out);
  LessonRun(lesson::Lesson lesson, lesson::AnswerKey key, std::string file_bytes);

  const lesson::Lesson& lesson() const { return lesson_; }
  const lesson::AnswerKey& key() const { return key_; }
  const std::string& file_bytes() const { return bytes_; }
  const std::string& sha256() const { return sha256_; }
  double duration_s() const { return key_.flight.trajectory->duration_s(); }

  // The earliest unanswered question's time, which the replay may not pass; nullopt once every
  // question is answered.
  std::optional<double> limit_s() const;
  // The question to ask at replay time t_s: the earliest unanswered one, once t_s reaches it.
  std::optional<std::size_t> question_due(double t_s) const;
  // Records the answer to question i (once; a second answer is refused). False when the
  // answer's type is not the question's (a word for a reading, a choice out of range).
  bool answer(std::size_t i, lesson::GivenAnswer given);
  const std::optional<lesson::GivenAnswer>& given(std::size_t i) const { return given_[i]; }
  bool all_answered() const;
  // Every question answered and the replay at the flight's end: the debrief is shown.
  bool finished(double t_s) const { return all_answered() && t_s >= duration_s(); }
  // The answers graded (a question not answered is wrong).
  lesson::Grade grade() const;
  // The result file's text: the grade's JSON (`lesson grade --json`) with the date (UTC, ISO
  // 8601), the lesson file, its SHA-256 and the time taken.
  std::string result_json(const std::string& date_utc, double time_taken_s) const;
  // "<lesson file's stem>-<stamp>.json"
  std::string result_file_name(const std::string& utc_stamp) const;
  // Carries the answers of the questions `other` has with the same id and kind (the lesson
  // read again after the instructor added a question).
  void keep_answers_of(const LessonRun& other);

 private:
  lesson::Lesson lesson_;
  lesson::AnswerKey key_;
  std::string bytes_, sha256_;
  std::vector<std::optional<lesson::GivenAnswer>> given_;
};

}  // namespace gyropanel::session
