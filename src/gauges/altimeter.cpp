// Altimeter: three pointers, like a drum-less sensitive altimeter.
#include <cmath>
#include <cstdio>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

namespace {
// Pointer angles for an altitude in the dial's unit (feet or metres).
AltimeterReading pointers(double altitude) {
  AltimeterReading a;
  a.altitude_ft = altitude;
  a.hundreds_deg = std::fmod(altitude, 1000.0) / 1000.0 * 360.0;
  a.thousands_deg = std::fmod(altitude, 10000.0) / 10000.0 * 360.0;
  a.ten_thousands_deg = std::fmod(altitude, 100000.0) / 100000.0 * 360.0;
  return a;
}
}  // namespace

void draw_altimeter_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style) {
  dial_case(dl, c, r);
  const float fr = face_radius(r);
  ring_of_ticks(dl, c, r, 50, 5, 0.13f, 0.06f);
  for (int i = 0; i < 10; ++i)
    text_centred(dl, style, r * 0.17f, polar(c, fr - 0.26f * r, float(i) * 36.0f), colour::kMark, std::to_string(i));
}

void draw_altimeter_indicators(ImDrawList* dl, ImVec2 c, float r, const AltimeterReading& reading, double altitude_m,
                               const GaugeStyle& style) {
  const bool si = style.units == UnitSystem::Si;
  const AltimeterReading a = si ? pointers(altitude_m) : reading;
  // Ten-thousands: thin and long with a small triangle at the tip.
  const float lw = line_width(r);
  const float t = float(a.ten_thousands_deg);
  dl->AddLine(c, polar(c, r * 0.80f, t), colour::kMarkDim, lw * 0.8f);
  const ImVec2 tri[] = {polar(c, r * 0.86f, t), polar(c, r * 0.76f, t + 4.0f), polar(c, r * 0.76f, t - 4.0f)};
  dl->AddTriangleFilled(tri[0], tri[1], tri[2], colour::kMarkDim);
  // Thousands: short and wide.
  pointer(dl, c, r * 0.50f, r * 0.08f, std::max(2.0f, r * 0.06f), float(a.thousands_deg), colour::kNeedle);
  // Hundreds: long.
  pointer(dl, c, r * 0.80f, r * 0.12f, std::max(1.5f, r * 0.035f), float(a.hundreds_deg), colour::kNeedle);
  hub(dl, c, r * 0.07f);
  // Over the hands: the labels and the read-out.
  label_plate(dl, style, r * 0.10f, ImVec2(c.x, c.y - r * 0.33f), colour::kMark, "ALT");
  label_plate(dl, style, r * 0.08f, ImVec2(c.x, next_line_y(style, c.y - r * 0.33f, r * 0.10f, r * 0.08f, r * 0.13f)),
              colour::kMarkDim, si ? "100 M" : "100 FEET");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f %s", si ? altitude_m : reading.altitude_ft, si ? "m" : "ft");
  readout(dl, style, r * 0.12f, ImVec2(c.x, c.y + r * 0.42f), buf);
}

void draw_altimeter(ImDrawList* dl, ImVec2 c, float r, const AltimeterReading& reading, double altitude_m,
                    const GaugeStyle& style) {
  draw_altimeter_face(dl, c, r, style);
  draw_altimeter_indicators(dl, c, r, reading, altitude_m, style);
}

}  // namespace gyropanel::gauges

namespace gyropanel::gauges {

void draw_altimeter_kollsman_window(ImDrawList* dl, ImVec2 c, float r, double kollsman_hpa, const GaugeStyle& style) {
  if (!std::isfinite(kollsman_hpa)) return;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", kollsman_hpa);
  window_text(dl, style, r * 0.10f, kollsman_window_centre(c, r), buf);
  if (style.units == UnitSystem::Aviation) {
    std::snprintf(buf, sizeof buf, "%.2f", kollsman_hpa / 33.8638866667);  // hPa per inHg
    label_plate(dl, style, r * 0.08f, ImVec2(c.x + r * 0.52f, c.y + r * 0.12f), colour::kMarkDim, buf);
  }
}

}  // namespace gyropanel::gauges
