// Speed and displacement over time (Figures 11 and 12): the series from a trajectory, the
// plots' specs, what they draw, and the mouse (hover, zoom, click to seek).
#include <gtest/gtest.h>

#include <cmath>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/units.hpp"
#include "gyropanel/views/time_plots_view.hpp"
#include "support/draw_probe.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel::views {
namespace {

using testing::bounds;
using testing::ImGuiHarness;
using testing::vertices_with;

Trajectory simulated_flight(const std::string& name, int n_p) {
  return Trajectory(test::bundled_flight(name), default_aircraft_profile(), SimOptions{n_p, Integrator::Euler});
}

TimePlotInput input(const FlightSeries& fs, TimePlotKind kind, TimePlotArrangement arrangement,
                    std::optional<double> t_s) {
  TimePlotInput in;
  in.series = &fs;
  in.kind = kind;
  in.arrangement = arrangement;
  in.replay_t_s = t_s;
  return in;
}

TEST(FlightSeries, SpeedsAndDisplacementsPerAxisOnTheSampleGrid) {
  const Trajectory t = simulated_flight("flight1.csv", 200);
  const FlightSeries fs = make_flight_series(t);
  const auto& samples = t.samples();
  ASSERT_EQ(fs.t_min->size(), samples.size());
  ASSERT_EQ(samples.size(), 7u * 200 + 1);
  EXPECT_EQ(fs.distance_unit, DistanceUnit::Kilometres);  // flight 1 spans 31 km north-south
  for (std::size_t i = 0; i < samples.size(); i += 37) {
    EXPECT_DOUBLE_EQ((*fs.t_min)[i], samples[i].t_s / 60.0);
    const FlightState s = t.state_at(samples[i].t_s);
    const double h = units::deg_to_rad(s.heading_deg);
    EXPECT_NEAR(fs.v_north_kmh.y()[i], units::mps_to_kmh(s.v_hor_mps * std::cos(h)), 1e-9);
    EXPECT_NEAR(fs.v_east_kmh.y()[i], units::mps_to_kmh(s.v_hor_mps * std::sin(h)), 1e-9);
    EXPECT_NEAR(fs.v_up_kmh.y()[i], units::mps_to_kmh(s.v_vert_mps), 1e-9);
    EXPECT_DOUBLE_EQ(fs.x_north.y()[i], samples[i].position.x / 1000.0);
    EXPECT_DOUBLE_EQ(fs.y_east.y()[i], samples[i].position.y / 1000.0);
    EXPECT_DOUBLE_EQ(fs.z_up.y()[i], samples[i].position.z / 1000.0);
  }
  // Table 1, flight 1: 100 km/h north-ish at the end of the take-off run (heading -5 deg).
  const std::size_t end_of_run = 200;
  EXPECT_NEAR(fs.v_north_kmh.y()[end_of_run], 100.0 * std::cos(units::deg_to_rad(-5.0)), 1e-9);
  EXPECT_NEAR(fs.v_east_kmh.y()[end_of_run], 100.0 * std::sin(units::deg_to_rad(-5.0)), 1e-9);
  ASSERT_EQ(fs.maneuver_start_min.size(), 7u);
  EXPECT_EQ(fs.maneuver_start_min[0], 0.0);
  EXPECT_DOUBLE_EQ(fs.maneuver_start_min[1], 2.5);
  EXPECT_NEAR(fs.duration_min, 2769.0 / 60.0, 1e-9);
}

TEST(FlightSeries, DistanceUnitFollowsTheExtents) {
  Extents small{};
  small.x_max_m = 9999.0;
  EXPECT_EQ(pick_distance_unit(small), DistanceUnit::Metres);
  small.y_min_m = -1.0;
  EXPECT_EQ(pick_distance_unit(small), DistanceUnit::Metres);
  small.x_max_m = 10000.0;
  EXPECT_EQ(pick_distance_unit(small), DistanceUnit::Kilometres);
  const Trajectory t = simulated_flight("flight1.csv", 10);
  EXPECT_EQ(make_flight_series(t, DistanceUnit::Metres).distance_unit, DistanceUnit::Metres);
  EXPECT_STREQ(unit_symbol(DistanceUnit::Kilometres), "km");
}

TEST(TimePlotSpecs, CombinedAndStackedWithUnitsCursorAndMarkers) {
  const FlightSeries fs = make_flight_series(simulated_flight("flight2.csv", 50));
  TimePlotInput in = input(fs, TimePlotKind::Speed, TimePlotArrangement::Combined, 600.0);
  auto specs = time_plot_specs(in, {});
  ASSERT_EQ(specs.size(), 1u);
  EXPECT_EQ(specs[0].series.size(), 3u);
  EXPECT_EQ(specs[0].y.label(), "speed (km/h)");
  EXPECT_EQ(specs[0].x.label(), "t (min)");
  EXPECT_EQ(*specs[0].cursor_x, 10.0);  // 600 s
  EXPECT_EQ(specs[0].markers.size(), 7u);
  EXPECT_TRUE(specs[0].y.include_zero);
  in.kind = TimePlotKind::Displacement;
  in.arrangement = TimePlotArrangement::Stacked;
  specs = time_plot_specs(in, {});
  ASSERT_EQ(specs.size(), 3u);
  EXPECT_EQ(specs[0].y.label(), "x (km)");
  EXPECT_EQ(specs[2].y.label(), "z (km)");
  EXPECT_EQ(specs[1].series[0].data, &fs.y_east);
}

TEST(TimePlotDraw, CursorAtTheReplayTimeAndCurvesInsideTheirPlots) {
  ImGuiHarness h;
  const FlightSeries fs = make_flight_series(simulated_flight("flight3.csv", 1000));
  for (auto arrangement : {TimePlotArrangement::Combined, TimePlotArrangement::Stacked}) {
    const TimePlotInput in = input(fs, TimePlotKind::Displacement, arrangement, 900.0);
    ImDrawList* dl = h.fresh_list();
    draw_time_plot_view(dl, ImVec2(0, 0), ImVec2(1200, 700), in, {});
    const auto layouts = layout_time_plots(ImVec2(0, 0), ImVec2(1200, 700), in, {});
    const auto cursor = vertices_with(*dl, colour::kCursor);
    ASSERT_FALSE(cursor.empty());
    // One cursor line per plot, all at t = 15 min.
    const float cx = std::round(layouts[0].x.px(15.0)) + 0.5f;
    EXPECT_NEAR(0.5f * (bounds(cursor).min.x + bounds(cursor).max.x), cx, 0.6f);
    EXPECT_NEAR(bounds(cursor).min.y, layouts.front().area_min.y, 1.5f);
    EXPECT_NEAR(bounds(cursor).max.y, layouts.back().area_max.y, 1.5f);
    // The north curve stays in its plot.
    const auto north = vertices_with(*dl, colour::kNorth);
    ASSERT_FALSE(north.empty());
    const PlotLayout& l = layouts[0];
    int inside = 0;
    for (const ImVec2& p : north) inside += l.in_area(p) || (p.x > l.area_max.x - 200 && p.y < l.area_min.y + 80);
    EXPECT_EQ(inside, int(north.size()));  // (or in its legend swatch)
  }
}

TEST(TimePlotPixels, SpeedViewShowsTheThreeAxesAndMarkers) {
  ImGuiHarness h;
  const FlightSeries fs = make_flight_series(simulated_flight("flight1.csv", 10000));
  const TimePlotInput in = input(fs, TimePlotKind::Speed, TimePlotArrangement::Combined, 1200.0);
  ImDrawList* dl = h.fresh_list();
  draw_speed_view(dl, ImVec2(0, 0), ImVec2(1280, 800), in, {});
  const auto img = testing::rasterize(*dl, h);
  testing::keep_png(img, "speed-flight1");
  const PlotLayout l = layout_time_plots(ImVec2(0, 0), ImVec2(1280, 800), in, {})[0];
  const int x0 = int(l.area_min.x), x1 = int(l.area_max.x), y0 = int(l.area_min.y), y1 = int(l.area_max.y);
  for (ImU32 c : {colour::kNorth, colour::kEast, colour::kUp}) EXPECT_GT(img.count(x0, y0, x1, y1, c, 30), 300);
  // v_z is 0 during the take-off run (first 2.5 min): the blue curve sits on the zero line.
  const int zx = int(l.x.px(1.0)), zy = int(std::round(l.y.px(0.0)));
  EXPECT_GT(img.count(zx - 2, zy - 2, zx + 3, zy + 3, colour::kUp, 40), 0);
  // The cursor column at t = 20 min.
  const int cx = int(std::round(l.x.px(20.0)));
  EXPECT_GT(img.count(cx, y0 + 10, cx + 1, y1 - 10, colour::kCursor, 30), (y1 - y0) / 2);
}

TEST(TimePlotInput, ClickSeeksWheelZoomsAboutThePointerDoubleClickResets) {
  ImGuiHarness h;
  const FlightSeries fs = make_flight_series(simulated_flight("flight1.csv", 100));
  const TimePlotInput in = input(fs, TimePlotKind::Speed, TimePlotArrangement::Combined, std::nullopt);
  TimePlotState st;
  auto layouts = layout_time_plots(ImVec2(0, 0), ImVec2(1000, 500), in, st);
  const PlotLayout& l = layouts[0];
  const float mid_y = 0.5f * (l.area_min.y + l.area_max.y);

  PointerInput p;
  p.pos = ImVec2(l.x.px(10.0), mid_y);
  p.hovered = true;
  EXPECT_FALSE(handle_time_plot_input(layouts, p, in, st));  // hovering does not seek...
  EXPECT_NEAR(*st.hover_min, 10.0, 0.05);                    // ...but reads out
  p.clicked = p.down = true;
  const auto seek = handle_time_plot_input(layouts, p, in, st);
  ASSERT_TRUE(seek);
  EXPECT_NEAR(*seek, 600.0, 3.0);  // 10 min, within a pixel's time

  p.clicked = p.down = false;
  p.wheel = 3.0f;  // zoom in about t = 10 min
  handle_time_plot_input(layouts, p, in, st);
  ASSERT_TRUE(st.visible_min);
  EXPECT_LT(st.visible_min->span(), fs.duration_min * 0.6);
  layouts = layout_time_plots(ImVec2(0, 0), ImVec2(1000, 500), in, st);
  EXPECT_NEAR(layouts[0].x.to_value(p.pos.x), 10.0, 0.05);  // the time under the pointer stays
  p.wheel = 0.0f;
  p.double_clicked = true;
  handle_time_plot_input(layouts, p, in, st);
  EXPECT_FALSE(st.visible_min);

  // Outside every plot area: nothing.
  p = PointerInput{};
  p.hovered = p.clicked = p.down = false;
  p.pos = ImVec2(2, 2);
  EXPECT_FALSE(handle_time_plot_input(layouts, p, in, st));
  EXPECT_FALSE(st.hover_min);
}

}  // namespace
}  // namespace gyropanel::views
