// Mach meter.
#include <cstdio>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

namespace {
constexpr float kMachA0_deg = -135.0f, kMachA1_deg = 135.0f;
}

void draw_mach_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style) {
  dial_case(dl, c, r);
  const double max = style.dial().mach_max;
  const double major = nice_step(max, 5);
  draw_round_scale(dl, c, r,
                   {.v0 = 0.0,
                    .v1 = max,
                    .a0 = kMachA0_deg,
                    .a1 = kMachA1_deg,
                    .major = major,
                    .minor = major / 5.0,
                    .label_decimals = major < 0.1 ? 2 : 1},
                   style);
}

void draw_mach_indicators(ImDrawList* dl, ImVec2 c, float r, double mach, const GaugeStyle& style) {
  pointer(dl, c, r * 0.80f, r * 0.12f, std::max(1.5f, r * 0.035f),
          value_angle(mach, 0.0, style.dial().mach_max, kMachA0_deg, kMachA1_deg), colour::kNeedle);
  hub(dl, c, r * 0.07f);
  label_plate(dl, style, r * 0.14f, ImVec2(c.x, c.y - r * 0.30f), colour::kMark, "MACH");
  char buf[32];
  std::snprintf(buf, sizeof buf, "M %.3f", mach);
  readout(dl, style, r * 0.12f, ImVec2(c.x, c.y + r * 0.42f), buf);
}

void draw_mach(ImDrawList* dl, ImVec2 c, float r, double mach, const GaugeStyle& style) {
  draw_mach_face(dl, c, r, style);
  draw_mach_indicators(dl, c, r, mach, style);
}

}  // namespace gyropanel::gauges
