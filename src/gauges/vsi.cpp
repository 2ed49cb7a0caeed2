// Vertical speed indicator: 0 at 9 o'clock, climb clockwise (up), descent anticlockwise.
#include <cmath>
#include <cstdio>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

namespace {
constexpr float kZero = 270.0f, kSweep = 170.0f;

struct VsiRange {
  double max;  // full scale, in the dial's unit
  double major, minor;
  double divisor;  // labels are value / divisor
  const char* unit;
};
VsiRange range(const GaugeStyle& style) {
  const double fpm = style.dial().vsi_max_fpm;
  if (style.units == UnitSystem::Si) {
    const double mps = std::max(1.0, std::round(fpm * 0.00508));
    const double major = nice_step(mps, 5);
    return {mps, major, major / 5.0, 1.0, "M/S"};
  }
  const double major = nice_step(fpm, 4);
  return {fpm, major, major / 5.0, 100.0, "100 FT/MIN"};
}
}  // namespace

void draw_vsi_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style) {
  dial_case(dl, c, r);
  const VsiRange v = range(style);
  draw_round_scale(dl, c, r,
                   {.v0 = -v.max,
                    .v1 = v.max,
                    .a0 = kZero - kSweep,
                    .a1 = kZero + kSweep,
                    .major = v.major,
                    .minor = v.minor,
                    .label_divisor = v.divisor,
                    .absolute_labels = true,
                    .labels_outside = true},
                   style);
}

void draw_vsi_indicators(ImDrawList* dl, ImVec2 c, float r, double vsi_fpm, double vertical_speed_mps,
                         const GaugeStyle& style) {
  const VsiRange v = range(style);
  const bool si = style.units == UnitSystem::Si;
  const double value = si ? vertical_speed_mps : vsi_fpm;
  // The needle's tip reaches the ticks, not the numerals beyond them.
  pointer(dl, c, outside_scale_radius(r) - 0.01f * r, r * 0.12f, std::max(1.5f, r * 0.035f),
          value_angle(value, -v.max, v.max, kZero - kSweep, kZero + kSweep), colour::kNeedle);
  hub(dl, c, r * 0.07f);
  // Over the needle: the labels and the read-out.
  label_plate(dl, style, r * 0.11f, ImVec2(c.x - r * 0.40f, c.y - r * 0.20f), colour::kMark, "UP");
  label_plate(dl, style, r * 0.11f, ImVec2(c.x - r * 0.40f, c.y + r * 0.20f), colour::kMark, "DN");
  const float y_speed = next_line_y(style, c.y - r * 0.10f, r * 0.10f, r * 0.10f, r * 0.12f);
  label_plate(dl, style, r * 0.10f, ImVec2(c.x + r * 0.22f, c.y - r * 0.10f), colour::kMark, "VERTICAL");
  label_plate(dl, style, r * 0.10f, ImVec2(c.x + r * 0.22f, y_speed), colour::kMark, "SPEED");
  const float y_unit = next_line_y(style, y_speed, r * 0.10f, r * 0.08f, r * 0.12f);
  label_plate(dl, style, r * 0.08f, ImVec2(c.x + r * 0.22f, y_unit), colour::kMarkDim, v.unit);
  char buf[32];
  if (si)
    std::snprintf(buf, sizeof buf, "%+.1f", vertical_speed_mps);
  else
    std::snprintf(buf, sizeof buf, "%+.0f", vsi_fpm);
  readout(dl, style, r * 0.12f, ImVec2(c.x + r * 0.22f, next_line_y(style, y_unit, r * 0.08f, r * 0.12f, r * 0.31f)),
          buf);
}

void draw_vsi(ImDrawList* dl, ImVec2 c, float r, double vsi_fpm, double vertical_speed_mps, const GaugeStyle& style) {
  draw_vsi_face(dl, c, r, style);
  draw_vsi_indicators(dl, c, r, vsi_fpm, vertical_speed_mps, style);
}

}  // namespace gyropanel::gauges
