#pragma once
// Reads a lesson file (TOML, docs/lessons.md). Every problem is a FILE:LINE:COL diagnostic:
// TOML syntax, unknown keys and instruments (with "did you mean"), bad times, kinds and
// systems, a choice out of range, `when` before `at`. What needs the flight (its file, its
// length) is checked when the answer key is made (answer_key.hpp).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/lesson/lesson.hpp"
#include "gyropanel/model/diagnostic.hpp"

namespace gyropanel::lesson {

// Lesson files are small; a larger one is refused rather than read.
inline constexpr std::size_t kMaxLessonFileBytes = std::size_t(1) << 20;

struct LessonReadResult {
  std::optional<Lesson> lesson;  // set when there is no error
  std::vector<Diagnostic> diagnostics;
};

LessonReadResult read_lesson_text(std::string_view text, const std::string& file_name);
LessonReadResult read_lesson_file(const std::string& path);

// "5:30", "1:02:03", "90" or "12.5" (seconds) as seconds; nullopt if it is none of these.
std::optional<double> parse_flight_time(std::string_view text);
// A flight time as the messages write it: "5:30", "0:12.5", "75:00".
std::string flight_time_text(double t_s);

}  // namespace gyropanel::lesson
