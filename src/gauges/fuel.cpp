// Fuel quantity, one dial per tank: E ... F over the upper arc, the amount in kg below.
#include <algorithm>
#include <cstdio>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

namespace {
constexpr float kFuelA0_deg = -70.0f, kFuelA1_deg = 70.0f;
}

void draw_fuel_face(ImDrawList* dl, ImVec2 c, float r, const std::string& tank_name, const GaugeStyle& style) {
  if (!style.dial().has_engine) return draw_blank_plate(dl, c, r, style, "NO FUEL");
  dial_case(dl, c, r);
  const float fr = face_radius(r);
  const float lw = line_width(r);
  arc_band(dl, c, fr - 0.07f * r, fr, kFuelA0_deg, kFuelA0_deg + (kFuelA1_deg - kFuelA0_deg) * 0.1f, colour::kArcRed);
  for (int i = 0; i <= 8; ++i) {
    const bool main = i % 2 == 0;
    tick(dl, c, fr - (main ? 0.16f : 0.09f) * r, fr, kFuelA0_deg + (kFuelA1_deg - kFuelA0_deg) * float(i) / 8.0f,
         colour::kMark, main ? lw * 1.5f : lw * 0.9f);
  }
  const float ts = r * 0.20f;
  text_centred(dl, style, ts, polar(c, r * 0.62f, kFuelA0_deg - 28.0f), colour::kMark, "E");
  text_centred(dl, style, ts, polar(c, r * 0.62f, kFuelA1_deg + 28.0f), colour::kMark, "F");
  text_centred(dl, style, r * 0.13f, polar(c, fr - 0.32f * r, 0.0f), colour::kMarkDim, "1/2");
  // FUEL and the tank's name sit below the hub, where the pointer (upper arc) never goes.
  text_centred(dl, style, r * 0.15f, ImVec2(c.x, c.y + r * 0.18f), colour::kMark, "FUEL");
  text_centred(dl, style, r * 0.13f, ImVec2(c.x, next_line_y(style, c.y + r * 0.18f, r * 0.15f, r * 0.13f, r * 0.18f)),
               colour::kMarkDim, tank_name);
}

void draw_fuel_indicators(ImDrawList* dl, ImVec2 c, float r, double fuel_kg, double capacity_kg,
                          const GaugeStyle& style) {
  if (!style.dial().has_engine) return;
  const double f = capacity_kg > 0.0 ? std::clamp(fuel_kg / capacity_kg, 0.0, 1.0) : 0.0;
  pointer(dl, c, r * 0.80f, r * 0.10f, std::max(1.5f, r * 0.045f), value_angle(f, 0.0, 1.0, kFuelA0_deg, kFuelA1_deg),
          colour::kNeedle);
  hub(dl, c, r * 0.09f);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f kg", fuel_kg);
  const float y_name = next_line_y(style, c.y + r * 0.18f, r * 0.15f, r * 0.13f, r * 0.18f);
  readout(dl, style, r * 0.15f, ImVec2(c.x, next_line_y(style, y_name, r * 0.13f, r * 0.15f, r * 0.24f)), buf);
}

void draw_fuel(ImDrawList* dl, ImVec2 c, float r, const std::string& tank_name, double fuel_kg, double capacity_kg,
               const GaugeStyle& style) {
  draw_fuel_face(dl, c, r, tank_name, style);
  draw_fuel_indicators(dl, c, r, fuel_kg, capacity_kg, style);
}

}  // namespace gyropanel::gauges
