#pragma once
// The panel a trainee sees in a lesson (docs/lessons.md): the lesson's covers over their
// instruments between their from..to, and no digital read-outs (the trainee reads the dials).
#include "gyropanel/gauges/panel.hpp"
#include "gyropanel/lesson/lesson.hpp"

namespace gyropanel::render {

// The panel's instrument a lesson's dial is (the same names: "heading-indicator", ...).
gauges::InstrumentId panel_instrument(lesson::Dial dial);

// Puts the lesson's panel at flight time t_s over the panel's data: the instruments covered
// then, and the read-outs off.
void apply_lesson_panel(gauges::PanelData& data, const lesson::Lesson& lesson, double t_s);

}  // namespace gyropanel::render
