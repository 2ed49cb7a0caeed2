#pragma once
// The lesson's widgets (cockpit_lesson_ui.cpp): the question box, the debrief, the box that
// asks where to save a result that could not be written; and its menu items
// (cockpit_lesson_menus.cpp): the Lessons menu, the instructor's lesson items, View > Read-outs.
#include <string>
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

void lessons_menu(Cockpit& app);
void instructor_lesson_items(Cockpit& app);
void readouts_menu_item(Cockpit& app);
void draw_lesson_windows(Cockpit& app);  // the question box, the debrief, the result boxes

}  // namespace gyropanel::window
