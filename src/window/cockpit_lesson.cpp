// The cockpit's side of a lesson (docs/lessons.md, "In the window"): opening one, the replay
// held at each unanswered question, the answers, the debrief and the result file, the
// instructor's added questions and covers, and the panel's data with all of these. The flow
// itself is session::LessonRun; this file puts it on the window's replay and panel.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/render/lesson_panel.hpp"
#include "gyropanel/window/cockpit.hpp"

namespace gyropanel::window {

namespace {

std::vector<std::string> diagnostic_lines(const std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> lines;
  for (const Diagnostic& d : diagnostics)
    if (d.severity == Severity::Error) lines.push_back(format_diagnostic(d));
  return lines;
}

std::vector<double> sample_times(const Trajectory& t) {
  std::vector<double> times;
  times.reserve(t.samples().size());
  for (const Sample& s : t.samples()) times.push_back(s.t_s);
  return times;
}

// The panel flies the lesson's own flight (its settings, failures and instrument model): the
// very trajectory and instruments the answer key was read from.
void fly_lesson(Replay& replay, const session::LessonRun& run, bool from_start) {
  const double t = replay.clock.time();
  if (!replay.session) replay.session.emplace();
  replay.session->source = std::filesystem::path(run.lesson().file).filename().string();
  replay.session->trajectory = run.key().flight.trajectory;
  replay.session->instruments = run.key().flight.instruments;
  replay.session->views = nullptr;
  replay.session->preview = false;
  replay.clock.set_limit(std::nullopt);
  replay.clock.reset(run.duration_s(), sample_times(*run.key().flight.trajectory));
  replay.clock.set_limit(run.limit_s());
  if (!from_start) replay.clock.seek(t);
}

}  // namespace

void LessonPane::clear_answer_box() {
  asking.reset();
  number_text.clear();
  answer_error.clear();
  vertical = bank = -1;
}

bool Cockpit::open_lesson(const std::string& path) {
  std::vector<Diagnostic> diagnostics;
  std::optional<session::LessonRun> run = session::LessonRun::open(path, diagnostics);
  if (!run) {
    dialogs.show_error("Cannot open the lesson " + path, diagnostic_lines(diagnostics));
    return false;
  }
  if (!lesson_pane.run) lesson_pane.before = replay.session;
  replay.recompute.cancel();  // knobs of the flight before: not for the lesson's instruments
  replay.heading_turns.clear();
  lesson_pane.run = std::move(run);
  lesson_pane.edits = {};
  lesson_pane.clear_answer_box();
  lesson_pane.debrief = false;
  lesson_pane.reviewing.reset();
  lesson_pane.result_path.clear();
  lesson_pane.result_json.clear();
  lesson_pane.started = std::chrono::steady_clock::now();
  fly_lesson(replay, *lesson_pane.run, true);
  replay.clock.play();
  editor_pane.set_status("Lesson: " + lesson_pane.run->lesson().title);
  return true;
}

void Cockpit::close_lesson() {
  if (!lesson_pane.run) return;
  lesson_pane.run.reset();
  lesson_pane.clear_answer_box();
  lesson_pane.debrief = false;
  lesson_pane.reviewing.reset();
  replay.clock.set_limit(std::nullopt);
  if (lesson_pane.before) {
    replay.session = std::move(lesson_pane.before);
    replay.clock.reset(replay.session->duration_s(), sample_times(*replay.session->trajectory));
  }
  lesson_pane.before.reset();
}

namespace {

// The result in $XDG_DATA_HOME/gyropanel/results/, or the box that asks for another place.
void save_result(Cockpit& app) {
  LessonPane& lp = app.lesson_pane;
  const auto now_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count();
  const double taken_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - lp.started).count();
  lp.result_json = lp.run->result_json(session::utc_date(now_ms), std::round(taken_s * 10.0) / 10.0);
  const std::string name = lp.run->result_file_name(session::utc_stamp(now_ms));
  const std::string dir = session::results_dir();
  const session::ResultWrite w = dir.empty()
                                     ? session::ResultWrite{false, name, "neither XDG_DATA_HOME nor HOME is set"}
                                     : session::write_result(dir + "/" + name, lp.result_json);
  if (w.ok) {
    lp.result_path = w.path;
    lp.recent_read = false;
    app.editor_pane.set_status("Result saved to " + w.path);
    return;
  }
  lp.save_box.requested = true;
  lp.save_box.error = "The result could not be saved: " + w.message;
  const char* home = std::getenv("HOME");
  lp.save_box.path = (home && *home ? std::string(home) + "/" : std::string()) + name;
}

}  // namespace

void Cockpit::update_lesson() {
  LessonPane& lp = lesson_pane;
  if (!lp.run) return;
  replay.clock.set_limit(lp.run->limit_s());
  const std::optional<std::size_t> due = lp.run->question_due(replay.clock.time());
  if (due != lp.asking) {
    lp.clear_answer_box();
    lp.asking = due;
    lp.focus_answer = due.has_value();
  }
  if (due) replay.clock.pause();
  if (!lp.debrief && lp.run->finished(replay.clock.time())) {
    lp.debrief = true;
    replay.clock.pause();
    save_result(*this);
  }
}

bool Cockpit::answer_question(lesson::GivenAnswer given) {
  LessonPane& lp = lesson_pane;
  if (!lp.run || !lp.asking) return false;
  if (!lp.run->answer(*lp.asking, std::move(given))) {
    lp.answer_error = "That is not an answer to this question";
    return false;
  }
  lp.clear_answer_box();
  replay.clock.set_limit(lp.run->limit_s());
  replay.clock.play();
  return true;
}

void Cockpit::review_question(std::size_t i) {
  if (!lesson_pane.run || !lesson_pane.debrief || i >= lesson_pane.run->lesson().questions.size()) return;
  lesson_pane.reviewing = i;
  replay.clock.pause();
  replay.clock.seek(lesson_pane.run->lesson().questions[i].at_s);
}

bool Cockpit::save_result_to(const std::string& path) {
  const session::ResultWrite w = session::write_result(path, lesson_pane.result_json);
  if (!w.ok) {
    lesson_pane.save_box.error = w.message;
    return false;
  }
  lesson_pane.result_path = w.path;
  lesson_pane.save_box.error.clear();
  editor_pane.set_status("Result saved to " + w.path);
  return true;
}

namespace {

// The lesson read again after its file changed: the answers given so far kept.
void take_run(Cockpit& app, session::LessonRun run) {
  LessonPane& lp = app.lesson_pane;
  run.keep_answers_of(*lp.run);
  lp.run = std::move(run);
  lp.clear_answer_box();
  fly_lesson(app.replay, *lp.run, false);
}

}  // namespace

bool Cockpit::add_question_here(const session::NewQuestion& q) {
  LessonPane& lp = lesson_pane;
  if (!lp.run) return false;
  session::AddedQuestion added = lp.edits.add_question(lp.run->lesson().file, q, lp.run->duration_s());
  if (!added.run) {  // the file as it was: nothing half done is left
    lp.author.error.clear();
    for (const std::string& line : added.errors) lp.author.error += (lp.author.error.empty() ? "" : "\n") + line;
    return false;
  }
  take_run(*this, std::move(*added.run));
  lp.author.error.clear();
  lp.author.added = session::added_question_text(*lp.run, lp.run->lesson().questions.size() - 1);
  editor_pane.set_status(lp.author.added + " (Ctrl+Z takes it out)");
  return true;
}

bool Cockpit::undo_lesson_edit() {
  LessonPane& lp = lesson_pane;
  if (!lp.run || !lp.edits.can_undo()) return false;
  std::string error;
  if (!lp.edits.undo(lp.run->lesson().file, &error)) {
    dialogs.show_error("Cannot undo the lesson's edit", {error});
    return true;
  }
  std::vector<Diagnostic> diagnostics;
  std::optional<session::LessonRun> run = session::LessonRun::open(lp.run->lesson().file, diagnostics);
  if (!run) {
    dialogs.show_error("Cannot read the lesson again", diagnostic_lines(diagnostics));
    return true;
  }
  take_run(*this, std::move(*run));
  editor_pane.set_status("Undone: the question added to the lesson");
  return true;
}

void Cockpit::toggle_cover(gauges::InstrumentId id) {
  bool& c = lesson_pane.covers[std::size_t(id)];
  c = !c;
}

bool Cockpit::cover_at(float x, float y) {
  for (const gauges::Slot& slot : display.panel_layout.slots) {
    const bool inside = is_bar(slot.id) ? x >= slot.min.x && x <= slot.max.x && y >= slot.min.y && y <= slot.max.y
                                        : std::hypot(x - slot.centre.x, y - slot.centre.y) <= slot.radius;
    if (!inside) continue;
    toggle_cover(slot.id);
    return true;
  }
  return false;
}

gauges::PanelData Cockpit::panel_data() {
  gauges::PanelData d = gauges::panel_data_at(*replay.session->instruments, replay.clock.time());
  const LessonPane& lp = lesson_pane;
  if (lp.run && lp.debrief) return d;  // the debrief: the panel as it was, uncovered, with its read-outs
  d.readouts = lp.readouts;
  d.covered = lp.covers;
  if (lp.run) render::apply_lesson_panel(d, lp.run->lesson(), replay.clock.time());
  return d;
}

bool Cockpit::knobs_held_by_lesson() {
  if (!lesson_pane.run) return false;
  editor_pane.set_status("In a lesson the knobs and failures stay as the lesson set them");
  return true;
}

}  // namespace gyropanel::window
