// The wet compass's card as its geometry says: read from behind, the face chosen by mode and
// choice, the card's tilt taken from the flight.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gyropanel/gauges/panel.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel::gauges {
namespace {

TEST(WetCompass, HeadingNorthShowsThreeAndSixLeftOfTheLubberLine) {
  // FAA-H-8083-25 ("Magnetic Compass"): flying north, 33 is to the right of N.
  const WetCompassGeometry g = wet_compass_geometry(ImVec2(0, 0), 100.0f);
  EXPECT_NEAR(wet_card_mark_x(g, 0.0, 0.0), 0.0f, 1e-4f);
  EXPECT_LT(wet_card_mark_x(g, 30.0, 0.0), 0.0f);
  EXPECT_LT(wet_card_mark_x(g, 60.0, 0.0), wet_card_mark_x(g, 30.0, 0.0));
  EXPECT_GT(wet_card_mark_x(g, 330.0, 0.0), 0.0f);
  EXPECT_GT(wet_card_mark_x(g, 300.0, 0.0), wet_card_mark_x(g, 330.0, 0.0));
  // The projection of the card's rim: R sin(30 deg) = R / 2 either side.
  EXPECT_NEAR(wet_card_mark_x(g, 30.0, 0.0), -0.5f * g.card_radius, 1e-3f);
  // The heading's own mark sits on the lubber line whatever the heading, across 360.
  for (double h : {0.0, 45.0, 181.0, 359.5}) EXPECT_NEAR(wet_card_mark_x(g, h, h), 0.0f, 1e-3f) << h;
  EXPECT_NEAR(wet_card_mark_x(g, 10.0, 350.0), -g.card_radius * float(std::sin(20.0 * units::kRadPerDeg)), 1e-3f);
  // The far side of the card is not seen.
  EXPECT_TRUE(std::isnan(wet_card_mark_x(g, 180.0, 0.0)));
  EXPECT_TRUE(std::isnan(wet_card_mark_x(g, 95.0, 0.0)));
}

TEST(WetCompass, TheFaceFollowsTheModeUnlessChosen) {
  PanelData d;
  d.mode = InstrumentMode::Real;
  EXPECT_TRUE(shows_wet_compass(d));
  d.mode = InstrumentMode::Ideal;
  EXPECT_FALSE(shows_wet_compass(d));
  d.compass_face = CompassFace::Wet;
  EXPECT_TRUE(shows_wet_compass(d));
  d.mode = InstrumentMode::Real;
  d.compass_face = CompassFace::Seed;
  EXPECT_FALSE(shows_wet_compass(d));
  for (const char* name : {"auto", "wet", "seed"}) EXPECT_STREQ(compass_face_name(*parse_compass_face(name)), name);
  EXPECT_FALSE(parse_compass_face("Wet"));
}

TEST(WetCompass, TheFaceCacheKeyTellsTheFacesApart) {
  const PanelLayout l = layout_single(InstrumentId::Compass, ImVec2(0, 0), ImVec2(200, 200), 3);
  PanelData wet, seed;
  wet.compass_face = CompassFace::Wet;
  seed.compass_face = CompassFace::Seed;
  EXPECT_NE(face_key(l.slots[0], GaugeStyle{}, wet), face_key(l.slots[0], GaugeStyle{}, seed));
}

TEST(WetCompass, TheCardTiltComesFromTheFlightsState) {
  const auto t = std::make_shared<const Trajectory>(test::bundled_flight("standard-rate-360.csv"),
                                                    default_aircraft_profile(), SimOptions{});
  // In the steady climb (1:30 ... 3:15) the nose is up: the card rises by the pitch. In the
  // coordinated turn the specific force is along the floor's normal: the card does not roll.
  const PanelData climb = panel_data_at(*t, 150.0);
  EXPECT_NEAR(climb.compass_card_pitch_deg, t->state_at(150.0).pitch_deg, 1e-12);
  EXPECT_GT(climb.compass_card_pitch_deg, 1.0);
  const PanelData turn = panel_data_at(*t, 5.5 * 60.0);
  EXPECT_NEAR(turn.compass_card_roll_deg, 0.0, 1e-6);
  EXPECT_GT(std::fabs(t->state_at(5.5 * 60.0).roll_deg), 10.0);  // it is a banked turn
}

}  // namespace
}  // namespace gyropanel::gauges
