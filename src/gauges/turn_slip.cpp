// Turn-and-slip indicator (the seed's section 4).
#include <algorithm>
#include <cmath>

#include "gyropanel/gauges/gauge_common.hpp"
#include "gyropanel/gauges/gauges.hpp"

namespace gyropanel::gauges {

namespace {
constexpr float kScaleHalfDeg = 60.0f;  // the scale spans -60 ... +60 degrees of needle
}  // namespace

BallTube ball_tube(ImVec2 c, float r) {
  BallTube t;
  t.radius = 1.45f * r;
  t.centre = ImVec2(c.x, c.y + 0.58f * r - t.radius);
  t.half_angle = 17.0f;
  t.ball_radius = 0.075f * r;
  return t;
}

ImVec2 ball_position(const BallTube& tube, double ball) {
  // The ball rolls along the tube's arc; at +-1 it touches the tube's ends.
  const float stop = tube.half_angle - (tube.ball_radius / tube.radius) / kRadPerDegF * 1.1f;
  const float a = float(std::clamp(ball, -1.0, 1.0)) * stop;  // degrees from straight down
  return ImVec2(tube.centre.x + tube.radius * std::sin(a * kRadPerDegF),
                tube.centre.y + tube.radius * std::cos(a * kRadPerDegF));
}

void draw_turn_slip_face(ImDrawList* dl, ImVec2 c, float r, const GaugeStyle& style) {
  dial_case(dl, c, r);
  const float lw = line_width(r);
  const float sr = turn_scale_radius(r);
  // 6 main divisions over the scale, 5 subdivisions in each.
  graduate(dl, c, sr, 0.10f * r, 0.05f * r, -kScaleHalfDeg, kScaleHalfDeg, 6, 5, colour::kMark, lw * 1.3f, lw * 0.7f);
  // Standard-rate marks (the "doghouses"), where the needle stands in a 3 deg/s turn.
  for (float side : {-1.0f, 1.0f}) {
    const float a = side * float(kStandardRateNeedleDeg);
    const ImVec2 q[] = {polar(c, sr - 0.28f * r, a - 3.5f), polar(c, sr - 0.28f * r, a + 3.5f),
                        polar(c, sr - 0.12f * r, a + 3.5f), polar(c, sr - 0.12f * r, a - 3.5f)};
    const ImVec2 cw[] = {q[3], q[2], q[1], q[0]};
    dl->AddConvexPolyFilled(cw, 4, colour::kMark);
  }
  // The centre index, straight up.
  tick(dl, c, sr - 0.28f * r, sr - 0.12f * r, 0.0f, colour::kMark, lw * 2.0f);
  // L and R, with the arrows that say which way the needle moves.
  const float ts = r * 0.16f;
  text_centred(dl, style, ts, polar(c, r * 0.50f, -75.0f), colour::kMark, "L");
  text_centred(dl, style, ts, polar(c, r * 0.50f, 75.0f), colour::kMark, "R");
  for (float side : {-1.0f, 1.0f}) {
    const ImVec2 base = polar(c, r * 0.50f, side * 75.0f);
    const float x0 = base.x + side * r * 0.10f, x1 = base.x + side * r * 0.20f;
    dl->AddTriangleFilled(ImVec2(x1, base.y), ImVec2(x0, base.y - r * 0.045f), ImVec2(x0, base.y + r * 0.045f),
                          colour::kMarkDim);
  }
  text_centred(dl, style, r * 0.09f, ImVec2(c.x, c.y + r * 0.27f), colour::kMarkDim, "2 MIN");
  text_centred(dl, style, r * 0.08f, ImVec2(c.x, c.y + r * 0.76f), colour::kMarkDim, "TURN & SLIP");

  // The ball's curved glass tube, with the two centring lines.
  const BallTube t = ball_tube(c, r);
  const float half = t.ball_radius * 1.25f;
  const int n = 40;
  for (int i = 0; i < n; ++i) {
    const float a0 = (-t.half_angle + 2.0f * t.half_angle * float(i) / float(n)) * kRadPerDegF;
    const float a1 = (-t.half_angle + 2.0f * t.half_angle * float(i + 1) / float(n)) * kRadPerDegF;
    const auto at = [&](float a, float rr) {
      return ImVec2(t.centre.x + rr * std::sin(a), t.centre.y + rr * std::cos(a));
    };
    const ImVec2 q[] = {at(a0, t.radius - half), at(a1, t.radius - half), at(a1, t.radius + half),
                        at(a0, t.radius + half)};
    dl->AddConvexPolyFilled(q, 4, IM_COL32(196, 200, 186, 255));
  }
  const ImVec2 mid = ball_position(t, 0.0);
  for (float side : {-1.0f, 1.0f}) {
    const float x = mid.x + side * t.ball_radius * 1.15f;
    dl->AddLine(ImVec2(x, mid.y - half * 1.2f), ImVec2(x, mid.y + half * 1.2f), IM_COL32(20, 20, 20, 255), lw * 0.8f);
  }
}

void draw_turn_slip_indicators(ImDrawList* dl, ImVec2 c, float r, const TurnSlipReading& reading, const GaugeStyle&) {
  const BallTube t = ball_tube(c, r);
  dl->AddCircleFilled(ball_position(t, reading.ball), t.ball_radius, IM_COL32(10, 10, 10, 255), 24);
  const float a = std::clamp(float(reading.needle_deg), -kScaleHalfDeg, kScaleHalfDeg);
  pointer(dl, c, turn_needle_length(r), r * 0.10f, std::max(1.5f, r * 0.03f), a, colour::kNeedle);
  hub(dl, c, r * 0.07f);
}

void draw_turn_slip(ImDrawList* dl, ImVec2 c, float r, const TurnSlipReading& reading, const GaugeStyle& style) {
  draw_turn_slip_face(dl, c, r, style);
  draw_turn_slip_indicators(dl, c, r, reading, style);
}

void draw_turn_slip_flags(ImDrawList* dl, ImVec2 c, float r, const RealReadings& readings, const GaugeStyle& style) {
  if (readings.turn_off_flag) draw_flag(dl, style, ImVec2(c.x - r * 0.45f, c.y + r * 0.18f), flag_size_px(r), "OFF");
}

}  // namespace gyropanel::gauges
