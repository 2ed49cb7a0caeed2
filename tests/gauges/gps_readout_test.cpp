// The GPS read-out: the panel's data carries ground speed and track only when the flight has
// a wind (so a calm flight's panel is drawn as before), and they are the wind triangle's.
#include <gtest/gtest.h>

#include <cmath>

#include "gyropanel/gauges/panel.hpp"
#include "gyropanel/model/units.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel::gauges {
namespace {

TEST(GpsReadout, ShowsTheGroundSpeedAndTrackInAWindOnly) {
  const double tas_kmh = 90 * 1.852, heading_deg = 360.0 - units::rad_to_deg(std::asin(10.0 / 90.0));
  FlightPlan plan = test::make_plan({{tas_kmh, 0, heading_deg, 0}, {tas_kmh, 0, heading_deg, 10}});
  EXPECT_FALSE(panel_data_at(Trajectory(plan, default_aircraft_profile(), SimOptions{100}), 60.0).gps);
  plan.settings.environment.wind = {{270, 10, std::nullopt}};
  const PanelData d = panel_data_at(Trajectory(plan, default_aircraft_profile(), SimOptions{100}), 60.0);
  ASSERT_TRUE(d.gps);
  EXPECT_NEAR(d.gps->ground_speed_kt, 89.44, 0.01);
  EXPECT_NEAR(std::min(d.gps->track_deg, 360.0 - d.gps->track_deg), 0.0, 1e-6);
}

// It covered the turn-and-slip's case in the top right corner: now it overlaps no instrument's
// box, at the default window's size and with the editor open, with any number of tanks.
TEST(GpsReadout, ItsBoxIsInsideThePanelAndClearOfEveryInstrument) {
  for (const ImVec2 size : {ImVec2(1280, 800), ImVec2(700, 520), ImVec2(1920, 1000)})
    for (int tanks = 0; tanks <= kMaxTanks; ++tanks) {
      const PanelLayout l = layout_panel(ImVec2(10, 20), ImVec2(10 + size.x, 20 + size.y), tanks);
      const PanelBox box = gps_readout_box(l);
      EXPECT_GE(box.min.x, l.min.x);
      EXPECT_GE(box.min.y, l.min.y);
      EXPECT_LE(box.max.x, l.max.x);
      EXPECT_LE(box.max.y, l.max.y);
      EXPECT_GT(box.max.y - box.min.y, 0.024f * size.y) << "too small to read";
      for (const Slot& s : l.slots) {
        const bool apart = box.max.x <= s.box_min.x || s.box_max.x <= box.min.x || box.max.y <= s.box_min.y ||
                           s.box_max.y <= box.min.y;
        EXPECT_TRUE(apart) << instrument_name(s.id) << " with " << tanks << " tanks at " << size.x << "x" << size.y;
      }
    }
}

}  // namespace
}  // namespace gyropanel::gauges
