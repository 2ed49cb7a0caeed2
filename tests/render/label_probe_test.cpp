// Pixel probes: no pointer is drawn over a label or a read-out. Each case turns a pointer
// straight at a label's place on the dial and looks for the pointer's colour inside the middle
// of the label's box (the box is wider than the probed area, so the probe holds only the
// label's plate and letters).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "gyropanel/model/aircraft_profile.hpp"
#include "support/probe_support.hpp"

namespace gyropanel::test {
namespace {

using gauges::InstrumentId;

// The pointers' colours: the white needles (250, 250, 250; the letters are at most 235) and
// the clock's red second hand.
bool is_pointer(render::Image::Rgb p) { return (p.r >= 245 && p.g >= 245 && p.b >= 245) || is_red(p); }

// Pointer pixels in the rectangle centred (dx, dy) * r from the dial's centre, half_w * r
// wide and half_h * r high each side.
int pointer_pixels(const render::Image& img, const Dial& d, float dx, float dy, float half_w, float half_h) {
  int n = 0;
  for (int y = int(d.cy + (dy - half_h) * d.r); y <= int(d.cy + (dy + half_h) * d.r); ++y)
    for (int x = int(d.cx + (dx - half_w) * d.r); x <= int(d.cx + (dx + half_w) * d.r); ++x)
      n += is_pointer(img.at(x, y));
  return n;
}

// Pixels of the letters' colour (light grey or the read-out's amber) in the same rectangle:
// the label is there.
int letter_pixels(const render::Image& img, const Dial& d, float dx, float dy, float half_w, float half_h) {
  int n = 0;
  for (int y = int(d.cy + (dy - half_h) * d.r); y <= int(d.cy + (dy + half_h) * d.r); ++y)
    for (int x = int(d.cx + (dx - half_w) * d.r); x <= int(d.cx + (dx + half_w) * d.r); ++x) {
      const auto p = img.at(x, y);
      n += p.r > 150 && p.g > 150 && !is_pointer(p);
    }
  return n;
}

TEST(LabelProbe, TheAltimetersHandsPassUnderItsReadOutAndLabels) {
  const Dial d = dial_of(InstrumentId::Altimeter);
  gauges::PanelData down;  // 500 ft: the hundreds hand points straight down, at "500 ft"
  down.readings.altimeter_ft = 500.0;
  const auto img = render_instrument(InstrumentId::Altimeter, down, 400, "label-altimeter-500");
  EXPECT_EQ(pointer_pixels(img, d, 0.0f, 0.42f, 0.08f, 0.03f), 0);
  EXPECT_GT(letter_pixels(img, d, 0.0f, 0.42f, 0.08f, 0.03f), 5);
  gauges::PanelData up;  // 0 ft: every hand points up, over "ALT" and "100 FEET"
  const auto top = render_instrument(InstrumentId::Altimeter, up, 400, "label-altimeter-0");
  EXPECT_EQ(pointer_pixels(top, d, 0.0f, -0.33f, 0.06f, 0.02f), 0);
  EXPECT_EQ(pointer_pixels(top, d, 0.0f, -0.20f, 0.10f, 0.015f), 0);
  EXPECT_GT(letter_pixels(top, d, 0.0f, -0.20f, 0.10f, 0.015f), 5);
}

TEST(LabelProbe, TheAltimetersHandPassesUnderItsKollsmanWindow) {
  const Dial d = dial_of(InstrumentId::Altimeter);
  gauges::PanelData data;  // 250 ft: the hundreds hand at 3 o'clock, over the window
  data.mode = InstrumentMode::Real;
  data.readings.altimeter_ft = 250.0;
  data.readings.kollsman_hpa = 1013.0;
  const auto img = render_instrument(InstrumentId::Altimeter, data, 400, "label-altimeter-kollsman");
  EXPECT_EQ(pointer_pixels(img, d, 0.52f, 0.0f, 0.07f, 0.025f), 0);
  EXPECT_GT(letter_pixels(img, d, 0.52f, 0.0f, 0.07f, 0.025f), 5);
}

TEST(LabelProbe, TheVsiNeedleAtZeroLeavesItsZeroInSight) {
  const Dial d = dial_of(InstrumentId::Vsi);
  const auto img = render_instrument(InstrumentId::Vsi, gauges::PanelData{}, 400, "label-vsi-0");
  // The needle points at 9 o'clock; its 0 is there, beyond the needle's tip.
  const float fr = gauges::face_radius(1.0f);
  EXPECT_EQ(pointer_pixels(img, d, -(fr - 0.085f), 0.0f, 0.04f, 0.04f), 0);
  EXPECT_GT(letter_pixels(img, d, -(fr - 0.085f), 0.0f, 0.04f, 0.04f), 5);
  // ... and the needle itself is there, inside the ticks.
  EXPECT_TRUE(is_pointer(at_polar(img, d, 0.5f * d.r, 270.0f)));
}

TEST(LabelProbe, TheVsiNeedlePassesUnderVerticalSpeed) {
  const Dial d = dial_of(InstrumentId::Vsi);
  // "VERTICAL" is centred at (0.22, -0.10) r: dial angle atan2(0.22, 0.10) = 65.56 deg, which
  // the needle reaches at (65.56 + 360 - 270) / 170 of full scale (the built-in 2000 fpm).
  const double angle = std::atan2(0.22, 0.10) * 180.0 / 3.14159265358979;
  const double fpm = (angle + 90.0) / 170.0 * AircraftProfile{}.vsi_max_fpm;
  gauges::PanelData data;
  data.readings.vsi_ind_fpm = fpm;
  const auto img = render_instrument(InstrumentId::Vsi, data, 400, "label-vsi-climb");
  EXPECT_TRUE(is_pointer(at_polar(img, d, 0.5f * d.r, float(angle))));  // the needle is there...
  EXPECT_EQ(pointer_pixels(img, d, 0.22f, -0.10f, 0.10f, 0.02f), 0);    // ...but not over the words
  EXPECT_EQ(pointer_pixels(img, d, 0.22f, 0.02f, 0.07f, 0.02f), 0);
}

TEST(LabelProbe, TheAirspeedNeedlePassesUnderItsReadOut) {
  const Dial d = dial_of(InstrumentId::Airspeed);
  // 180 deg on the 20 ... 340 deg dial: half of the built-in 200 kt full scale.
  gauges::PanelData data;
  data.readings.ias_kt = 0.5 * AircraftProfile{}.airspeed_max_kt;
  const auto img = render_instrument(InstrumentId::Airspeed, data, 400, "label-airspeed-100");
  EXPECT_TRUE(is_pointer(at_polar(img, d, 0.6f * d.r, 180.0f)));
  EXPECT_EQ(pointer_pixels(img, d, 0.0f, 0.42f, 0.08f, 0.03f), 0);
  EXPECT_GT(letter_pixels(img, d, 0.0f, 0.42f, 0.08f, 0.03f), 5);
}

TEST(LabelProbe, TheClocksHandsPassUnderItsTimeAndManeuver) {
  const Dial d = dial_of(InstrumentId::Clock);
  gauges::PanelData data;  // 34:30: the minute hand near 6 o'clock, the second hand at 6
  data.clock.t_s = 34.0 * 60.0 + 30.0;
  data.clock.maneuver = 7;
  data.clock.maneuver_count = 7;
  const auto img = render_instrument(InstrumentId::Clock, data, 400, "label-clock-3430");
  EXPECT_TRUE(is_pointer(at_polar(img, d, 0.7f * d.r, 180.0f)));  // the second hand
  EXPECT_EQ(pointer_pixels(img, d, 0.0f, 0.22f, 0.08f, 0.03f), 0);
  EXPECT_GT(letter_pixels(img, d, 0.0f, 0.22f, 0.08f, 0.03f), 5);
  EXPECT_EQ(pointer_pixels(img, d, 0.0f, 0.40f, 0.08f, 0.02f), 0);
  gauges::PanelData top;  // 0:00: both hands up, over "FLIGHT TIME" and the mode
  const auto up = render_instrument(InstrumentId::Clock, top, 400, "label-clock-0");
  EXPECT_EQ(pointer_pixels(up, d, 0.0f, -0.30f, 0.10f, 0.015f), 0);
  EXPECT_EQ(pointer_pixels(up, d, 0.0f, -0.47f, 0.05f, 0.015f), 0);
}

TEST(LabelProbe, TheMachPointerPassesUnderItsLabel) {
  const Dial d = dial_of(InstrumentId::Mach);
  gauges::PanelData data;  // half scale: straight up, over "MACH"
  data.readings.mach = 0.5 * AircraftProfile{}.mach_max;
  const auto img = render_instrument(InstrumentId::Mach, data, 400, "label-mach");
  EXPECT_EQ(pointer_pixels(img, d, 0.0f, -0.30f, 0.10f, 0.03f), 0);
  EXPECT_GT(letter_pixels(img, d, 0.0f, -0.30f, 0.10f, 0.03f), 5);
}

TEST(LabelProbe, ThePressureReadOutStaysInsideItsBar) {
  // "1013.2 hPa" is the longest value the bar shows; the panel at the window's default size
  // (1280x800) and beside the editor (about 700x440).
  for (const auto& [w, h] : {std::pair{1280, 800}, std::pair{700, 440}}) {
    render::OffscreenRenderer r(w, h);
    const auto layout = gauges::layout_panel(ImVec2(0, 0), ImVec2(float(w), float(h)), 3);
    gauges::PanelData d;
    d.readings.static_pressure_hpa = 1013.2;
    r.render(layout, d, gauges::UnitSystem::Aviation, nullptr);
    const render::Image img = r.read();
    const auto bar = std::find_if(layout.slots.begin(), layout.slots.end(),
                                  [](const gauges::Slot& s) { return s.id == InstrumentId::Pressure; });
    ASSERT_NE(bar, layout.slots.end());
    const auto amber = [](render::Image::Rgb p) { return p.r > 200 && p.g > 195 && p.b > 80 && p.b < 170; };
    const float border = std::max(1.0f, (bar->max.y - bar->min.y) * 0.03f);
    int inside = 0, outside = 0;
    const float bar_h = bar->max.y - bar->min.y;  // the read-out's rows, clear of the rounded corners
    for (int y = int(bar->min.y + 0.2f * bar_h); y < int(bar->min.y + 0.7f * bar_h); ++y) {
      for (int x = int(bar->max.x - 0.25f * (bar->max.x - bar->min.x)); x < int(bar->max.x - border); ++x)
        inside += amber(img.at(x, y));
      // The bar's right-hand border (its bezel colour) is not covered by the read-out's black box
      // or letters, and nothing of them lies beyond it.
      for (int x = int(bar->max.x - border) + 1; x < int(bar->max.x) - 1; ++x) outside += img.at(x, y).r < 40;
      for (int x = int(bar->max.x) + 1; x < int(bar->max.x) + 20; ++x) outside += amber(img.at(x, y));
    }
    EXPECT_GT(inside, 20) << w << "x" << h;
    EXPECT_EQ(outside, 0) << w << "x" << h;
  }
}

}  // namespace
}  // namespace gyropanel::test
