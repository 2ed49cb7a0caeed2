// The instructor's cover of partial-panel practice: a rubber disc held on the glass by a
// suction cup, hiding the whole dial.
#include <algorithm>

#include "gyropanel/gauges/panel.hpp"

namespace gyropanel::gauges {

namespace {

constexpr ImU32 kCoverRim = IM_COL32(120, 44, 20, 255);
constexpr ImU32 kCup = IM_COL32(160, 62, 30, 255);
constexpr ImU32 kCoverText = IM_COL32(255, 236, 214, 255);

}  // namespace

void draw_cover(ImDrawList* dl, const Slot& s, const GaugeStyle& style) {
  if (is_bar(s.id)) {
    const float h = s.max.y - s.min.y;
    const float rounding = h * 0.2f;
    dl->AddRectFilled(s.min, s.max, kCoverColour, rounding);
    dl->AddRect(s.min, s.max, kCoverRim, rounding, 0, std::max(1.0f, h * 0.05f));
    text_centred(dl, style, std::max(6.0f, h * 0.32f), s.centre, kCoverText, "COVERED");
    return;
  }
  // Over the bezel as well and a little past it (the heading indicator's HDG label reaches
  // the bezel's edge): only the panel round it shows.
  const float r = s.radius * 1.04f;
  dl->AddCircleFilled(s.centre, r, kCoverColour, 64);
  dl->AddCircle(s.centre, r * 0.97f, kCoverRim, 64, std::max(1.0f, r * 0.04f));
  dl->AddCircleFilled(s.centre, r * 0.16f, kCup, 32);
  dl->AddCircle(s.centre, r * 0.16f, kCoverRim, 32, std::max(1.0f, r * 0.015f));
  text_centred(dl, style, std::max(6.0f, r * 0.13f), ImVec2(s.centre.x, s.centre.y + r * 0.42f), kCoverText, "COVERED");
}

}  // namespace gyropanel::gauges
