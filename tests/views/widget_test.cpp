// The ImGui wrappers, driven through real ImGui frames with a simulated mouse: a click on a
// plot seeks, a drag in the 3D view orbits, the wheel zooms.
#include <gtest/gtest.h>

#include <functional>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/views/convergence_view.hpp"
#include "gyropanel/views/path_view.hpp"
#include "gyropanel/views/time_plots_view.hpp"
#include "support/draw_probe.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel::views {
namespace {

using testing::ImGuiHarness;

// One frame: the mouse as given, a full-screen window with the widget in it. Returns the
// widget's rectangle (the last item).
struct Frame {
  ImVec2 item_min, item_max;
};
Frame frame(ImGuiHarness& h, ImVec2 mouse, bool down, float wheel, const std::function<void()>& widget) {
  h.next_frame([&](ImGuiIO& io) {
    io.MousePos = mouse;
    io.MouseDown[0] = down;
    io.MouseWheel = wheel;
  });
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(h.display());
  ImGui::Begin("views", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove);
  widget();
  Frame f{ImGui::GetItemRectMin(), ImGui::GetItemRectMax()};
  ImGui::End();
  return f;
}

TEST(Widgets, ClickingTheSpeedPlotSeeksTheReplay) {
  ImGuiHarness h(ImVec2(1000, 600));
  const Trajectory t(test::bundled_flight("flight1.csv"), default_aircraft_profile(),
                     SimOptions{200, Integrator::Euler});
  const FlightSeries fs = make_flight_series(t);
  TimePlotInput in;
  in.series = &fs;
  TimePlotState st;
  std::optional<double> seek;
  std::size_t drawn = 0;
  auto widget = [&] {
    seek = time_plot_widget("speed", ImVec2(900, 500), in, st);
    drawn = testing::vertices_with(*ImGui::GetWindowDrawList(), colour::kNorth).size();
  };
  const Frame f = frame(h, ImVec2(-1, -1), false, 0, widget);
  const PlotLayout l = layout_time_plots(f.item_min, f.item_max, in, st)[0];
  const ImVec2 at(l.x.px(20.0), 0.5f * (l.area_min.y + l.area_max.y));
  frame(h, at, false, 0, widget);  // hover
  EXPECT_FALSE(seek);
  ASSERT_TRUE(st.hover_min);
  EXPECT_NEAR(*st.hover_min, 20.0, 0.1);
  frame(h, at, true, 0, widget);  // press
  ASSERT_TRUE(seek);
  EXPECT_NEAR(*seek, 1200.0, 5.0);
  frame(h, at, false, 0, widget);  // release
  EXPECT_FALSE(seek);
  EXPECT_GT(drawn, 100u);  // the plot went into the window's draw list
}

TEST(Widgets, DraggingThe3dViewOrbitsAndTheWheelZooms) {
  ImGuiHarness h(ImVec2(1200, 800));
  const Trajectory t(test::bundled_flight("flight2.csv"), default_aircraft_profile(),
                     SimOptions{200, Integrator::Euler});
  const PathData d = make_path_data(t);
  PathViewInput in;
  in.data = &d;
  PathViewState st;
  std::optional<double> seek;
  auto widget = [&] { seek = path_view_widget("path", ImVec2(1100, 700), in, st); };
  const Frame f = frame(h, ImVec2(-1, -1), false, 0, widget);
  const PathViewLayout l = layout_path_view(f.item_min, f.item_max, in.panels);
  ASSERT_TRUE(l.three_d);
  const ImVec2 c(0.5f * (l.three_d->min.x + l.three_d->max.x), 0.5f * (l.three_d->min.y + l.three_d->max.y));
  const double yaw0 = st.camera.yaw_deg, pitch0 = st.camera.pitch_deg;
  frame(h, c, false, 0, widget);
  frame(h, c, true, 0, widget);                           // press
  frame(h, ImVec2(c.x + 50, c.y + 20), true, 0, widget);  // drag
  EXPECT_NEAR(st.camera.yaw_deg, yaw0 - 20.0, 1e-6);
  EXPECT_NEAR(st.camera.pitch_deg, pitch0 + 8.0, 1e-6);
  frame(h, ImVec2(c.x + 50, c.y + 20), false, 0, widget);  // release
  EXPECT_FALSE(st.orbiting);
  frame(h, c, false, 2.0f, widget);  // wheel
  EXPECT_NEAR(st.camera.zoom, 1.15 * 1.15, 1e-9);
  EXPECT_FALSE(seek);
  // A click on the path in the top view seeks.
  const PlotLayout top = layout_plot(top_view_spec(d), l.top->min, l.top->max, ViewStyle{});
  const ImVec2 p = top_view_point(top, d, d.points[d.points.size() / 2]);
  frame(h, p, false, 0, widget);
  frame(h, p, true, 0, widget);
  ASSERT_TRUE(seek);
  EXPECT_GE(*seek, 0.0);
  EXPECT_LE(*seek, t.duration_s());
}

TEST(Widgets, ConvergenceWidgetReadsOutTheHoveredNp) {
  ImGuiHarness h(ImVec2(1000, 700));
  ConvergenceViewInput in;
  in.study = std::make_shared<ConvergenceStudy>(
      run_convergence(test::bundled_flight("flight3.csv"), Integrator::Euler, {1, 10, 100, 1000}));
  ConvergenceViewState st;
  auto widget = [&] { convergence_view_widget("conv", ImVec2(900, 600), in, st); };
  const Frame f = frame(h, ImVec2(-1, -1), false, 0, widget);
  const auto layouts = layout_convergence_plots(f.item_min, f.item_max, in, st);
  const ImVec2 at(layouts[1].x.px(100.0), 0.5f * (layouts[1].area_min.y + layouts[1].area_max.y));
  frame(h, at, false, 0, widget);
  frame(h, at, false, 0, widget);
  ASSERT_TRUE(st.hover_np);
  EXPECT_NEAR(*st.hover_np, 100.0, 2.0);
}

}  // namespace
}  // namespace gyropanel::views
