#include "gyropanel/gauges/gauge_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gyropanel::gauges {

const char* unit_system_name(UnitSystem units) { return units == UnitSystem::Si ? "si" : "aviation"; }

ImFont* FontSet::pick(float size_px) const {
  ImFont* best = nullptr;
  float best_err = 1e30f;
  for (const auto& [size, font] : fonts_) {
    const float err = std::fabs(std::log(size / size_px));
    if (err < best_err) {
      best_err = err;
      best = font;
    }
  }
  return best;
}

std::vector<float> FontSet::sizes_to_bake(float min_px, float max_px) {
  std::vector<float> sizes;
  for (float s = min_px; s <= max_px * 1.001f; s *= 1.2f) sizes.push_back(std::round(s));
  return sizes;
}

const AircraftProfile& GaugeStyle::dial() const {
  static const AircraftProfile kFallback = [] {
    AircraftProfile p;
    p.name = "built-in dial ranges";
    p.airspeed_arcs = {{40, 85, SpeedArc::Colour::White},
                       {50, 130, SpeedArc::Colour::Green},
                       {130, 165, SpeedArc::Colour::Yellow},
                       {165, 170, SpeedArc::Colour::Red}};
    return p;
  }();
  return profile ? *profile : kFallback;
}

ImVec2 polar(ImVec2 c, float r, float angle_deg) {
  const float a = angle_deg * kRadPerDegF;
  return ImVec2(c.x + r * std::sin(a), c.y - r * std::cos(a));
}

float value_angle(double value, double v0, double v1, float a0, float a1) {
  if (v1 == v0) return a0;
  double f = (value - v0) / (v1 - v0);
  f = std::clamp(f, 0.0, 1.0);
  return a0 + float(f) * (a1 - a0);
}

void tick(ImDrawList* dl, ImVec2 c, float r_in, float r_out, float angle_deg, ImU32 col, float thickness) {
  dl->AddLine(polar(c, r_in, angle_deg), polar(c, r_out, angle_deg), col, thickness);
}

void ring_of_ticks(ImDrawList* dl, ImVec2 c, float r, int count, int main_every, float main_len, float minor_len) {
  const float fr = face_radius(r), lw = line_width(r);
  for (int i = 0; i < count; ++i) {
    const bool main = i % main_every == 0;
    tick(dl, c, fr - (main ? main_len : minor_len) * r, fr, float(i) * 360.0f / float(count),
         main ? colour::kMark : colour::kMarkDim, main ? lw * 1.3f : lw * 0.7f);
  }
}

ImVec2 text_size(const GaugeStyle& style, float size_px, std::string_view text) {
  size_px = std::max(size_px, kMinTextPx);
  ImFont* font = style.fonts ? style.fonts->pick(size_px) : ImGui::GetFont();
  if (!font) return ImVec2(0, 0);
  const float size = style.fonts && style.fonts->exact ? font->FontSize : size_px;
  return font->CalcTextSizeA(size, 1e30f, 0.0f, text.data(), text.data() + text.size());
}

float next_line_y(const GaugeStyle& style, float y, float size_px, float next_px, float nominal_dy) {
  // Half of each line's height, and the plates' padding (text_box) between them.
  const float h0 = text_size(style, size_px, "Hg").y, h1 = text_size(style, next_px, "Hg").y;
  const float need = 0.5f * (h0 + h1) + 0.125f * (std::max(size_px, kMinTextPx) + std::max(next_px, kMinTextPx));
  return y + (nominal_dy < 0.0f ? -1.0f : 1.0f) * std::max(std::fabs(nominal_dy), need);
}

void text_centred(ImDrawList* dl, const GaugeStyle& style, float size_px, ImVec2 pos, ImU32 col,
                  std::string_view text) {
  size_px = std::max(size_px, kMinTextPx);
  ImFont* font = style.fonts ? style.fonts->pick(size_px) : ImGui::GetFont();
  if (!font) return;
  // Draw baked fonts at their own size: exact glyph bitmaps, no resampling.
  const float size = style.fonts && style.fonts->exact ? font->FontSize : size_px;
  const ImVec2 ts = font->CalcTextSizeA(size, 1e30f, 0.0f, text.data(), text.data() + text.size());
  const ImVec2 p(std::round(pos.x - ts.x * 0.5f), std::round(pos.y - ts.y * 0.5f));
  dl->AddText(font, size, p, col, text.data(), text.data() + text.size());
}

void dial_case(ImDrawList* dl, ImVec2 c, float r) {
  dl->AddCircleFilled(c, r, colour::kBezelEdge, 96);
  dl->AddCircleFilled(c, r * 0.985f, colour::kBezel, 96);
  dl->AddCircleFilled(c, face_radius(r), colour::kFace, 96);
}

void pointer(ImDrawList* dl, ImVec2 c, float length, float tail, float half_width, float angle_deg, ImU32 col) {
  const ImVec2 tip = polar(c, length, angle_deg);
  const ImVec2 l = polar(c, half_width, angle_deg - 90.0f);
  const ImVec2 r = polar(c, half_width, angle_deg + 90.0f);
  const ImVec2 shoulder_l = polar(l, length * 0.75f, angle_deg);
  const ImVec2 shoulder_r = polar(r, length * 0.75f, angle_deg);
  // Tail -> left flank -> tip -> right flank: a convex outline.
  const ImVec2 poly[] = {polar(l, -tail, angle_deg), shoulder_l, tip, shoulder_r, polar(r, -tail, angle_deg)};
  dl->AddConvexPolyFilled(poly, 5, col);
}

void hub(ImDrawList* dl, ImVec2 c, float r) {
  dl->AddCircleFilled(c, r, colour::kNeedleHub, 24);
  dl->AddCircle(c, r, colour::kBezelEdge, 24, std::max(1.0f, r * 0.15f));
}

void arc_band(ImDrawList* dl, ImVec2 c, float r_in, float r_out, float a0_deg, float a1_deg, ImU32 col) {
  if (a1_deg < a0_deg) std::swap(a0_deg, a1_deg);
  // One thick stroke along the middle radius: no seams between slices. ImGui's arc angles
  // run clockwise on screen from +x, i.e. dial angle - 90.
  const int n = std::max(4, int((a1_deg - a0_deg) / 2.0f) + 1);
  dl->PathArcTo(c, (r_in + r_out) * 0.5f, (a0_deg - 90.0f) * kRadPerDegF, (a1_deg - 90.0f) * kRadPerDegF, n);
  dl->PathStroke(col, ImDrawFlags_None, r_out - r_in);
}

void graduate(ImDrawList* dl, ImVec2 c, float r_out, float main_len, float sub_len, float a0, float a1, int n_main,
              int n_sub, ImU32 col, float main_thick, float sub_thick) {
  const int n = n_main * n_sub;
  for (int i = 0; i <= n; ++i) {
    const float a = a0 + (a1 - a0) * float(i) / float(n);
    const bool main = i % n_sub == 0;
    tick(dl, c, r_out - (main ? main_len : sub_len), r_out, a, col, main ? main_thick : sub_thick);
  }
}

float line_width(float r) { return std::max(1.5f, r * 0.022f); }

}  // namespace gyropanel::gauges

namespace gyropanel::gauges {

double nice_step(double range, int target) {
  if (range <= 0.0 || target <= 0) return 1.0;
  const double raw = range / double(target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw * 0.999) return m * mag;
  return 10.0 * mag;
}

void draw_round_scale(ImDrawList* dl, ImVec2 c, float r, const RoundScale& s, const GaugeStyle& style) {
  const float fr = face_radius(r);
  const float tick_r = s.labels_outside ? outside_scale_radius(r) : fr;
  const float label_r = s.labels_outside ? fr - 0.085f * r : fr - 0.25f * r;
  const float label_px = s.labels_outside ? r * 0.13f : r * 0.15f;
  const float lw = line_width(r);
  const int n_minor = int(std::llround((s.v1 - s.v0) / s.minor));
  const int per_major = std::max(1, int(std::llround(s.major / s.minor)));
  for (int i = 0; i <= n_minor; ++i) {
    const double v = s.v0 + s.minor * i;
    const float a = value_angle(v, s.v0, s.v1, s.a0, s.a1);
    const bool major = i % per_major == 0;
    const bool half = !major && per_major % 2 == 0 && i % (per_major / 2) == 0;
    const float len = major ? 0.13f * r : half ? 0.08f * r : 0.05f * r;
    tick(dl, c, tick_r - len, tick_r, a, major ? colour::kMark : colour::kMarkDim, major ? lw * 1.3f : lw * 0.7f);
    if (major && !(s.skip_last_label && i == n_minor) && !(s.skip_first_label && i == 0)) {
      double shown = v / s.label_divisor;
      if (s.absolute_labels) shown = std::fabs(shown);
      text_centred(dl, style, label_px, polar(c, label_r, a), colour::kMark, fixed_text(shown, s.label_decimals));
    }
  }
}

void readout(ImDrawList* dl, const GaugeStyle& style, float size_px, ImVec2 pos, std::string_view text) {
  if (style.readouts) window_text(dl, style, size_px, pos, text);
}

TextBox text_box(const GaugeStyle& style, float size_px, ImVec2 pos, std::string_view text) {
  const ImVec2 ts = text_size(style, size_px, text);
  const float pad = size_px * 0.25f;
  return {ImVec2(pos.x - ts.x * 0.5f - pad, pos.y - ts.y * 0.5f - pad * 0.5f),
          ImVec2(pos.x + ts.x * 0.5f + pad, pos.y + ts.y * 0.5f + pad * 0.5f)};
}

void label_plate(ImDrawList* dl, const GaugeStyle& style, float size_px, ImVec2 pos, ImU32 col, std::string_view text) {
  const TextBox b = text_box(style, size_px, pos, text);
  dl->AddRectFilled(b.min, b.max, colour::kFace, size_px * 0.15f);
  text_centred(dl, style, size_px, pos, col, text);
}

void window_text(ImDrawList* dl, const GaugeStyle& style, float size_px, ImVec2 pos, std::string_view text) {
  const TextBox b = text_box(style, size_px, pos, text);
  dl->AddRectFilled(b.min, b.max, IM_COL32(0, 0, 0, 255), size_px * 0.15f);
  text_centred(dl, style, size_px, pos, colour::kReadout, text);
}

}  // namespace gyropanel::gauges

namespace gyropanel::gauges {

// A red flag with white letters, the way an instrument says it is not to be believed.
void draw_flag(ImDrawList* dl, const GaugeStyle& style, ImVec2 pos, float size_px, const char* text) {
  const ImVec2 ts = text_size(style, size_px, text);
  const float pad = size_px * 0.30f;
  dl->AddRectFilled(ImVec2(pos.x - ts.x * 0.5f - pad, pos.y - ts.y * 0.5f - pad * 0.5f),
                    ImVec2(pos.x + ts.x * 0.5f + pad, pos.y + ts.y * 0.5f + pad * 0.5f), colour::kArcRed,
                    size_px * 0.10f);
  text_centred(dl, style, size_px, pos, IM_COL32(255, 255, 255, 255), text);
}

}  // namespace gyropanel::gauges
