// RPM indicator (the seed's section 5): 5 main divisions with 5 subdivisions each.
#include <algorithm>
#include <cmath>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

namespace {
constexpr float kRpmA0_deg = -135.0f, kRpmA1_deg = 135.0f;
}

void draw_blank_plate(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style, const char* label) {
  dl->AddCircleFilled(c, r, kBlankPlate, 64);
  dl->AddCircle(c, r, colour::kBezelEdge, 64, std::max(1.0f, r * 0.02f));
  for (const float a : {45.0f, 135.0f, 225.0f, 315.0f}) {
    const ImVec2 screw = polar(c, r * 0.78f, a);
    dl->AddCircleFilled(screw, r * 0.06f, colour::kBezel, 16);
    dl->AddLine(polar(screw, r * 0.05f, a + 45.0f), polar(screw, r * 0.05f, a + 225.0f), colour::kBezelEdge,
                std::max(1.0f, r * 0.015f));
  }
  text_centred(dl, style, r * 0.17f, c, colour::kMarkDim, label);
}

void draw_rpm_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style) {
  if (!style.dial().has_engine) return draw_blank_plate(dl, c, r, style, "NO ENGINE");
  dial_case(dl, c, r);
  const double max = style.dial().rpm_max_dial;
  draw_round_scale(dl, c, r,
                   {.v0 = 0.0,
                    .v1 = max,
                    .a0 = kRpmA0_deg,
                    .a1 = kRpmA1_deg,
                    .major = max / 5.0,
                    .minor = max / 25.0,
                    .label_divisor = 100.0},
                   style);
  // The engine's normal band, idle to maximum.
  const float fr = face_radius(r);
  const AircraftProfile& p = style.dial();
  arc_band(dl, c, fr - 0.035f * r, fr, value_angle(p.rpm_idle, 0, max, kRpmA0_deg, kRpmA1_deg),
           value_angle(p.rpm_max, 0, max, kRpmA0_deg, kRpmA1_deg), colour::kArcGreen);
  tick(dl, c, fr - 0.14f * r, fr, value_angle(p.rpm_max, 0, max, kRpmA0_deg, kRpmA1_deg), colour::kArcRed,
       line_width(r) * 1.6f);
}

void draw_rpm_indicators(ImDrawList* dl, ImVec2 c, float r, double rpm, const GaugeStyle& style) {
  if (!style.dial().has_engine) return;
  const double max = style.dial().rpm_max_dial;
  pointer(dl, c, r * 0.78f, r * 0.12f, std::max(1.5f, r * 0.035f), value_angle(rpm, 0.0, max, kRpmA0_deg, kRpmA1_deg),
          colour::kNeedle);
  hub(dl, c, r * 0.07f);
  label_plate(dl, style, r * 0.13f, ImVec2(c.x, c.y + r * 0.24f), colour::kMark, "RPM");
  const float y_x100 = next_line_y(style, c.y + r * 0.24f, r * 0.13f, r * 0.09f, r * 0.12f);
  label_plate(dl, style, r * 0.09f, ImVec2(c.x, y_x100), colour::kMarkDim, "x100");
  readout(dl, style, r * 0.13f, ImVec2(c.x, next_line_y(style, y_x100, r * 0.09f, r * 0.13f, r * 0.20f)),
          fixed_text(std::round(rpm), 0));
}

void draw_rpm(ImDrawList* dl, ImVec2 c, float r, double rpm, const GaugeStyle& style) {
  draw_rpm_face(dl, c, r, style);
  draw_rpm_indicators(dl, c, r, rpm, style);
}

void draw_rpm_flags(ImDrawList* dl, ImVec2 c, float r, const RealReadings& readings, const GaugeStyle& style) {
  if (readings.engine_stopped) draw_flag(dl, style, ImVec2(c.x, c.y - r * 0.40f), flag_size_px(r), "NO FUEL");
}

}  // namespace gyropanel::gauges
