// Magnetic compass (the seed's section 2 and Appendix A).
#include <array>
#include <cmath>

#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

namespace {

// Appendix A's plane(): polylines of (n, r) points, n the angular position in degrees and r
// the radial distance in sketch units. The seed draws with x = r sin n, y = r cos n on a
// y-down screen, so n = 180 is the nose (up); on a dial that is dial angle 180 - n.
struct SketchPoint {
  float n_deg, r;
};
constexpr std::array<SketchPoint, 4> kNose{{{150, 0.15f}, {177, 0.60f}, {183, 0.60f}, {210, 0.15f}}};
constexpr std::array<SketchPoint, 3> kBody{{{20, 0.15f}, {360, 0.70f}, {340, 0.15f}}};
constexpr std::array<SketchPoint, 6> kTail{
    {{340, 0.65f}, {380, 0.65f}, {380, 0.55f}, {360, 0.45f}, {340, 0.55f}, {340, 0.65f}}};
constexpr std::array<SketchPoint, 6> kWing{
    {{255, 0.55f}, {105, 0.55f}, {88, 0.55f}, {360, 0.15f}, {272, 0.55f}, {255, 0.55f}}};

template <std::size_t N>
std::array<ImVec2, N> place(const std::array<SketchPoint, N>& pts, ImVec2 c, float unit, float heading_deg) {
  std::array<ImVec2, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = polar(c, pts[i].r * unit, 180.0f - pts[i].n_deg + heading_deg);
  return out;
}

float sketch_unit(float r) { return r * 0.72f; }

}  // namespace

void draw_compass_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style) {
  dial_case(dl, c, r);
  const float fr = face_radius(r);
  const float lw = line_width(r);
  // 4 main divisions (N, E, S, W) and the secondary divisions every 10 degrees between them.
  for (int a = 0; a < 360; a += 5) {
    const bool main = a % 90 == 0;
    const bool secondary = a % 10 == 0;
    const float len = main ? 0.17f * r : secondary ? 0.10f * r : 0.05f * r;
    tick(dl, c, fr - len, fr, float(a), main ? colour::kMark : colour::kMarkDim,
         main        ? lw * 1.6f
         : secondary ? lw
                     : lw * 0.6f);
  }
  static const char* kCardinal[] = {"N", "E", "S", "W"};
  for (int i = 0; i < 4; ++i)
    text_centred(dl, style, r * 0.20f, polar(c, r * 0.62f, 90.0f * float(i)), colour::kMark, kCardinal[i]);
  for (int a = 30; a < 360; a += 30) {
    if (a % 90 == 0) continue;
    text_centred(dl, style, r * 0.12f, polar(c, r * 0.66f, float(a)), colour::kMarkDim, std::to_string(a / 10));
  }
  // Lubber line: the fixed index at the top.
  const ImVec2 tri[] = {polar(c, fr, -4.0f), polar(c, fr, 4.0f), polar(c, fr - 0.12f * r, 0.0f)};
  dl->AddTriangleFilled(tri[0], tri[1], tri[2], colour::kSymbol);
}

void draw_compass_indicators(ImDrawList* dl, ImVec2 c, float r, const CompassReading& reading, const GaugeStyle&) {
  const float lw = line_width(r);
  // The small needle, opposite the nose.
  const float nd = float(reading.needle_deg);
  pointer(dl, c, r * 0.76f, 0.0f, lw * 1.3f, nd, colour::kCompassNeedle);

  // The airplane sketch, rotated with the heading: Appendix A, with the nose filled.
  const float unit = sketch_unit(r);
  const float hd = float(reading.sketch_angle_deg);
  const float w = std::max(1.5f, r * 0.025f);
  const auto nose = place(kNose, c, unit, hd);
  const std::array<ImVec2, 4> nose_cw{nose[3], nose[2], nose[1], nose[0]};  // clockwise for AA
  dl->AddConvexPolyFilled(nose_cw.data(), int(nose_cw.size()), colour::kSymbol);
  dl->AddPolyline(nose.data(), int(nose.size()), colour::kSymbol, ImDrawFlags_None, w);
  const auto body = place(kBody, c, unit, hd);
  dl->AddPolyline(body.data(), int(body.size()), colour::kSymbol, ImDrawFlags_None, w);
  const auto tail = place(kTail, c, unit, hd);
  dl->AddPolyline(tail.data(), int(tail.size()), colour::kSymbol, ImDrawFlags_None, w);
  const auto wing = place(kWing, c, unit, hd);
  dl->AddPolyline(wing.data(), int(wing.size()), colour::kSymbol, ImDrawFlags_None, w);
  hub(dl, c, r * 0.05f);
}

void draw_compass(ImDrawList* dl, ImVec2 c, float r, const CompassReading& reading, const GaugeStyle& style) {
  draw_compass_face(dl, c, r, style);
  draw_compass_indicators(dl, c, r, reading, style);
}

}  // namespace gyropanel::gauges
