// libFuzzer entry for the lesson file and the answers file: any bytes give located messages or
// a lesson, never a crash or a hang. The first byte picks the reader: 'A' the answers (JSON),
// anything else the lesson (TOML).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "gyropanel/lesson/grading.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"

namespace {

using namespace gyropanel;

void require(bool ok) {
  if (!ok) std::abort();  // libFuzzer saves the input that got here
}

void check_diagnostics(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics) require(d.line >= 0 && d.column >= 0 && !d.message.empty());
}

void check_lesson(std::string_view text) {
  const lesson::LessonReadResult r = lesson::read_lesson_text(text, "fuzz.toml");
  require(r.lesson.has_value() == !has_errors(r.diagnostics));
  check_diagnostics(r.diagnostics);
  if (!r.lesson) return;
  for (const lesson::Question& q : r.lesson->questions) {
    require(q.at_s >= 0.0 && q.points > 0.0);
    require(!q.when_s || *q.when_s > q.at_s);
    require(q.kind != lesson::QuestionKind::Choice ||
            (q.answer_choice >= 1 && q.answer_choice <= int(q.choices.size())));
    require(!lesson::question_text(q).empty());
  }
}

void check_answers(std::string_view text) {
  const lesson::AnswersReadResult r = lesson::read_answers_text(text, "fuzz.json");
  require(r.answers.has_value() == !has_errors(r.diagnostics));
  check_diagnostics(r.diagnostics);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] == 'A')
    check_answers(text);
  else
    check_lesson(text);
  return 0;
}
