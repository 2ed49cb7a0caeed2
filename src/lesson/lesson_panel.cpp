// What a lesson does to the panel and to the command line: its covers at a time, and the
// path that names a lesson where a flight goes.
#include <algorithm>
#include <cctype>

#include "gyropanel/lesson/lesson.hpp"

namespace gyropanel::lesson {

bool is_covered_at(const Lesson& lesson, Dial dial, double t_s) {
  return std::any_of(lesson.covers.begin(), lesson.covers.end(), [&](const Cover& c) {
    const bool named = std::any_of(c.instruments.begin(), c.instruments.end(),
                                   [&](const LessonInstrument& i) { return i.dial == dial; });
    return named && t_s >= c.from_s && (!c.to_s || t_s <= *c.to_s);
  });
}

bool is_lesson_path(std::string_view path) {
  constexpr std::string_view kSuffix = ".toml";
  if (path.size() <= kSuffix.size()) return false;
  const std::string_view end = path.substr(path.size() - kSuffix.size());
  return std::equal(end.begin(), end.end(), kSuffix.begin(),
                    [](char a, char b) { return std::tolower((unsigned char)a) == b; });
}

}  // namespace gyropanel::lesson
