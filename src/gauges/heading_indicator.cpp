// Heading indicator (directional gyro): a card turning with the gyro's heading under a fixed
// airplane and lubber line, as on a six-pack's bottom centre.
#include <cmath>
#include <string>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

void draw_heading_indicator_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style) {
  dial_case(dl, c, r);
  const float fr = face_radius(r);
  const float lw = line_width(r);
  // The fixed index marks on the bezel, every 45 degrees (the lubber line is the top one).
  for (int a = 45; a < 360; a += 45) tick(dl, c, fr - 0.06f * r, fr, float(a), colour::kMarkDim, lw * 1.4f);
  text_centred(dl, style, r * 0.09f, ImVec2(c.x - r * 0.55f, c.y + r * 0.78f), colour::kMarkDim, "HDG");
}

void draw_heading_indicator_indicators(ImDrawList* dl, ImVec2 c, float r, double heading_deg, const GaugeStyle& style) {
  const float fr = face_radius(r);
  const float lw = line_width(r);
  const float card_r = fr - 0.08f * r;
  // The card turns opposite the heading: the heading's mark sits under the lubber line.
  const float turn = -float(heading_deg);
  for (int a = 0; a < 360; a += 5) {
    const bool main = a % 30 == 0, mid = a % 10 == 0;
    const float len = main ? 0.14f * r : mid ? 0.10f * r : 0.06f * r;
    tick(dl, c, card_r - len, card_r, float(a) + turn, main ? colour::kMark : colour::kMarkDim,
         main ? lw * 1.3f : lw * 0.8f);
  }
  static const char* kCardinal[] = {"N", "E", "S", "W"};
  for (int a = 0; a < 360; a += 30) {
    const std::string label = a % 90 == 0 ? kCardinal[a / 90] : std::to_string(a / 10);
    text_centred(dl, style, r * (a % 90 == 0 ? 0.17f : 0.13f), polar(c, card_r - 0.27f * r, float(a) + turn),
                 a % 90 == 0 ? colour::kMark : colour::kMarkDim, label);
  }
  // Lubber line and the fixed airplane, over the card.
  const ImVec2 tri[] = {polar(c, fr, -4.0f), polar(c, fr, 4.0f), polar(c, fr - 0.12f * r, 0.0f)};
  dl->AddTriangleFilled(tri[0], tri[1], tri[2], colour::kSymbol);
  const float w = std::max(2.0f, r * 0.045f);
  dl->AddLine(ImVec2(c.x, c.y - r * 0.42f), ImVec2(c.x, c.y + r * 0.34f), colour::kSymbol, w);  // fuselage
  dl->AddLine(ImVec2(c.x - r * 0.34f, c.y - r * 0.04f), ImVec2(c.x + r * 0.34f, c.y - r * 0.04f), colour::kSymbol, w);
  dl->AddLine(ImVec2(c.x - r * 0.14f, c.y + r * 0.30f), ImVec2(c.x + r * 0.14f, c.y + r * 0.30f), colour::kSymbol, w);
}

void draw_heading_indicator(ImDrawList* dl, ImVec2 c, float r, double heading_deg, const GaugeStyle& style) {
  draw_heading_indicator_face(dl, c, r, style);
  draw_heading_indicator_indicators(dl, c, r, heading_deg, style);
}

}  // namespace gyropanel::gauges
