#pragma once
// What every analysis view shares: the font, the palette, and text helpers over ImDrawList.
// Screen y grows downwards.
#include <string>
#include <string_view>

#include <imgui.h>

#include "gyropanel/model/number_text.hpp"

namespace gyropanel::views {

namespace colour {
inline constexpr ImU32 kBackground = IM_COL32(24, 25, 28, 255);
inline constexpr ImU32 kPlotArea = IM_COL32(16, 16, 18, 255);
inline constexpr ImU32 kFrame = IM_COL32(110, 112, 118, 255);
inline constexpr ImU32 kGrid = IM_COL32(58, 60, 66, 255);
inline constexpr ImU32 kGridMinor = IM_COL32(38, 40, 44, 255);
inline constexpr ImU32 kText = IM_COL32(225, 225, 225, 255);
inline constexpr ImU32 kTextDim = IM_COL32(160, 160, 166, 255);
// One colour per axis, the same in every view: x north, y east, z up.
inline constexpr ImU32 kNorth = IM_COL32(235, 95, 75, 255);
inline constexpr ImU32 kEast = IM_COL32(95, 205, 95, 255);
inline constexpr ImU32 kUp = IM_COL32(85, 155, 245, 255);
inline constexpr ImU32 kPath = IM_COL32(240, 240, 240, 255);
inline constexpr ImU32 kReference = IM_COL32(255, 215, 110, 255);  // exact value, dashed
inline constexpr ImU32 kCursor = IM_COL32(255, 190, 0, 255);       // replay time
inline constexpr ImU32 kHover = IM_COL32(150, 150, 156, 255);
inline constexpr ImU32 kMarker = IM_COL32(255, 160, 60, 255);  // maneuver starts
inline constexpr ImU32 kAircraft = IM_COL32(255, 190, 0, 255);
inline constexpr ImU32 kRecorded = IM_COL32(80, 210, 230, 255);  // fixes of a recorded track
inline constexpr ImU32 kGround = IM_COL32(70, 62, 48, 255);
inline constexpr ImU32 kProgress = IM_COL32(60, 140, 230, 255);
inline constexpr ImU32 kTooltip = IM_COL32(32, 33, 38, 235);
}  // namespace colour

constexpr ImU32 with_alpha(ImU32 col, int alpha) {
  return (col & ~ImU32(IM_COL32_A_MASK)) | (ImU32(alpha & 255) << IM_COL32_A_SHIFT);
}

struct ViewStyle {
  ImFont* font = nullptr;  // nullptr: ImGui's current font (or the atlas's first font)
  float font_px = 13.0f;   // text size; labels and margins scale with it
  float line_px = 1.5f;    // series line width
};

// The font to draw with, or nullptr when there is no ImGui context or no font at all.
ImFont* view_font(const ViewStyle& style);
float font_px(const ViewStyle& style);

// Text anchored at pos: align_x 0 = left, 0.5 = centred, 1 = right; align_y likewise.
void draw_text(ImDrawList* dl, const ViewStyle& style, ImVec2 pos, ImU32 col, std::string_view text,
               float align_x = 0.0f, float align_y = 0.0f);
ImVec2 measure_text(const ViewStyle& style, std::string_view text);
// text, or as much of its start as fits in max_width followed by "...", or "" when not even
// that fits. Cuts between UTF-8 characters.
std::string fit_text(const ViewStyle& style, std::string_view text, float max_width);

// A dashed straight line (reference lines).
void draw_dashed_line(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 col, float thickness, float dash_px = 6.0f,
                      float gap_px = 4.0f);

// A polyline split into chunks so a long one never overflows 16-bit draw indices.
void draw_polyline(ImDrawList* dl, const ImVec2* points, int count, ImU32 col, float thickness);

}  // namespace gyropanel::views
