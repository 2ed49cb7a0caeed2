// The two bar indicators at the bottom of the panel: temperature (deg C) and pressure (hPa).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

namespace {

struct BarScale {
  double v0, v1;
  const char* title;
  const char* unit;
};

void bar_face(ImDrawList* dl, ImVec2 min, ImVec2 max, const BarScale& s, const GaugeStyle& style) {
  const float w = max.x - min.x, h = max.y - min.y;
  const float lw = std::max(1.0f, h * 0.03f);
  dl->AddRectFilled(min, max, colour::kBezel, h * 0.12f);
  dl->AddRectFilled(ImVec2(min.x + lw, min.y + lw), ImVec2(max.x - lw, max.y - lw), colour::kFace, h * 0.10f);
  const BarTrack t = bar_track(min, max);
  dl->AddRectFilled(t.min, t.max, IM_COL32(45, 45, 50, 255));
  const double major = nice_step(s.v1 - s.v0, 8);
  const double minor = major / 2.0;
  const float ts = h * 0.22f;
  for (double v = std::ceil(s.v0 / minor) * minor; v <= s.v1 + 1e-9; v += minor) {
    const float x = t.min.x + float((v - s.v0) / (s.v1 - s.v0)) * (t.max.x - t.min.x);
    const bool is_major = std::fabs(std::remainder(v, major)) < 1e-6 * major;
    dl->AddLine(ImVec2(x, t.max.y), ImVec2(x, t.max.y + h * (is_major ? 0.14f : 0.07f)), colour::kMark,
                is_major ? lw * 1.3f : lw);
    if (is_major) text_centred(dl, style, ts, ImVec2(x, t.max.y + h * 0.30f), colour::kMark, fixed_text(v, 0));
  }
  const float label_x = min.x + w * 0.075f;
  text_centred(dl, style, h * 0.22f, ImVec2(label_x, min.y + h * 0.36f), colour::kMark, s.title);
  text_centred(dl, style, h * 0.20f, ImVec2(label_x, min.y + h * 0.66f), colour::kMarkDim, s.unit);
}

void bar_indicator(ImDrawList* dl, ImVec2 min, ImVec2 max, double value, const BarScale& s, const GaugeStyle& style,
                   const char* fmt) {
  const float w = max.x - min.x, h = max.y - min.y;
  const BarTrack t = bar_track(min, max);
  const double f = std::clamp((value - s.v0) / (s.v1 - s.v0), 0.0, 1.0);
  const float x = t.min.x + float(f) * (t.max.x - t.min.x);
  if (x > t.min.x + 0.5f) dl->AddRectFilled(t.min, ImVec2(x, t.max.y), colour::kBarFill);
  dl->AddLine(ImVec2(x, t.min.y - h * 0.04f), ImVec2(x, t.max.y + h * 0.04f), colour::kNeedle,
              std::max(1.5f, h * 0.04f));
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, value);
  // The read-out in the space right of the track, inside the bar's border: a long value
  // ("1013.2 hPa") is drawn smaller rather than over the edge.
  const ImVec2 centre(max.x - w * 0.10f, min.y + h * 0.45f);
  const float room = 2.0f * (w * 0.10f - std::max(1.0f, h * 0.03f) * 2.0f);
  float size = std::min(h * 0.24f, w * 0.045f);
  const auto width = [&](float px) {
    const TextBox b = text_box(style, px, centre, buf);
    return b.max.x - b.min.x;
  };
  while (size > kMinTextPx && width(size) > room) size /= 1.08f;
  readout(dl, style, size, centre, buf);
}

BarScale temperature_scale(const GaugeStyle& style) {
  return {style.dial().oat_min_c, style.dial().oat_max_c, "OAT",
          "\xC2\xB0"
          "C"};
}
BarScale pressure_scale(const GaugeStyle& style) {
  return {style.dial().pressure_min_hpa, style.dial().pressure_max_hpa, "PRESS", "hPa"};
}

}  // namespace

BarTrack bar_track(ImVec2 min, ImVec2 max) {
  const float w = max.x - min.x, h = max.y - min.y;
  return {ImVec2(min.x + w * 0.15f, min.y + h * 0.16f), ImVec2(max.x - w * 0.21f, min.y + h * 0.46f)};
}

void draw_temperature_face(ImDrawList* dl, ImVec2 min, ImVec2 max, const GaugeStyle& style) {
  bar_face(dl, min, max, temperature_scale(style), style);
}
void draw_temperature_indicators(ImDrawList* dl, ImVec2 min, ImVec2 max, double oat_c, const GaugeStyle& style) {
  bar_indicator(dl, min, max, oat_c, temperature_scale(style), style,
                "%+.1f \xC2\xB0"
                "C");
}
void draw_pressure_face(ImDrawList* dl, ImVec2 min, ImVec2 max, const GaugeStyle& style) {
  bar_face(dl, min, max, pressure_scale(style), style);
}
void draw_pressure_indicators(ImDrawList* dl, ImVec2 min, ImVec2 max, double pressure_hpa, const GaugeStyle& style) {
  bar_indicator(dl, min, max, pressure_hpa, pressure_scale(style), style, "%.1f hPa");
}

}  // namespace gyropanel::gauges
