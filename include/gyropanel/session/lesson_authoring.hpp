#pragma once
// The instructor's edits to a lesson file from the window: a `[[question]]` of any kind
// appended for a moment of the replay (the rest of the file kept byte for byte), checked
// before it is written, written atomically, checked again as `lesson check` checks the file
// (restored byte for byte if that fails), and undone by writing the bytes from before it back.
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/lesson/lesson.hpp"
#include "gyropanel/session/lesson_run.hpp"

namespace gyropanel::session {

// A choice question has this many choices, at least and at most.
inline constexpr std::size_t kMinChoices = 2, kMaxChoices = 6;

struct NewQuestion {
  double at_s = 0.0;  // written to a tenth of a second
  lesson::QuestionKind kind = lesson::QuestionKind::Reading;
  std::optional<lesson::LessonInstrument> instrument;  // reading, predict
  std::optional<double> when_s;                        // predict: written to a tenth of a second
  std::vector<std::string> choices;                    // choice
  int answer_choice = 0;                               // choice: 1-based; 0: none marked
  std::string ask;                                     // the question's text ("" = the kind's; choice: needed)
  std::string explain;                                 // shown in the debrief; "" = none
  std::optional<double> points;                        // absent: the default (1)
};

// Why q cannot be a question of a lesson whose flight lasts duration_s, for the dialog; ""
// when it can: at or when past the flight's end, when not after at, a choice question without
// its text, with fewer than 2 or more than 6 choices, an empty choice or no right answer
// marked, points not more than 0, text that is not UTF-8.
std::string question_problem(const NewQuestion& q, double duration_s);

// The `[[question]]` table's text, ending in a newline: only the keys given are written.
std::string question_block(const NewQuestion& q);
// The file's bytes with the block appended (after a blank line; a last line without its
// newline gets one first).
std::string with_question_appended(const std::string& bytes, const NewQuestion& q);

struct AddedQuestion {
  std::optional<LessonRun> run;     // the lesson read again with its key: set when it was added
  std::vector<std::string> errors;  // why it was not (the file then as it was)
};

// What the instructor is told once question i (the one added) is in: its number, its time and
// its answer key, e.g. "Question 9 added at 5:30: the compass will read 87 deg at 6:30 (+/- 10)".
std::string added_question_text(const LessonRun& run, std::size_t i);

// The lesson file's bytes before each edit, the newest last.
class LessonEdits {
 public:
  // Checks q (question_problem) and appends it to the file at path, atomically, then reads and
  // flies the lesson again as `lesson check` does; if that fails the file's bytes from before
  // are written back and the errors returned (FILE:LINE:COL, as lesson check prints them).
  AddedQuestion add_question(const std::string& path, const NewQuestion& q, double duration_s);
  bool can_undo() const { return !before_.empty(); }
  // Writes the bytes from before the last edit back. False with *error set.
  bool undo(const std::string& path, std::string* error);

 private:
  std::vector<std::string> before_;
};

}  // namespace gyropanel::session
