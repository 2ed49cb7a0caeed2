// Pixel probes on the wet compass: which way the card's marks run, and its tilt in the window.
#include <gtest/gtest.h>

#include <cmath>

#include "support/probe_support.hpp"

namespace gyropanel::test {
namespace {

using gauges::InstrumentId;

gauges::PanelData wet(double card_deg, double roll_deg = 0.0, double pitch_deg = 0.0) {
  gauges::PanelData d;
  d.compass_face = gauges::CompassFace::Wet;
  d.readings.compass_ind_deg = card_deg;
  d.compass_card_roll_deg = roll_deg;
  d.compass_card_pitch_deg = pitch_deg;
  return d;
}

bool is_mark(render::Image::Rgb p) { return p.r > 120 && p.g > 120 && p.b > 120; }

// A 10-degree mark at x: the row below the 5-degree marks' ends, where only 10-degree ones are.
bool long_mark_at(const render::Image& img, const gauges::WetCompassGeometry& g, float x) {
  const int y = int(g.card_centre.y + g.tick_top + 0.5f * (g.short_tick + g.long_tick));
  for (int dx = -1; dx <= 1; ++dx)
    if (is_mark(img.at(int(std::lround(g.card_centre.x + x)) + dx, y))) return true;
  return false;
}

// The card's lower edge at column x: the first row, from the window's bottom up, off the liquid.
int card_bottom(const render::Image& img, const gauges::WetCompassGeometry& g, float x) {
  const int col = int(std::lround(g.card_centre.x + x));
  for (int y = int(g.window_max.y) - 6; y > int(g.window_min.y); --y)
    if (img.at(col, y).r > 18) return y;
  return -1;
}

TEST(WetCompassProbe, TheCardIsReadFromBehind) {
  const Dial d = dial_of(InstrumentId::Compass);
  const auto g = gauges::wet_compass_geometry(ImVec2(d.cx, d.cy), d.r);
  // Heading 003: N is 3 degrees to the right of the lubber line and 10 seven degrees to its
  // left (a card read from the front would have them the other way round).
  const auto img = render_instrument(InstrumentId::Compass, wet(3.0), 400, "wet-compass-003");
  const float s3 = g.card_radius * std::sin(3.0f * 3.14159265f / 180.0f);
  const float s7 = g.card_radius * std::sin(7.0f * 3.14159265f / 180.0f);
  EXPECT_TRUE(long_mark_at(img, g, s3));
  EXPECT_TRUE(long_mark_at(img, g, -s7));
  EXPECT_FALSE(long_mark_at(img, g, -s3));
  EXPECT_FALSE(long_mark_at(img, g, s7));
}

TEST(WetCompassProbe, TheCardRollsAndRisesInTheWindow) {
  const Dial d = dial_of(InstrumentId::Compass);
  const auto g = gauges::wet_compass_geometry(ImVec2(d.cx, d.cy), d.r);
  const float x = 0.4f * d.r, near = 0.15f * d.r;  // probes clear of the lubber line
  const auto level = render_instrument(InstrumentId::Compass, wet(0.0), 400, "wet-compass-level");
  const int level_y = card_bottom(level, g, near);
  ASSERT_GT(level_y, 0);
  EXPECT_NEAR(card_bottom(level, g, x), level_y, 1.0);
  EXPECT_NEAR(card_bottom(level, g, -x), level_y, 1.0);
  // Rolled 10 degrees clockwise: the lower edge slopes down to the right by tan(10 deg).
  const auto rolled = render_instrument(InstrumentId::Compass, wet(0.0, 10.0), 400, "wet-compass-rolled");
  const auto slope = [&](const render::Image& img) {
    return double(card_bottom(img, g, x) - card_bottom(img, g, -x)) / (2.0 * x);
  };
  EXPECT_NEAR(slope(rolled), std::tan(10.0 * 3.14159265 / 180.0), 2.0 / x);
  EXPECT_NEAR(slope(render_instrument(InstrumentId::Compass, wet(0.0, -10.0))), -std::tan(10.0 * 3.14159265 / 180.0),
              2.0 / x);
  // Nose up 8 degrees: the card rises by its radius times sin(8 deg).
  const auto climb = render_instrument(InstrumentId::Compass, wet(0.0, 0.0, 8.0), 400, "wet-compass-climb");
  EXPECT_NEAR(level_y - card_bottom(climb, g, near), g.card_radius * std::sin(8.0 * 3.14159265 / 180.0), 2.0);
  // Past the float's 18 degrees it stops.
  const auto stop = render_instrument(InstrumentId::Compass, wet(0.0, 40.0), 400);
  EXPECT_NEAR(slope(stop), std::tan(18.0 * 3.14159265 / 180.0), 2.0 / x);
}

TEST(WetCompassProbe, TheSeedsFaceIsKeptInIdealModeAndOnRequest) {
  const Dial d = dial_of(InstrumentId::Compass);
  const auto top = [&](const render::Image& img) {
    return at_polar(img, d, gauges::face_radius(d.r) - 0.04f * d.r, 0);
  };
  gauges::PanelData ideal;  // automatic, ideal: the seed's orange top mark
  EXPECT_TRUE(is_symbol(top(render_instrument(InstrumentId::Compass, ideal))));
  gauges::PanelData real;
  real.mode = InstrumentMode::Real;  // automatic, real: the wet compass, no top mark
  EXPECT_FALSE(is_symbol(top(render_instrument(InstrumentId::Compass, real, 400, "wet-compass-auto-real"))));
  real.compass_face = gauges::CompassFace::Seed;
  EXPECT_TRUE(is_symbol(top(render_instrument(InstrumentId::Compass, real))));
}

}  // namespace
}  // namespace gyropanel::test
