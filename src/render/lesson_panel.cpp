// A lesson's covers and read-outs on the panel's data.
#include "gyropanel/render/lesson_panel.hpp"

#include <stdexcept>

namespace gyropanel::render {

gauges::InstrumentId panel_instrument(lesson::Dial dial) {
  const std::optional<gauges::InstrumentId> id = gauges::parse_instrument(lesson::dial_name(dial));
  if (!id) throw std::logic_error(std::string("no panel instrument for the lesson's ") + lesson::dial_name(dial));
  return *id;
}

void apply_lesson_panel(gauges::PanelData& data, const lesson::Lesson& lesson, double t_s) {
  data.readouts = false;
  for (const std::string& name : lesson::dial_names()) {
    const lesson::Dial dial = *lesson::parse_dial(name);
    if (lesson::is_covered_at(lesson, dial, t_s)) data.covered[std::size_t(panel_instrument(dial))] = true;
  }
}

}  // namespace gyropanel::render
