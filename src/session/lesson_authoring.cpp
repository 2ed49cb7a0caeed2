// A question appended to a lesson file, and undone.
#include "gyropanel/session/lesson_authoring.hpp"

#include <cmath>

#include "gyropanel/document/atomic_file.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"

namespace gyropanel::session {

std::string question_block(const NewQuestion& q) {
  const double at = std::round(q.at_s * 10.0) / 10.0;
  std::string out = "[[question]]\nat = \"" + lesson::flight_time_text(at) + "\"\nkind = \"" +
                    lesson::question_kind_name(q.kind) + "\"\n";
  if (q.instrument) {
    out += "instrument = \"" + std::string(lesson::dial_name(q.instrument->dial)) + "\"\n";
    if (q.instrument->part != lesson::Part::Main && !lesson::part_names(q.instrument->dial).empty())
      out += "reading = \"" + std::string(lesson::part_name(q.instrument->part)) + "\"\n";
  }
  return out;
}

std::string with_question_appended(const std::string& bytes, const NewQuestion& q) {
  std::string out = bytes;
  if (!out.empty() && out.back() != '\n') out += '\n';
  if (!out.empty()) out += '\n';
  return out + question_block(q);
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

bool LessonEdits::add_question(const std::string& path, const NewQuestion& q, std::string* error) {
  const ReadResult now = read_whole_file(path, lesson::kMaxLessonFileBytes);
  if (!now.ok) {
    if (error) *error = now.message;
    return false;
  }
  if (!write(path, with_question_appended(now.bytes, q), error)) return false;
  before_.push_back(now.bytes);
  return true;
}

bool LessonEdits::undo(const std::string& path, std::string* error) {
  if (before_.empty()) return false;
  if (!write(path, before_.back(), error)) return false;
  before_.pop_back();
  return true;
}

}  // namespace gyropanel::session
