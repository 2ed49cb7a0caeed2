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

}  // namespace
}  // namespace gyropanel::gauges
