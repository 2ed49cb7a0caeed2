#pragma once
// The instructor's edits to a lesson file from the window: a `[[question]]` appended for a
// moment of the replay (the rest of the file kept byte for byte), written atomically, and
// undone by writing the bytes from before it back.
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/lesson/lesson.hpp"

namespace gyropanel::session {

struct NewQuestion {
  double at_s = 0.0;  // written to a tenth of a second
  lesson::QuestionKind kind = lesson::QuestionKind::Reading;
  std::optional<lesson::LessonInstrument> instrument;  // reading
};

// The `[[question]]` table's text, ending in a newline.
std::string question_block(const NewQuestion& q);
// The file's bytes with the block appended (after a blank line; a last line without its
// newline gets one first).
std::string with_question_appended(const std::string& bytes, const NewQuestion& q);

// The lesson file's bytes before each edit, the newest last.
class LessonEdits {
 public:
  // Appends q to the file at path, atomically. False with *error set (naming the file).
  bool add_question(const std::string& path, const NewQuestion& q, std::string* error);
  bool can_undo() const { return !before_.empty(); }
  // Writes the bytes from before the last edit back. False with *error set.
  bool undo(const std::string& path, std::string* error);

 private:
  std::vector<std::string> before_;
};

}  // namespace gyropanel::session
