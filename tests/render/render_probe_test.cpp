// Pixel probes on instruments rendered headless through SDL's software renderer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/instruments.hpp"
#include "support/probe_support.hpp"

namespace gyropanel::test {
namespace {

using gauges::InstrumentId;

gauges::PanelData with_attitude(double roll, double pitch) {
  gauges::PanelData d;
  d.readings.ai_roll_deg = roll;
  d.readings.ai_pitch_deg = pitch;
  return d;
}

gauges::PanelData with_heading(double heading) {
  gauges::PanelData d;
  d.readings.compass_ind_deg = heading;
  return d;
}

// The first row (from the top) at column x where the sphere turns from sky to ground.
int horizon_row(const render::Image& img, int x, int y0, int y1) {
  for (int y = y0; y < y1; ++y)
    if (is_ground(img.at(x, y))) return y;
  return -1;
}

TEST(AttitudeProbe, LevelFlightHasSkyAboveAndGroundBelow) {
  const auto img = render_instrument(InstrumentId::Attitude, with_attitude(0, 0), 400, "attitude-level");
  const Dial d = dial_of(InstrumentId::Attitude);
  const float rs = gauges::attitude_sphere_radius(d.r);
  for (float x : {-0.5f, 0.0f, 0.5f}) {
    EXPECT_TRUE(is_sky(img.at(int(d.cx + x * rs), int(d.cy - 0.4f * rs)))) << x;
    EXPECT_TRUE(is_ground(img.at(int(d.cx + x * rs), int(d.cy + 0.4f * rs)))) << x;
  }
}

TEST(AttitudeProbe, RightBankRaisesTheHorizonOnTheRight) {
  const auto img = render_instrument(InstrumentId::Attitude, with_attitude(30, 0), 400, "attitude-right-bank");
  const Dial d = dial_of(InstrumentId::Attitude);
  const float rs = gauges::attitude_sphere_radius(d.r);
  // Right of centre, a little above it: ground now (the horizon rose there).
  EXPECT_TRUE(is_ground(img.at(int(d.cx + 0.5f * rs), int(d.cy - 0.15f * rs))));
  // Left of centre, a little below it: sky (the horizon sank there).
  EXPECT_TRUE(is_sky(img.at(int(d.cx - 0.5f * rs), int(d.cy + 0.15f * rs))));
  const int right = horizon_row(img, int(d.cx + 0.5f * rs), int(d.cy - 0.9f * rs), int(d.cy + 0.9f * rs));
  const int left = horizon_row(img, int(d.cx - 0.5f * rs), int(d.cy - 0.9f * rs), int(d.cy + 0.9f * rs));
  ASSERT_GT(right, 0);
  ASSERT_GT(left, 0);
  EXPECT_LT(right, left);  // screen y grows downwards: the right end is higher
  // The slope is the bank: tan(30 deg) over the probe spacing, within a few pixels.
  EXPECT_NEAR(double(left - right), std::tan(30.0 * 3.14159265 / 180.0) * rs, 4.0);
}

TEST(AttitudeProbe, LeftBankRaisesTheHorizonOnTheLeft) {
  const auto img = render_instrument(InstrumentId::Attitude, with_attitude(-30, 0));
  const Dial d = dial_of(InstrumentId::Attitude);
  const float rs = gauges::attitude_sphere_radius(d.r);
  const int right = horizon_row(img, int(d.cx + 0.5f * rs), int(d.cy - 0.9f * rs), int(d.cy + 0.9f * rs));
  const int left = horizon_row(img, int(d.cx - 0.5f * rs), int(d.cy - 0.9f * rs), int(d.cy + 0.9f * rs));
  EXPECT_GT(right, left);
}

TEST(AttitudeProbe, NoseUpPutsSkyAtTheCentre) {
  const auto img = render_instrument(InstrumentId::Attitude, with_attitude(0, 20), 400, "attitude-nose-up");
  const Dial d = dial_of(InstrumentId::Attitude);
  const float rs = gauges::attitude_sphere_radius(d.r);
  // Just above and below the nose dot (the ladder's 5-degree marks sit at +-0.087 rs).
  EXPECT_TRUE(is_sky(img.at(int(d.cx), int(d.cy - 0.06f * rs))));
  EXPECT_TRUE(is_sky(img.at(int(d.cx), int(d.cy + 0.06f * rs))));
  // The horizon is r sin(20 deg) below the centre (Eq 10); the first ground row lies half
  // the white horizon line's width (about 5 px here) below it.
  const int row = horizon_row(img, int(d.cx - 0.45f * rs), int(d.cy - 0.9f * rs), int(d.cy + 0.9f * rs));
  EXPECT_NEAR(double(row) - d.cy, std::sin(20.0 * 3.14159265 / 180.0) * rs + 2.5, 2.0);
}

TEST(AttitudeProbe, NoseDownPutsGroundAtTheCentre) {
  const auto img = render_instrument(InstrumentId::Attitude, with_attitude(0, -20));
  const Dial d = dial_of(InstrumentId::Attitude);
  const float rs = gauges::attitude_sphere_radius(d.r);
  EXPECT_TRUE(is_ground(img.at(int(d.cx), int(d.cy - 0.06f * rs))));
  EXPECT_TRUE(is_ground(img.at(int(d.cx), int(d.cy + 0.06f * rs))));
}

TEST(AttitudeProbe, RollsAFullTurnWithoutTumbling) {
  const Dial d = dial_of(InstrumentId::Attitude);
  const float rs = gauges::attitude_sphere_radius(d.r);
  // Inverted: sky below, ground above.
  const auto inverted = render_instrument(InstrumentId::Attitude, with_attitude(180, 0), 400, "attitude-inverted");
  EXPECT_TRUE(is_ground(inverted.at(int(d.cx), int(d.cy - 0.4f * rs))));
  EXPECT_TRUE(is_sky(inverted.at(int(d.cx), int(d.cy + 0.4f * rs))));
  // Knife edge right (90): sky on the left, ground on the right.
  const auto knife = render_instrument(InstrumentId::Attitude, with_attitude(90, 0), 400, "attitude-knife-edge");
  // (Probes clear of the fixed wings at the centre row and of the now vertical ladder.)
  EXPECT_TRUE(is_sky(knife.at(int(d.cx - 0.42f * rs), int(d.cy + 0.62f * rs))));
  EXPECT_TRUE(is_ground(knife.at(int(d.cx + 0.42f * rs), int(d.cy + 0.62f * rs))));
  // 360 and -720 look like level flight.
  for (double roll : {360.0, -720.0}) {
    const auto img = render_instrument(InstrumentId::Attitude, with_attitude(roll, 0));
    EXPECT_TRUE(is_sky(img.at(int(d.cx), int(d.cy - 0.4f * rs)))) << roll;
    EXPECT_TRUE(is_ground(img.at(int(d.cx), int(d.cy + 0.4f * rs)))) << roll;
  }
}

TEST(AttitudeProbe, VerticalPitchShowsOnlySkyOrOnlyGround) {
  const Dial d = dial_of(InstrumentId::Attitude);
  const float rs = gauges::attitude_sphere_radius(d.r);
  for (double roll : {0.0, 45.0}) {
    const auto up = render_instrument(InstrumentId::Attitude, with_attitude(roll, 90), 400,
                                      roll == 0 ? "attitude-vertical-up" : "");
    const auto down = render_instrument(InstrumentId::Attitude, with_attitude(roll, -90));
    // Probes along the horizon direction, beyond the ladder's lines and labels.
    const float tx = float(std::cos(roll * 3.14159265 / 180.0)), ty = float(std::sin(roll * 3.14159265 / 180.0));
    for (float k : {-0.8f, 0.8f}) {
      const int x = int(d.cx + k * rs * tx), y = int(d.cy - k * rs * ty);
      EXPECT_TRUE(is_sky(up.at(x, y))) << roll << " " << k;
      EXPECT_TRUE(is_ground(down.at(x, y))) << roll << " " << k;
    }
    for (float y : {-0.3f, 0.3f}) {
      if (roll != 0.0) continue;
      EXPECT_TRUE(is_sky(up.at(int(d.cx + 0.75f * rs), int(d.cy + y * rs)))) << y;
      EXPECT_TRUE(is_ground(down.at(int(d.cx - 0.75f * rs), int(d.cy + y * rs)))) << y;
    }
  }
}

TEST(CompassProbe, SketchNoseAtEastForHeading90) {
  const Dial d = dial_of(InstrumentId::Compass);
  const float unit = d.r * 0.72f;  // the sketch's unit length (compass.cpp)
  const auto east = render_instrument(InstrumentId::Compass, with_heading(90), 400, "compass-090");
  EXPECT_TRUE(is_symbol(at_polar(east, d, 0.45f * unit, 90.0f)));
  const auto north = render_instrument(InstrumentId::Compass, with_heading(0), 400, "compass-000");
  EXPECT_TRUE(is_symbol(at_polar(north, d, 0.45f * unit, 0.0f)));
  // Heading 180: nothing of the sketch at that point east of the centre.
  const auto south = render_instrument(InstrumentId::Compass, with_heading(180));
  EXPECT_FALSE(is_symbol(at_polar(south, d, 0.45f * unit, 90.0f)));
  // Unwrapped headings from the table: -270 is east as well.
  const auto unwrapped = render_instrument(InstrumentId::Compass, with_heading(-270));
  EXPECT_TRUE(is_symbol(at_polar(unwrapped, d, 0.45f * unit, 90.0f)));
}

TEST(CompassProbe, SmallNeedlePointsOppositeTheNose) {
  const Dial d = dial_of(InstrumentId::Compass);
  const auto west = render_instrument(InstrumentId::Compass, with_heading(90));
  EXPECT_TRUE(is_red(at_polar(west, d, 0.65f * d.r, 270.0f)));
  EXPECT_FALSE(is_red(at_polar(west, d, 0.65f * d.r, 90.0f)));
  const auto east = render_instrument(InstrumentId::Compass, with_heading(270));
  EXPECT_TRUE(is_red(at_polar(east, d, 0.65f * d.r, 90.0f)));
}

// The dial angle of the white thing crossing the circle of radius dist, by centroid.
double white_angle(const render::Image& img, const Dial& d, float dist, float from, float to) {
  double sum = 0, n = 0;
  for (float a = from; a <= to; a += 0.25f)
    if (is_white(at_polar(img, d, dist, a))) {
      sum += a;
      n += 1;
    }
  return n > 0 ? sum / n : 1e9;
}

TEST(TurnSlipProbe, NeedleOnTheStandardRateMarkAt3DegreesPerSecond) {
  gauges::PanelData data;
  data.readings.turn_ind_dps = 3.0;
  const auto img = render_instrument(InstrumentId::TurnSlip, data, 400, "turn-slip-standard-rate");
  const Dial d = dial_of(InstrumentId::TurnSlip);
  const double needle = white_angle(img, d, 0.45f * d.r, -70.0f, 70.0f);
  // The standard-rate mark, beyond the needle's tip.
  const float mark_r = gauges::turn_scale_radius(d.r) - 0.14f * d.r;
  ASSERT_GT(mark_r, gauges::turn_needle_length(d.r));
  const double mark = white_angle(img, d, mark_r, 5.0f, 40.0f);
  EXPECT_NEAR(needle, kStandardRateNeedleDeg, 1.0);
  EXPECT_NEAR(mark, kStandardRateNeedleDeg, 1.0);
  // Straight flight: the needle is vertical.
  gauges::PanelData straight;
  straight.readings.turn_ind_dps = 0.0;
  const auto img0 = render_instrument(InstrumentId::TurnSlip, straight);
  EXPECT_NEAR(white_angle(img0, d, 0.45f * d.r, -70.0f, 70.0f), 0.0, 1.0);
}

TEST(TurnSlipProbe, BallSitsWhereTheReadingSays) {
  const Dial d = dial_of(InstrumentId::TurnSlip);
  const ImVec2 c(d.cx, d.cy);
  const auto tube = gauges::ball_tube(c, d.r);
  for (double ball : {-1.0, 0.0, 0.6}) {
    gauges::PanelData data;
    data.readings.ball_ind = ball;
    const auto img = render_instrument(InstrumentId::TurnSlip, data);
    const ImVec2 p = gauges::ball_position(tube, ball);
    const auto px = img.at(int(p.x), int(p.y));
    EXPECT_LT(px.r + px.g + px.b, 60) << ball;  // the black ball
    // And the tube is light where the ball is not (mirror position).
    if (ball != 0.0) {
      const ImVec2 q = gauges::ball_position(tube, -ball);
      const auto qx = img.at(int(q.x), int(q.y));
      EXPECT_GT(qx.r + qx.g + qx.b, 400) << ball;
    }
  }
}

TEST(RoundGaugeProbe, VsiNeedleAtNineOClockWhenLevel) {
  const Dial d = dial_of(InstrumentId::Vsi);
  gauges::PanelData data;
  const auto img = render_instrument(InstrumentId::Vsi, data, 400, "vsi-zero");
  EXPECT_NEAR(white_angle(img, d, 0.5f * d.r, 250.0f, 290.0f), 270.0, 1.0);
}

TEST(RoundGaugeProbe, AltimeterPointersForThreeThousandFeet) {
  const Dial d = dial_of(InstrumentId::Altimeter);
  gauges::PanelData data;
  data.readings.altimeter_ft = 3250.0;
  const auto img = render_instrument(InstrumentId::Altimeter, data, 400, "altimeter-3250");
  // Long pointer at 250 ft = 90 degrees; the short one at 3 250 / 10 000 of a turn = 117.
  // (At 0.765 r: beyond the digits, inside the ticks.)
  EXPECT_NEAR(white_angle(img, d, 0.765f * d.r, 45.0f, 100.0f), 90.0, 1.5);
  EXPECT_NEAR(white_angle(img, d, 0.40f * d.r, 100.0f, 135.0f), 117.0, 2.0);
}

}  // namespace
}  // namespace gyropanel::test

namespace gyropanel::test {
namespace {

gauges::PanelData with_heading_indicator(double heading) {
  gauges::PanelData d;
  d.readings.heading_ind_deg = heading;
  return d;
}

// White pixels (the cardinal letters; the other labels are dimmer) near dial angle `angle`
// on the card's label circle.
int white_near(const render::Image& img, const Dial& d, float dist, float angle) {
  int n = 0;
  for (float a = angle - 8; a <= angle + 8; a += 0.5f)
    for (float dd = -0.06f; dd <= 0.06f; dd += 0.01f) n += is_white(at_polar(img, d, dist + dd * d.r, a)) ? 1 : 0;
  return n;
}

TEST(HeadingIndicatorProbe, TheCardTurnsOppositeTheHeading) {
  const Dial d = dial_of(gauges::InstrumentId::HeadingIndicator);
  const float label_r = gauges::face_radius(d.r) - 0.08f * d.r - 0.27f * d.r;  // heading_indicator.cpp
  const auto north =
      render_instrument(gauges::InstrumentId::HeadingIndicator, with_heading_indicator(0), 400, "hi-000");
  const auto right30 =
      render_instrument(gauges::InstrumentId::HeadingIndicator, with_heading_indicator(30), 400, "hi-030");
  // Heading 0: the cardinal letters at 0, 90, 180, 270; heading 30: the card turned 30
  // degrees to the left, so "N" sits at dial angle 330 and nothing bright at 30.
  for (float a : {0.0f, 90.0f, 180.0f, 270.0f}) {
    EXPECT_GT(white_near(north, d, label_r, a), 10) << a;
    EXPECT_GT(white_near(right30, d, label_r, a - 30.0f), 10) << a;
    EXPECT_EQ(white_near(right30, d, label_r, a + 30.0f), 0) << a;
  }
  // The fixed airplane stays put.
  EXPECT_TRUE(is_symbol(north.at(int(d.cx), int(d.cy - 0.25f * d.r))));
  EXPECT_TRUE(is_symbol(right30.at(int(d.cx), int(d.cy - 0.25f * d.r))));
}

TEST(FlagProbe, TheTurnCoordinatorShowsOffWithoutPower) {
  const Dial d = dial_of(gauges::InstrumentId::TurnSlip);
  gauges::PanelData powered, off;
  off.readings.turn_off_flag = true;
  const auto a = render_instrument(gauges::InstrumentId::TurnSlip, powered, 400);
  const auto b = render_instrument(gauges::InstrumentId::TurnSlip, off, 400);
  const int x = int(d.cx - 0.45f * d.r), y = int(d.cy + 0.18f * d.r);
  EXPECT_FALSE(is_red(a.at(x - int(0.08f * d.r), y)));
  EXPECT_TRUE(is_red(b.at(x - int(0.08f * d.r), y)));
}

// Red pixels where the attitude and RPM dials put their flags: a band across the dial at
// 0.40 of its radius above the centre.
int red_above_centre(const render::Image& img, const Dial& d) {
  int n = 0;
  for (int y = int(d.cy - 0.46f * d.r); y <= int(d.cy - 0.34f * d.r); ++y)
    for (int x = int(d.cx - 0.3f * d.r); x <= int(d.cx + 0.3f * d.r); ++x) n += is_red(img.at(x, y)) ? 1 : 0;
  return n;
}

TEST(FlagProbe, TheAttitudeIndicatorShowsCagedWhileItsKnobIsPulled) {
  const Dial d = dial_of(gauges::InstrumentId::Attitude);
  gauges::PanelData free, caged;
  caged.readings.ai_caged = true;
  const auto a = render_instrument(gauges::InstrumentId::Attitude, free, 400);
  const auto b = render_instrument(gauges::InstrumentId::Attitude, caged, 400, "attitude-caged");
  // The flag's red box, above the centre.
  EXPECT_EQ(red_above_centre(a, d), 0);
  EXPECT_GT(red_above_centre(b, d), 200);
}

TEST(FlagProbe, TheRpmDialShowsNoFuelOnceTheEngineStopped) {
  const Dial d = dial_of(gauges::InstrumentId::Rpm);
  gauges::PanelData running, stopped;
  stopped.readings.engine_stopped = true;
  const auto a = render_instrument(gauges::InstrumentId::Rpm, running, 400);
  const auto b = render_instrument(gauges::InstrumentId::Rpm, stopped, 400, "rpm-no-fuel");
  EXPECT_EQ(red_above_centre(a, d), 0);
  EXPECT_GT(red_above_centre(b, d), 200);
}

// ---- an aircraft without an engine: blank plates where the tachometer and fuel dials are ----

bool is_blank_plate(render::Image::Rgb p) {
  // gauges::kBlankPlate (58, 60, 66); a dial's face is near black.
  return std::abs(p.r - 58) <= 6 && std::abs(p.g - 60) <= 6 && std::abs(p.b - 66) <= 6;
}

render::Image render_with(gauges::InstrumentId id, const gauges::PanelData& data, const AircraftProfile& profile,
                          int tank_count, const std::string& png_name) {
  render::OffscreenRenderer r(400, 400);
  const auto layout = gauges::layout_single(id, ImVec2(0, 0), ImVec2(400.0f, 400.0f), tank_count);
  r.render(layout, data, gauges::UnitSystem::Aviation, &profile);
  if (const char* dir = std::getenv("GYROPANEL_PROBE_PNG_DIR"); dir) r.write_png(std::string(dir) + "/" + png_name);
  return r.read();
}

TEST(NoEngineProbe, TheGlidersRpmSlotIsABlankPlateWithNoNeedle) {
  const AircraftProfile& glider = *bundled_aircraft_profile("glider");
  gauges::PanelData d;
  d.readings.rpm_ind = 2000.0;  // even if a reading said so, no needle is drawn
  const Dial dial = dial_of(InstrumentId::Rpm);
  const float needle_deg = -135.0f + 270.0f * 2000.0f / 3000.0f;  // the trainer's 3000 rpm dial
  const auto trainer = render_with(InstrumentId::Rpm, d, default_aircraft_profile(), 3, "rpm-trainer.png");
  EXPECT_TRUE(is_white(at_polar(trainer, dial, 0.5f * dial.r, needle_deg)));
  EXPECT_FALSE(is_blank_plate(at_polar(trainer, dial, 0.5f * dial.r, 0.0f)));
  const auto plate = render_with(InstrumentId::Rpm, d, glider, 0, "rpm-glider.png");
  for (const float a : {0.0f, needle_deg, 180.0f, 270.0f})
    EXPECT_TRUE(is_blank_plate(at_polar(plate, dial, 0.5f * dial.r, a))) << a;
  // Its label: light pixels across the middle, where the trainer's hub and needle are.
  int light = 0;
  for (int x = int(dial.cx - 0.4f * dial.r); x < int(dial.cx + 0.4f * dial.r); ++x)
    for (int y = int(dial.cy - 0.1f * dial.r); y < int(dial.cy + 0.1f * dial.r); ++y) light += plate.at(x, y).r > 120;
  EXPECT_GT(light, 50);
}

TEST(NoEngineProbe, TheGlidersFuelSlotIsABlankPlateAndThePanelKeepsIt) {
  const AircraftProfile& glider = *bundled_aircraft_profile("glider");
  const auto plate = render_with(InstrumentId::Fuel, gauges::PanelData{}, glider, 0, "fuel-glider.png");
  const auto l = gauges::layout_single(InstrumentId::Fuel, ImVec2(0, 0), ImVec2(400.0f, 400.0f), 0);
  ASSERT_EQ(l.slots.size(), 1u);
  const Dial dial{l.slots[0].centre.x, l.slots[0].centre.y, l.slots[0].radius};
  EXPECT_TRUE(is_blank_plate(at_polar(plate, dial, 0.5f * dial.r, 0.0f)));
  // The whole panel has one fuel slot for no tanks, and one per tank otherwise.
  const auto count = [](const gauges::PanelLayout& p) {
    return std::count_if(p.slots.begin(), p.slots.end(),
                         [](const gauges::Slot& s) { return s.id == InstrumentId::Fuel; });
  };
  EXPECT_EQ(count(gauges::layout_panel(ImVec2(0, 0), ImVec2(1280, 800), 0)), 1);
  EXPECT_EQ(count(gauges::layout_panel(ImVec2(0, 0), ImVec2(1280, 800), 3)), 3);
}

}  // namespace
}  // namespace gyropanel::test
