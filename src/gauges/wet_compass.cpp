// The wet (whiskey) compass: the card on its float, seen from behind through the case's window,
// turning against the lubber line (gauges.hpp says which way and from which source).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "gyropanel/gauges/gauges.hpp"
#include "gyropanel/model/angles.hpp"

namespace gyropanel::gauges {

namespace {
constexpr ImU32 kLiquid = IM_COL32(6, 6, 8, 255);
constexpr ImU32 kCard = IM_COL32(30, 30, 34, 255);

// The card's label for a mark every 30 degrees: N, 3, 6, E, 12, ...
std::string card_label(int mark_deg) {
  static const char* kCardinal[] = {"N", "E", "S", "W"};
  return mark_deg % 90 == 0 ? kCardinal[mark_deg / 90] : std::to_string(mark_deg / 10);
}

// The card's frame in the window: its centre risen by the pitch, its marks turned by the roll.
struct CardFrame {
  ImVec2 centre;
  float cos_roll, sin_roll;
  ImVec2 at(float x, float dy) const {
    return ImVec2(centre.x + x * cos_roll - dy * sin_roll, centre.y + x * sin_roll + dy * cos_roll);
  }
};

CardFrame card_frame(const WetCompassGeometry& g, const WetCompassReading& reading) {
  const double limit = kCompassCardTiltLimitDeg;
  const double roll = std::clamp(reading.card_roll_deg, -limit, limit) * units::kRadPerDeg;
  const double pitch = std::clamp(reading.card_pitch_deg, -limit, limit) * units::kRadPerDeg;
  const float rise = g.card_radius * float(std::sin(pitch));
  return {ImVec2(g.card_centre.x, g.card_centre.y - rise), float(std::cos(roll)), float(std::sin(roll))};
}

void draw_card(ImDrawList* dl, float r, const WetCompassGeometry& g, const CardFrame& f, double card_deg,
               const GaugeStyle& style) {
  const float half_w = (g.window_max.x - g.window_min.x) * 0.5f + 0.2f * r;
  const ImVec2 band[] = {f.at(-half_w, g.tick_top - 0.04f * r), f.at(half_w, g.tick_top - 0.04f * r),
                         f.at(half_w, g.label_dy + 0.13f * r), f.at(-half_w, g.label_dy + 0.13f * r)};
  dl->AddConvexPolyFilled(band, 4, kCard);
  const float lw = line_width(r);
  for (int mark = 0; mark < 360; mark += 5) {
    const float x = wet_card_mark_x(g, double(mark), card_deg);
    if (!std::isfinite(x)) continue;
    const bool long_mark = mark % 10 == 0;
    const float squeeze = std::sqrt(std::max(0.0f, 1.0f - (x / g.card_radius) * (x / g.card_radius)));
    dl->AddLine(f.at(x, g.tick_top), f.at(x, g.tick_top + (long_mark ? g.long_tick : g.short_tick)),
                long_mark ? colour::kMark : colour::kMarkDim, std::max(1.0f, lw * (long_mark ? 1.2f : 0.8f) * squeeze));
    if (mark % 30 == 0 && squeeze > 0.35f)
      text_centred(dl, style, r * (mark % 90 == 0 ? 0.19f : 0.15f), f.at(x, g.label_dy), colour::kMark,
                   card_label(mark));
  }
}
}  // namespace

WetCompassGeometry wet_compass_geometry(ImVec2 c, float r) {
  WetCompassGeometry g;
  g.window_min = ImVec2(c.x - 0.66f * r, c.y - 0.34f * r);
  g.window_max = ImVec2(c.x + 0.66f * r, c.y + 0.30f * r);
  g.card_centre = ImVec2(c.x, c.y - 0.04f * r);
  g.card_radius = 0.74f * r;
  g.tick_top = -0.20f * r;
  g.short_tick = 0.07f * r;
  g.long_tick = 0.12f * r;
  g.label_dy = 0.04f * r;
  return g;
}

float wet_card_mark_x(const WetCompassGeometry& g, double mark_deg, double card_deg) {
  // Read from behind: a mark east of the heading is on the pilot's left.
  const double phi = wrap_180(mark_deg - card_deg);
  if (std::fabs(phi) >= 90.0) return std::numeric_limits<float>::quiet_NaN();
  return -g.card_radius * float(std::sin(phi * units::kRadPerDeg));
}

void draw_wet_compass_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style) {
  dial_case(dl, c, r);
  const WetCompassGeometry g = wet_compass_geometry(c, r);
  dl->AddRectFilled(g.window_min, g.window_max, kLiquid, 0.06f * r);
  text_centred(dl, style, r * 0.10f, ImVec2(c.x, c.y + 0.48f * r), colour::kMarkDim, "COMPASS");
}

void draw_wet_compass_indicators(ImDrawList* dl, ImVec2 c, float r, const WetCompassReading& reading,
                                 const GaugeStyle& style) {
  const WetCompassGeometry g = wet_compass_geometry(c, r);
  dl->PushClipRect(g.window_min, g.window_max, true);
  draw_card(dl, r, g, card_frame(g, reading), reading.card_deg, style);
  // The lubber line, fixed to the case in front of the card.
  const float lw = line_width(r);
  dl->AddLine(ImVec2(c.x, g.window_min.y), ImVec2(c.x, g.window_max.y), colour::kSymbol, lw * 1.3f);
  dl->PopClipRect();
  dl->AddRect(g.window_min, g.window_max, colour::kBezel, 0.06f * r, ImDrawFlags_None, lw * 1.5f);
}

}  // namespace gyropanel::gauges
