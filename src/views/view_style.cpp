#include "gyropanel/views/view_style.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gyropanel::views {

ImFont* view_font(const ViewStyle& style) {
  if (style.font) return style.font;
  if (!ImGui::GetCurrentContext()) return nullptr;
  // Outside NewFrame() the current font is unset; fall back to the atlas's first font.
  if (ImFont* f = ImGui::GetFont()) return f;
  ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  return (atlas && atlas->Fonts.Size > 0 && atlas->Fonts[0]->IsLoaded()) ? atlas->Fonts[0] : nullptr;
}

float font_px(const ViewStyle& style) { return style.font_px > 0.0f ? style.font_px : 13.0f; }

ImVec2 measure_text(const ViewStyle& style, std::string_view text) {
  ImFont* font = view_font(style);
  if (!font) return ImVec2(0.6f * font_px(style) * float(text.size()), font_px(style));
  return font->CalcTextSizeA(font_px(style), 1e30f, 0.0f, text.data(), text.data() + text.size());
}

std::string fit_text(const ViewStyle& style, std::string_view text, float max_width) {
  if (measure_text(style, text).x <= max_width) return std::string(text);
  std::size_t n = text.size();
  while (n > 0) {
    --n;
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;  // a character's start
    std::string cut = std::string(text.substr(0, n)) + "...";
    if (measure_text(style, cut).x <= max_width) return cut;
  }
  return {};
}

void draw_text(ImDrawList* dl, const ViewStyle& style, ImVec2 pos, ImU32 col, std::string_view text, float align_x,
               float align_y) {
  ImFont* font = view_font(style);
  if (!font || text.empty()) return;
  const ImVec2 size = measure_text(style, text);
  // Whole pixels keep the glyphs sharp.
  const ImVec2 p(std::round(pos.x - size.x * align_x), std::round(pos.y - size.y * align_y));
  dl->AddText(font, font_px(style), p, col, text.data(), text.data() + text.size());
}

void draw_dashed_line(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 col, float thickness, float dash_px, float gap_px) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len <= 0.0f) return;
  const float ux = dx / len, uy = dy / len;
  for (float s = 0.0f; s < len; s += dash_px + gap_px) {
    const float e = std::min(len, s + dash_px);
    dl->AddLine(ImVec2(a.x + ux * s, a.y + uy * s), ImVec2(a.x + ux * e, a.y + uy * e), col, thickness);
  }
}

void draw_polyline(ImDrawList* dl, const ImVec2* points, int count, ImU32 col, float thickness) {
  // An anti-aliased thick polyline costs up to 4 vertices a point; 4096 points stay far below
  // the 65536 vertices a 16-bit-index draw command can address.
  constexpr int kChunk = 4096;
  for (int start = 0; start + 1 < count; start += kChunk - 1) {
    const int n = std::min(kChunk, count - start);
    dl->AddPolyline(points + start, n, col, ImDrawFlags_None, thickness);
  }
}

}  // namespace gyropanel::views
