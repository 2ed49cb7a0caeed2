// Attitude indicator (the seed's section 3, Eqs 4-10). The sphere is drawn in the dial frame
// (x right, y up, origin at the centre) and flipped to screen coordinates at the end.
#include <algorithm>
#include <cmath>
#include <vector>

#include <imgui_internal.h>  // ImDrawListSharedData::TexUvWhitePixel for raw triangles

#include "gyropanel/gauges/gauge_common.hpp"
#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

namespace {

ImVec2 to_screen(ImVec2 c, double x, double y) { return ImVec2(float(c.x + x), float(c.y - y)); }

// Arc of the sphere from angle a0 (radians, counter-clockwise from +x in the dial frame)
// spanning span radians, closed by its chord. Triangulated as a strip that zig-zags between
// the two ends of the arc, not as a fan: each triangle then covers a thin slice, which is what
// a software rasteriser that scans every triangle's bounding box wants. No anti-aliased
// fringe is needed: the horizon line and the sphere's rim are drawn over the edges.
void fill_segment(ImDrawList* dl, ImVec2 c, double radius, double a0, double span, ImU32 col) {
  if (span <= 1e-6) return;
  const int n = std::max(3, int(span / (2.0 * units::kPi) * 128.0) + 2);
  const int m = n + 1;  // vertices
  const ImVec2 uv = dl->_Data->TexUvWhitePixel;
  dl->PrimReserve(3 * (m - 2), m);
  const auto base = ImDrawIdx(dl->_VtxCurrentIdx);
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + span * double(i) / double(n);
    dl->PrimWriteVtx(to_screen(c, radius * std::cos(a), radius * std::sin(a)), uv, col);
  }
  int i = 0, j = m - 1;
  bool front = true;
  while (j - i >= 2) {
    if (front) {
      dl->PrimWriteIdx(ImDrawIdx(base + i));
      dl->PrimWriteIdx(ImDrawIdx(base + i + 1));
      dl->PrimWriteIdx(ImDrawIdx(base + j));
      ++i;
    } else {
      dl->PrimWriteIdx(ImDrawIdx(base + i));
      dl->PrimWriteIdx(ImDrawIdx(base + j - 1));
      dl->PrimWriteIdx(ImDrawIdx(base + j));
      --j;
    }
    front = !front;
  }
}

// The sky pointer, on the gyro's card: it points up to the sky, so it turns with the horizon,
// to the left of the zero index in a right bank.
void draw_sky_pointer(ImDrawList* dl, ImVec2 c, float r, double roll_deg) {
  const float a = -float(std::fmod(roll_deg, 360.0));
  const float tip = attitude_sky_pointer_tip(r), base = tip - 0.10f * r;
  dl->AddTriangleFilled(polar(c, tip, a), polar(c, base, a + 5.5f), polar(c, base, a - 5.5f), colour::kSymbol);
}

}  // namespace

void draw_attitude_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle&) {
  dial_case(dl, c, r);
  const float fr = face_radius(r);
  const float lw = line_width(r);
  // The bank scale on the case's top arc, as on a real attitude indicator: short marks at 10
  // and 20 degrees, long ones at 30 and 60, small triangles at 45, a mark at 90, either side,
  // and the zero index at the top. No numbers: the sky pointer is read against the marks.
  for (const float side : {-1.0f, 1.0f}) {
    for (const float bank : {10.0f, 20.0f}) tick(dl, c, fr - 0.07f * r, fr, side * bank, colour::kMark, lw);
    for (const float bank : {30.0f, 60.0f, 90.0f})
      tick(dl, c, fr - 0.13f * r, fr, side * bank, colour::kMark, lw * 1.6f);
    const float a = side * 45.0f;
    dl->AddTriangleFilled(polar(c, fr, a - 2.5f), polar(c, fr, a + 2.5f), polar(c, fr - 0.07f * r, a), colour::kMark);
  }
  dl->AddTriangleFilled(polar(c, fr, -4.5f), polar(c, fr, 4.5f), polar(c, fr - 0.10f * r, 0.0f), colour::kMark);
}

void draw_attitude_indicators(ImDrawList* dl, ImVec2 c, float r, const AttitudeReading& reading,
                              const GaugeStyle& style) {
  const double rs = attitude_sphere_radius(r);
  const double pitch = std::clamp(reading.pitch_deg, -90.0, 90.0) * units::kRadPerDeg;
  const double roll = std::fmod(reading.roll_deg, 360.0) * units::kRadPerDeg;  // any roll: no tumbling

  // Eqs 6-10: the horizon chord, offset by r sin(pitch) and turned by the roll.
  const HorizonLine h = horizon_endpoints(reading.roll_deg, reading.pitch_deg, rs);
  // The sky is the arc from the chord's right-hand end counter-clockwise to its left-hand
  // end: it starts at angle roll - pitch and spans 180 + 2 pitch degrees.
  const double sky_from = roll - pitch;
  const double sky_span = units::kPi + 2.0 * pitch;
  fill_segment(dl, c, rs, sky_from, sky_span, colour::kSky);
  fill_segment(dl, c, rs, sky_from + sky_span, 2.0 * units::kPi - sky_span, colour::kGround);

  const float lw = line_width(r);
  if (std::fabs(reading.pitch_deg) < 89.9)
    dl->AddLine(to_screen(c, h.x1, h.y1), to_screen(c, h.x2, h.y2), colour::kHorizon, lw * 1.2f);

  // Pitch ladder: the line for pitch angle a sits at rs sin(a - pitch) along the sky normal
  // (the same projection as the horizon's Eq 10), parallel to the horizon.
  const double nx = -std::sin(roll), ny = std::cos(roll);  // towards the sky
  const double tx = std::cos(roll), ty = std::sin(roll);   // along the horizon, to the right
  for (int a = -90; a <= 90; a += 5) {
    if (a == 0) continue;
    const double rel = double(a) * units::kRadPerDeg - pitch;
    if (std::fabs(rel) >= units::kPi / 2.0) continue;
    const double s = rs * std::sin(rel);
    if (std::fabs(s) > rs * 0.72) continue;
    if (a % 10 != 0 && std::fabs(rel) > 25.0 * units::kRadPerDeg) continue;
    const bool labelled = a % 10 == 0;
    const double chord = std::sqrt(std::max(0.0, rs * rs - s * s)) * 0.85;
    const double half = std::min(chord, rs * (labelled ? (a % 30 == 0 ? 0.32 : 0.22) : 0.11));
    const double mx = nx * s, my = ny * s;
    const ImU32 col = colour::kHorizon;
    dl->AddLine(to_screen(c, mx + tx * half, my + ty * half), to_screen(c, mx - tx * half, my - ty * half), col,
                labelled ? lw : lw * 0.7f);
    if (labelled && half > rs * 0.2) {
      const std::string label = std::to_string(std::abs(a));
      const double off = half + rs * 0.12;
      text_centred(dl, style, r * 0.085f, to_screen(c, mx + tx * off, my + ty * off), col, label);
      text_centred(dl, style, r * 0.085f, to_screen(c, mx - tx * off, my - ty * off), col, label);
    }
  }

  // The fixed aircraft: wings, the nose dot, and a thin ring around the sphere.
  dl->AddCircle(c, float(rs), colour::kBezelEdge, 96, lw);
  draw_sky_pointer(dl, c, r, reading.roll_deg);
  const float wing_in = float(rs) * 0.18f, wing_out = float(rs) * 0.60f;
  const float wt = std::max(2.0f, r * 0.035f);
  dl->AddLine(ImVec2(c.x - wing_out, c.y), ImVec2(c.x - wing_in, c.y), colour::kSymbol, wt);
  dl->AddLine(ImVec2(c.x - wing_in, c.y), ImVec2(c.x - wing_in * 0.6f, c.y + wing_in * 0.5f), colour::kSymbol, wt);
  dl->AddLine(ImVec2(c.x + wing_out, c.y), ImVec2(c.x + wing_in, c.y), colour::kSymbol, wt);
  dl->AddLine(ImVec2(c.x + wing_in, c.y), ImVec2(c.x + wing_in * 0.6f, c.y + wing_in * 0.5f), colour::kSymbol, wt);
  dl->AddCircleFilled(c, std::max(2.0f, r * 0.03f), colour::kSymbol, 16);
}

void draw_attitude(ImDrawList* dl, ImVec2 c, float r, const AttitudeReading& reading, const GaugeStyle& style) {
  draw_attitude_face(dl, c, r, style);
  draw_attitude_indicators(dl, c, r, reading, style);
}

void draw_attitude_flags(ImDrawList* dl, ImVec2 c, float r, const RealReadings& readings, const GaugeStyle& style) {
  if (readings.ai_caged) draw_flag(dl, style, ImVec2(c.x, c.y - r * 0.40f), flag_size_px(r), "CAGED");
}

}  // namespace gyropanel::gauges
