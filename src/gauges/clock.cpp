// Flight clock: elapsed flight time on hands and digits, the maneuver and its note.
#include <cmath>
#include <cstdio>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

std::string format_clock(double t_s) {
  const long long total = (long long)std::floor(std::max(0.0, t_s) + 1e-9);
  const long long h = total / 3600, m = (total / 60) % 60, s = total % 60;
  char buf[32];
  if (h > 0)
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", h, m, s);
  else
    std::snprintf(buf, sizeof buf, "%02lld:%02lld", m, s);
  return buf;
}

void draw_clock_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style) {
  dial_case(dl, c, r);
  const float fr = face_radius(r);
  ring_of_ticks(dl, c, r, 60, 5, 0.12f, 0.05f);
  for (int i = 0; i < 12; ++i)
    text_centred(dl, style, r * 0.14f, polar(c, fr - 0.24f * r, float(i) * 30.0f), colour::kMark,
                 std::to_string(i == 0 ? 60 : i * 5));
}

void draw_clock_indicators(ImDrawList* dl, ImVec2 c, float r, const ClockReading& reading, const GaugeStyle& style) {
  const double minutes = reading.t_s / 60.0;
  pointer(dl, c, r * 0.55f, r * 0.08f, std::max(1.5f, r * 0.045f), float(std::fmod(minutes, 60.0) / 60.0 * 360.0),
          colour::kNeedle);
  pointer(dl, c, r * 0.80f, r * 0.12f, std::max(1.0f, r * 0.02f), float(std::fmod(reading.t_s, 60.0) / 60.0 * 360.0),
          colour::kCompassNeedle);
  hub(dl, c, r * 0.06f);
  // The words and digits over the hands: the hands pass under them.
  label_plate(dl, style, r * 0.09f, ImVec2(c.x, c.y - r * 0.30f), colour::kMarkDim, "FLIGHT TIME");
  window_text(dl, style, r * 0.14f, ImVec2(c.x, c.y + r * 0.22f), format_clock(reading.t_s));
  char buf[48];
  std::snprintf(buf, sizeof buf, "MAN %d / %d", reading.maneuver, reading.maneuver_count);
  label_plate(dl, style, r * 0.11f, ImVec2(c.x, c.y + r * 0.40f), colour::kMark, buf);
  if (!reading.note.empty()) {
    // Shorten the note to the dial's width.
    std::string note = reading.note;
    const float max_w = r * 1.0f;
    while (note.size() > 3 && text_size(style, r * 0.09f, note).x > max_w)
      note = note.substr(0, note.size() - 4) + "...";
    label_plate(dl, style, r * 0.09f, ImVec2(c.x, c.y + r * 0.54f), colour::kMarkDim, note);
  }
}

void draw_clock(ImDrawList* dl, ImVec2 c, float r, const ClockReading& reading, const GaugeStyle& style) {
  draw_clock_face(dl, c, r, style);
  draw_clock_indicators(dl, c, r, reading, style);
}

}  // namespace gyropanel::gauges
