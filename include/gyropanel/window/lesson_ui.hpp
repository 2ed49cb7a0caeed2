#pragma once
// The lesson's widgets (cockpit_lesson_ui.cpp): the question box, the debrief, the box that
// asks where to save a result that could not be written; and its menu items
// (cockpit_lesson_menus.cpp): the Lessons menu, the instructor's lesson items, View > Read-outs;
// the instructor's Add question dialog (cockpit_lesson_author.cpp).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gyropanel/window/cockpit.hpp"

namespace gyropanel::window {

// The bundled lessons (DATA_DIR/lessons/*.toml, model/data_paths.hpp), sorted by name.
std::vector<std::string> bundled_lesson_paths();

// Where a box of `size` goes over the panel: on it, covering as little as possible of the
// instruments the question asks about (of any instrument, next), its top left corner returned.
ImVec2 place_over_panel(const gauges::PanelLayout& layout, const std::vector<gauges::InstrumentId>& keep_clear,
                        ImVec2 size);
// The instruments a question is about, which its box must not hide.
std::vector<gauges::InstrumentId> question_instruments(const lesson::Question& q);

// The kinds of question an instructor adds, with the words the menu and the dialog show.
const std::vector<std::pair<lesson::QuestionKind, std::string>>& question_kind_labels();
// The instruments a reading or predict question may ask about, and the dialog's label for one
// ("altimeter", "attitude (pitch)").
const std::vector<lesson::LessonInstrument>& askable_instruments();
std::string instrument_label(lesson::LessonInstrument instrument);
// The Add question dialog's fields as a question at box.at_s, or nullopt with *why set (shown
// in the dialog): a `when` or points that cannot be read, or session::question_problem's reason.
std::optional<session::NewQuestion> question_of_box(const LessonPane::AuthorBox& box, double duration_s,
                                                    std::string* why);

void lessons_menu(Cockpit& app);
void instructor_lesson_items(Cockpit& app);
void readouts_menu_item(Cockpit& app);
void draw_lesson_windows(Cockpit& app);  // the question box, the debrief, the result boxes
void question_dialog(Cockpit& app);      // Instructor > Add question here

}  // namespace gyropanel::window
