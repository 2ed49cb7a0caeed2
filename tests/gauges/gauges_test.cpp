// Pure geometry of the gauges: no renderer, no window.
#include <gtest/gtest.h>

#include <cmath>

#include "gyropanel/gauges/gauges.hpp"
#include "gyropanel/gauges/panel.hpp"

namespace gyropanel::gauges {
namespace {

TEST(DialGeometry, PolarIsClockwiseFromTwelve) {
  const ImVec2 c(100, 100);
  const ImVec2 up = polar(c, 10, 0), right = polar(c, 10, 90), down = polar(c, 10, 180);
  EXPECT_NEAR(up.x, 100, 1e-4);
  EXPECT_NEAR(up.y, 90, 1e-4);  // screen y grows downwards
  EXPECT_NEAR(right.x, 110, 1e-4);
  EXPECT_NEAR(down.y, 110, 1e-4);
}

TEST(DialGeometry, ValueAngleIsLinearAndClamped) {
  EXPECT_FLOAT_EQ(value_angle(50, 0, 100, -135, 135), 0.0f);
  EXPECT_FLOAT_EQ(value_angle(-10, 0, 100, -135, 135), -135.0f);
  EXPECT_FLOAT_EQ(value_angle(1e9, 0, 100, -135, 135), 135.0f);
}

TEST(DialGeometry, NiceStepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_step(200, 9), 25.0);
  EXPECT_DOUBLE_EQ(nice_step(0.5, 5), 0.1);
  EXPECT_DOUBLE_EQ(nice_step(3000, 4), 1000.0);
  EXPECT_DOUBLE_EQ(nice_step(100, 8), 20.0);
}

TEST(TurnSlip, BallMovesRightForPositiveAndStopsAtTheTubeEnds) {
  const auto t = ball_tube(ImVec2(200, 200), 100);
  const ImVec2 mid = ball_position(t, 0), right = ball_position(t, 1), left = ball_position(t, -1);
  EXPECT_NEAR(mid.x, 200, 1e-3);
  EXPECT_GT(right.x, mid.x);
  EXPECT_LT(left.x, mid.x);
  EXPECT_NEAR(right.x - mid.x, mid.x - left.x, 1e-3);
  EXPECT_LT(right.y, mid.y);  // the tube curves up at its ends, like a level's
  const ImVec2 beyond = ball_position(t, 5);
  EXPECT_NEAR(beyond.x, right.x, 1e-4);
  // Inside the tube: the ball's edge stays within the arc's half angle.
  const float a = std::atan2(right.x - t.centre.x, right.y - t.centre.y) * 180.0f / 3.14159265f;
  EXPECT_LT(a + t.ball_radius / t.radius * 180.0f / 3.14159265f, t.half_angle + 1e-3f);
}

TEST(Clock, FormatsMinutesAndSecondsThenHoursPastAnHour) {
  EXPECT_EQ(format_clock(0), "00:00");
  EXPECT_EQ(format_clock(754.9), "12:34");
  EXPECT_EQ(format_clock(3723), "1:02:03");
}

TEST(Instruments, NamesRoundTripForTheRenderCommand) {
  for (const auto& n : instrument_names()) {
    const auto id = parse_instrument(n);
    ASSERT_TRUE(id) << n;
    EXPECT_EQ(instrument_name(*id), n);
  }
  EXPECT_EQ(parse_instrument("turn-slip"), InstrumentId::TurnSlip);
  EXPECT_FALSE(parse_instrument("radar"));
}

TEST(Layout, SingleInstrumentIsCentredAndFills) {
  const auto l = layout_single(InstrumentId::Compass, ImVec2(0, 0), ImVec2(400, 300), 3);
  ASSERT_EQ(l.slots.size(), 1u);
  EXPECT_FLOAT_EQ(l.slots[0].centre.x, 200);
  EXPECT_FLOAT_EQ(l.slots[0].centre.y, 150);
  EXPECT_GT(l.slots[0].radius, 140);
  EXPECT_LE(l.slots[0].radius, 150);
  const auto fuel = layout_single(InstrumentId::Fuel, ImVec2(0, 0), ImVec2(900, 300), 3);
  EXPECT_EQ(fuel.slots.size(), 3u);
}

TEST(Layout, PanelKeepsItsShapeAndPlacesThePaperArrangement) {
  const auto l = layout_panel(ImVec2(0, 0), ImVec2(2000, 800), 3);  // wide: pillarboxed
  EXPECT_NEAR((l.max.x - l.min.x) / (l.max.y - l.min.y), 1.6, 0.01);
  const auto find = [&](InstrumentId id) {
    for (const auto& s : l.slots)
      if (s.id == id) return s;
    return Slot{};
  };
  // Left: RPM and airspeed above the fuel dials; right: altimeter, VSI, turn-and-slip, then
  // compass, attitude, Mach; bottom: the bars.
  EXPECT_LT(find(InstrumentId::Rpm).centre.x, find(InstrumentId::Altimeter).centre.x);
  EXPECT_LT(find(InstrumentId::Airspeed).centre.y, find(InstrumentId::Fuel).centre.y);
  EXPECT_LT(find(InstrumentId::Altimeter).centre.x, find(InstrumentId::Vsi).centre.x);
  EXPECT_LT(find(InstrumentId::Vsi).centre.x, find(InstrumentId::TurnSlip).centre.x);
  EXPECT_LT(find(InstrumentId::Altimeter).centre.y, find(InstrumentId::Compass).centre.y);
  EXPECT_LT(find(InstrumentId::Compass).centre.x, find(InstrumentId::Attitude).centre.x);
  EXPECT_LT(find(InstrumentId::Attitude).centre.x, find(InstrumentId::Mach).centre.x);
  EXPECT_GT(find(InstrumentId::Temperature).min.y, find(InstrumentId::Compass).max.y);
  EXPECT_GT(find(InstrumentId::Pressure).min.y, find(InstrumentId::Temperature).max.y);
}

TEST(FaceKey, ChangesWithUnitsAndSizeButNotWithTheReadings) {
  const auto a = layout_panel(ImVec2(0, 0), ImVec2(1280, 800), 3);
  const auto b = layout_panel(ImVec2(0, 0), ImVec2(1000, 625), 3);
  PanelData d;
  GaugeStyle aviation, si;
  si.units = UnitSystem::Si;
  EXPECT_EQ(face_key(a.slots[0], aviation, d), face_key(a.slots[0], aviation, d));
  EXPECT_NE(face_key(a.slots[0], aviation, d), face_key(a.slots[0], si, d));
  EXPECT_NE(face_key(a.slots[0], aviation, d), face_key(b.slots[0], aviation, d));
  d.readings.rpm_ind = 2500;  // readings are not part of a face
  EXPECT_EQ(face_key(a.slots[0], aviation, PanelData{}), face_key(a.slots[0], aviation, d));
}

}  // namespace
}  // namespace gyropanel::gauges
