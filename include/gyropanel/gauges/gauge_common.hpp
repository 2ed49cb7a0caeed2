#pragma once
// What every instrument shares: the style (fonts, units, dial ranges), the palette, and small
// drawing helpers over ImDrawList. Angles on a dial are degrees clockwise from 12 o'clock;
// screen y grows downwards.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <imgui.h>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::gauges {

// Degrees to radians in the float arithmetic of ImGui's coordinates (units.hpp has the double).
inline constexpr float kRadPerDegF = float(units::kRadPerDeg);

enum class UnitSystem { Aviation, Si };          // kt, ft, fpm, hPa  |  km/h, m, m/s, hPa
const char* unit_system_name(UnitSystem units);  // "aviation" / "si"

// Fonts baked at several pixel sizes; text is drawn with the nearest baked size so labels stay
// crisp at any dial radius (no bitmap scaling).
class FontSet {
 public:
  void add(float size_px, ImFont* font) { fonts_.emplace_back(size_px, font); }
  void clear() { fonts_.clear(); }
  bool empty() const { return fonts_.empty(); }
  // False when the only font is a fixed bitmap one (ImGui's built-in), drawn scaled.
  bool exact = true;
  // The baked font closest to size_px (nullptr when empty).
  ImFont* pick(float size_px) const;
  // Pixel sizes to bake for labels from min_px to max_px (geometric steps).
  static std::vector<float> sizes_to_bake(float min_px = 9.0f, float max_px = 72.0f);

 private:
  std::vector<std::pair<float, ImFont*>> fonts_;
};

struct GaugeStyle {
  const FontSet* fonts = nullptr;            // nullptr: the ImGui current font, scaled
  const AircraftProfile* profile = nullptr;  // dial ranges; nullptr: the built-in defaults
  UnitSystem units = UnitSystem::Aviation;
  // The digital read-outs under the pointers ("1640 ft"); off in a lesson, where the trainee
  // reads the dials. Windows that are part of a real instrument (Kollsman, TAS) and the
  // flight clock are drawn either way.
  bool readouts = true;

  const AircraftProfile& dial() const;
};

namespace colour {
inline constexpr ImU32 kPanel = IM_COL32(38, 40, 44, 255);
inline constexpr ImU32 kBezel = IM_COL32(70, 72, 78, 255);
inline constexpr ImU32 kBezelEdge = IM_COL32(20, 20, 22, 255);
inline constexpr ImU32 kFace = IM_COL32(16, 16, 18, 255);
inline constexpr ImU32 kMark = IM_COL32(235, 235, 235, 255);
inline constexpr ImU32 kMarkDim = IM_COL32(170, 170, 170, 255);
inline constexpr ImU32 kNeedle = IM_COL32(250, 250, 250, 255);
inline constexpr ImU32 kNeedleHub = IM_COL32(90, 90, 96, 255);
inline constexpr ImU32 kSky = IM_COL32(40, 120, 215, 255);
inline constexpr ImU32 kGround = IM_COL32(140, 90, 40, 255);
inline constexpr ImU32 kHorizon = IM_COL32(255, 255, 255, 255);
inline constexpr ImU32 kSymbol = IM_COL32(255, 190, 0, 255);  // fixed aircraft, compass sketch
inline constexpr ImU32 kCompassNeedle = IM_COL32(230, 40, 40, 255);
inline constexpr ImU32 kArcWhite = IM_COL32(235, 235, 235, 255);
inline constexpr ImU32 kArcGreen = IM_COL32(40, 190, 60, 255);
inline constexpr ImU32 kArcYellow = IM_COL32(240, 210, 30, 255);
inline constexpr ImU32 kArcRed = IM_COL32(225, 35, 35, 255);
inline constexpr ImU32 kBarFill = IM_COL32(255, 170, 30, 255);
inline constexpr ImU32 kReadout = IM_COL32(255, 220, 120, 255);
}  // namespace colour

// A point at dial angle angle_deg (clockwise from 12 o'clock) and distance r from c.
ImVec2 polar(ImVec2 c, float r, float angle_deg);

// Linear map of value in [v0, v1] to a dial angle in [a0, a1], clamped to the ends.
float value_angle(double value, double v0, double v1, float a0, float a1);

// A radial tick from r_in to r_out at angle_deg.
void tick(ImDrawList* dl, ImVec2 c, float r_in, float r_out, float angle_deg, ImU32 col, float thickness);

// count ticks evenly round the whole dial from 12 o'clock, every main_every-th one a main
// tick: main ticks main_len * r long and bright, the others minor_len * r and dim.
void ring_of_ticks(ImDrawList* dl, ImVec2 c, float r, int count, int main_every, float main_len, float minor_len);

// The smallest text the dials draw: a label asked for smaller (a small dial, the panel beside
// the editor) is drawn at this size, so that it stays readable.
inline constexpr float kMinTextPx = 9.0f;
// Text centred on pos at (about) size_px pixels, never under kMinTextPx.
void text_centred(ImDrawList* dl, const GaugeStyle& style, float size_px, ImVec2 pos, ImU32 col, std::string_view text);
ImVec2 text_size(const GaugeStyle& style, float size_px, std::string_view text);
// The centre of the line after one at y: nominal_dy further (negative: above), or further
// still when the two lines' text (at least kMinTextPx high) would touch.
float next_line_y(const GaugeStyle& style, float y, float size_px, float next_px, float nominal_dy);

// The round case: bezel ring and black face of radius r (the face fills the whole ring).
void dial_case(ImDrawList* dl, ImVec2 c, float r);

// The face's usable radius inside the bezel.
inline float face_radius(float r) { return r * 0.92f; }

// A tapered pointer from the hub out to length at angle_deg, with a short tail.
void pointer(ImDrawList* dl, ImVec2 c, float length, float tail, float half_width, float angle_deg, ImU32 col);
void hub(ImDrawList* dl, ImVec2 c, float r);

// An arc band between r_in and r_out, from angle a0 to a1 (dial angles).
void arc_band(ImDrawList* dl, ImVec2 c, float r_in, float r_out, float a0_deg, float a1_deg, ImU32 col);

// Graduated scale: n_main main divisions over [a0, a1], each split into n_sub subdivisions.
void graduate(ImDrawList* dl, ImVec2 c, float r_out, float main_len, float sub_len, float a0, float a1, int n_main,
              int n_sub, ImU32 col, float main_thick, float sub_thick);

// Small helpers used by several gauges.
float line_width(float r);
}  // namespace gyropanel::gauges

namespace gyropanel::gauges {
// A round step (1, 2, 2.5 or 5 x 10^k) giving about target divisions over range.
double nice_step(double range, int target);
// A complete round scale: ticks every minor step, labels every major step (value / divisor
// printed with the given decimals), over dial angles [a0, a1] for values [v0, v1].
struct RoundScale {
  double v0 = 0.0, v1 = 1.0;
  float a0 = -135.0f, a1 = 135.0f;
  double major = 0.1, minor = 0.02;
  double label_divisor = 1.0;
  int label_decimals = 0;
  bool skip_first_label = false;
  bool skip_last_label = false;  // e.g. the VSI's bottom and top meet at 6 o'clock
  bool absolute_labels = false;  // print |value|
  // The numerals in a ring outside the ticks, beyond the pointer's tip (as on the VSI, whose
  // needle rests on its 0): the ticks then end at outside_scale_radius.
  bool labels_outside = false;
};
inline float outside_scale_radius(float r) { return face_radius(r) - 0.17f * r; }
void draw_round_scale(ImDrawList* dl, ImVec2 c, float r, const RoundScale& scale, const GaugeStyle& style);
// The box a read-out, window or label plate of text centred at pos occupies (the text and its
// padding).
struct TextBox {
  ImVec2 min, max;
};
TextBox text_box(const GaugeStyle& style, float size_px, ImVec2 pos, std::string_view text);
// Text on an opaque plate of the face's colour. Every label a person must read ("ALT",
// "100 FEET", "KNOTS") is drawn this way after the pointers, so a pointer passes under it,
// never over it; the dials' numerals stay on the face, as a real dial's do.
void label_plate(ImDrawList* dl, const GaugeStyle& style, float size_px, ImVec2 pos, ImU32 col, std::string_view text);
// A digital read-out box with text, centred at pos; nothing when style.readouts is off. Like the
// label plates and windows it is drawn after the pointers, over them.
void readout(ImDrawList* dl, const GaugeStyle& style, float size_px, ImVec2 pos, std::string_view text);
// The same box for what a real instrument shows in a window (Kollsman, TAS) and for the
// clock's time: drawn whatever style.readouts says.
void window_text(ImDrawList* dl, const GaugeStyle& style, float size_px, ImVec2 pos, std::string_view text);
}  // namespace gyropanel::gauges
