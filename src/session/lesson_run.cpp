// A lesson being taken: its answers, the time the replay may not pass, its grade and result.
#include "gyropanel/session/lesson_run.hpp"

#include <algorithm>
#include <filesystem>

#include "gyropanel/document/atomic_file.hpp"
#include "gyropanel/lesson/grade_json.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/session/sha256.hpp"

namespace gyropanel::session {

using lesson::GivenAnswer;
using lesson::QuestionKind;

const std::vector<std::string>& failed_choices() {
  static const std::vector<std::string> words{"vacuum", "pitot", "static", "electrical", "none"};
  return words;
}
const std::vector<std::string>& attitude_vertical_choices() {
  static const std::vector<std::string> words{"climbing", "level", "descending"};
  return words;
}
const std::vector<std::string>& attitude_bank_choices() {
  static const std::vector<std::string> words{"left", "wings-level", "right"};
  return words;
}

std::optional<LessonRun> LessonRun::open(const std::string& path, std::vector<Diagnostic>& out) {
  const ReadResult bytes = read_whole_file(path, lesson::kMaxLessonFileBytes);
  if (!bytes.ok) {
    out.push_back(Diagnostic{path, 0, 0, Severity::Error, bytes.message});
    return std::nullopt;
  }
  lesson::LessonReadResult read = lesson::read_lesson_text(bytes.bytes, path);
  out.insert(out.end(), read.diagnostics.begin(), read.diagnostics.end());
  if (!read.lesson) return std::nullopt;
  lesson::AnswerKeyResult key = lesson::make_answer_key(*read.lesson);
  out.insert(out.end(), key.diagnostics.begin(), key.diagnostics.end());
  if (!key.key) return std::nullopt;
  return LessonRun(std::move(*read.lesson), std::move(*key.key), bytes.bytes);
}

LessonRun::LessonRun(lesson::Lesson lesson, lesson::AnswerKey key, std::string file_bytes)
    : lesson_(std::move(lesson)), key_(std::move(key)), bytes_(std::move(file_bytes)), sha256_(sha256_hex(bytes_)) {
  given_.resize(lesson_.questions.size());
}

std::optional<double> LessonRun::limit_s() const {
  std::optional<double> limit;
  for (std::size_t i = 0; i < lesson_.questions.size(); ++i)
    if (!given_[i] && (!limit || lesson_.questions[i].at_s < *limit)) limit = lesson_.questions[i].at_s;
  return limit;
}

std::optional<std::size_t> LessonRun::question_due(double t_s) const {
  std::optional<std::size_t> due;
  for (std::size_t i = 0; i < lesson_.questions.size(); ++i) {
    const double at = lesson_.questions[i].at_s;
    if (!given_[i] && t_s >= at && (!due || at < lesson_.questions[*due].at_s)) due = i;
  }
  return due;
}

namespace {

bool is_word_of(const std::string& word, const std::vector<std::string>& words) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

bool fits(const lesson::Question& q, const GivenAnswer& g) {
  switch (q.kind) {
    case QuestionKind::Reading:
    case QuestionKind::Predict: return g.type == GivenAnswer::Type::Number;
    case QuestionKind::Choice:
      return g.type == GivenAnswer::Type::Number && g.number >= 1 && g.number <= double(q.choices.size()) &&
             g.number == double(int(g.number));
    case QuestionKind::Failed: return g.type == GivenAnswer::Type::Text && is_word_of(g.text, failed_choices());
    case QuestionKind::Attitude:
      return g.type == GivenAnswer::Type::Words && g.words.size() == 2 &&
             is_word_of(g.words[0], attitude_vertical_choices()) && is_word_of(g.words[1], attitude_bank_choices());
  }
  return false;
}

}  // namespace

bool LessonRun::answer(std::size_t i, GivenAnswer given) {
  if (i >= given_.size() || given_[i] || !fits(lesson_.questions[i], given)) return false;
  given.id = lesson_.questions[i].id;
  given_[i] = std::move(given);
  return true;
}

bool LessonRun::all_answered() const {
  return std::all_of(given_.begin(), given_.end(), [](const auto& g) { return g.has_value(); });
}

lesson::Grade LessonRun::grade() const {
  std::vector<GivenAnswer> answers;
  for (const auto& g : given_)
    if (g) answers.push_back(*g);
  lesson::GradeResult r = lesson::grade_answers(lesson_, key_, answers, lesson_.file);
  return r.grade ? std::move(*r.grade) : lesson::Grade{};  // answer() admits only what grades
}

std::string LessonRun::result_json(const std::string& date_utc, double time_taken_s) const {
  const std::string file = std::filesystem::absolute(lesson_.file).lexically_normal().string();
  std::string out(1, '{');
  out += lesson::grade_json_members(lesson_, key_, grade());
  out += ", \"date\": " + json_string(date_utc);
  out += ", \"lesson\": " + json_string(file);
  out += ", \"lesson_sha256\": " + json_string(sha256_);
  out += ", \"time_taken_s\": " + json_number(time_taken_s);
  out += "}\n";
  return out;
}

std::string LessonRun::result_file_name(const std::string& utc_stamp) const {
  return std::filesystem::path(lesson_.file).stem().string() + "-" + utc_stamp + ".json";
}

void LessonRun::keep_answers_of(const LessonRun& other) {
  for (std::size_t i = 0; i < lesson_.questions.size(); ++i)
    for (std::size_t j = 0; j < other.lesson_.questions.size(); ++j)
      if (other.given_[j] && other.lesson_.questions[j].id == lesson_.questions[i].id &&
          other.lesson_.questions[j].kind == lesson_.questions[i].kind)
        given_[i] = other.given_[j];
}

}  // namespace gyropanel::session
