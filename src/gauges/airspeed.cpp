// Airspeed indicator: knots (km/h in SI) with the aircraft profile's coloured arcs.
#include <cmath>
#include <cstdio>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

namespace {
constexpr float kAirspeedA0_deg = 20.0f, kAirspeedA1_deg = 340.0f;
constexpr double kKmhPerKt = 1.852;

double dial_max(const GaugeStyle& style) {
  const double kt = style.dial().airspeed_max_kt;
  return style.units == UnitSystem::Si ? kt * kKmhPerKt : kt;
}
double to_dial(const GaugeStyle& style, double kt) { return style.units == UnitSystem::Si ? kt * kKmhPerKt : kt; }
ImU32 arc_colour(SpeedArc::Colour c) {
  switch (c) {
    case SpeedArc::Colour::White: return colour::kArcWhite;
    case SpeedArc::Colour::Green: return colour::kArcGreen;
    case SpeedArc::Colour::Yellow: return colour::kArcYellow;
    case SpeedArc::Colour::Red: return colour::kArcRed;
  }
  return colour::kArcGreen;
}
}  // namespace

void draw_airspeed_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style) {
  dial_case(dl, c, r);
  const double max = dial_max(style);
  const float fr = face_radius(r);
  // Arcs first, so the graduations are drawn over them. The white (flap) arc sits inside.
  for (const SpeedArc& arc : style.dial().airspeed_arcs) {
    const float a0 = value_angle(to_dial(style, arc.from_kt), 0, max, kAirspeedA0_deg, kAirspeedA1_deg);
    const float a1 = value_angle(to_dial(style, arc.to_kt), 0, max, kAirspeedA0_deg, kAirspeedA1_deg);
    if (arc.colour == SpeedArc::Colour::White)
      arc_band(dl, c, fr - 0.16f * r, fr - 0.11f * r, a0, a1, arc_colour(arc.colour));
    else if (arc.colour == SpeedArc::Colour::Red && arc.to_kt - arc.from_kt < 0.03 * style.dial().airspeed_max_kt)
      tick(dl, c, fr - 0.16f * r, fr, a0, colour::kArcRed, line_width(r) * 2.0f);
    else
      arc_band(dl, c, fr - 0.07f * r, fr, a0, a1, arc_colour(arc.colour));
  }
  const double major = nice_step(max, 9);
  draw_round_scale(dl, c, r,
                   {.v0 = 0.0,
                    .v1 = max,
                    .a0 = kAirspeedA0_deg,
                    .a1 = kAirspeedA1_deg,
                    .major = major,
                    .minor = major / 4.0,
                    .skip_first_label = true},
                   style);
}

void draw_airspeed_indicators(ImDrawList* dl, ImVec2 c, float r, double airspeed_kt, const GaugeStyle& style) {
  const double v = to_dial(style, airspeed_kt);
  pointer(dl, c, r * 0.80f, r * 0.12f, std::max(1.5f, r * 0.035f),
          value_angle(v, 0.0, dial_max(style), kAirspeedA0_deg, kAirspeedA1_deg), colour::kNeedle);
  hub(dl, c, r * 0.07f);
  // Over the pointer: the labels and the read-out.
  label_plate(dl, style, r * 0.11f, ImVec2(c.x, c.y - r * 0.30f), colour::kMark, "AIRSPEED");
  label_plate(dl, style, r * 0.10f, ImVec2(c.x, next_line_y(style, c.y - r * 0.30f, r * 0.11f, r * 0.10f, r * 0.13f)),
              colour::kMarkDim, style.units == UnitSystem::Si ? "KM/H" : "KNOTS");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f %s", v, style.units == UnitSystem::Si ? "km/h" : "kt");
  readout(dl, style, r * 0.12f, ImVec2(c.x, c.y + r * 0.42f), buf);
}

void draw_airspeed(ImDrawList* dl, ImVec2 c, float r, double airspeed_kt, const GaugeStyle& style) {
  draw_airspeed_face(dl, c, r, style);
  draw_airspeed_indicators(dl, c, r, airspeed_kt, style);
}

}  // namespace gyropanel::gauges

namespace gyropanel::gauges {

void draw_airspeed_tas_window(ImDrawList* dl, ImVec2 c, float r, double tas_kt, const GaugeStyle& style) {
  if (!std::isfinite(tas_kt)) return;
  char buf[32];
  std::snprintf(buf, sizeof buf, "TAS %.0f", to_dial(style, tas_kt));
  window_text(dl, style, r * 0.10f, ImVec2(c.x, c.y + r * 0.25f), buf);
}

}  // namespace gyropanel::gauges
