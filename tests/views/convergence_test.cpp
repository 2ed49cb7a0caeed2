// The convergence view (Figures 15-17).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "gyropanel/session/convergence_job.hpp"
#include "gyropanel/views/convergence_view.hpp"
#include "support/draw_probe.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel::views {
namespace {

using session::ConvergenceJob;

using testing::bounds;
using testing::ImGuiHarness;
using testing::vertices_with;

// A study heavy enough to run for a while: RK4 steps (Euler is summed in closed form, the
// same cost at every n_p), each n_p costing n_p steps a maneuver.
std::vector<int> heavy_steps() { return std::vector<int>(12, 400'000); }

TEST(ConvergenceSeries, SortedByStepsWithoutRepeats) {
  const FlightPlan plan = test::bundled_flight("flight1.csv");
  const ConvergenceStudy s = run_convergence(plan, Integrator::Euler, {100, 10, 1000, 10});
  const ConvergenceSeries cs = make_convergence_series(s);
  EXPECT_EQ(*cs.n_p, (std::vector<double>{10, 100, 1000}));
  EXPECT_EQ(cs.x_m.y()[2], s.rows[2].result.position.x);
  EXPECT_EQ(cs.z_m.y()[0], s.rows[1].result.position.z);
  EXPECT_EQ(seed_step_sweep().size(), 3000u);
  EXPECT_EQ(seed_step_sweep().back(), 3000);
}

TEST(ConvergenceView, ExactLineLogAxisAndOrder) {
  ImGuiHarness h;
  const FlightPlan plan = test::bundled_flight("flight1.csv");
  ConvergenceViewInput in;
  in.study = std::make_shared<ConvergenceStudy>(run_convergence(plan, Integrator::Euler, seed_step_sweep()));
  in.flight_name = "flight1.csv";
  ConvergenceViewState st;
  ImDrawList* dl = h.fresh_list();
  const ImVec2 min(0, 0), max(1280, 900);
  draw_convergence_view(dl, min, max, in, st);
  EXPECT_EQ(order_text(in), "observed order 1.00");
  const auto layouts = layout_convergence_plots(min, max, in, st);
  ASSERT_EQ(layouts.size(), 3u);
  EXPECT_EQ(layouts[0].area_min.x, layouts[2].area_min.x);  // the n_p axes line up
  const auto ref = vertices_with(*dl, colour::kReference);
  const double exact[3] = {in.study->exact.position.x, in.study->exact.position.y, in.study->exact.position.z};
  const ImU32 colours[3] = {colour::kNorth, colour::kEast, colour::kUp};
  for (int i = 0; i < 3; ++i) {
    const PlotLayout& l = layouts[std::size_t(i)];
    EXPECT_EQ(l.x.scale(), AxisScale::Log10);
    EXPECT_LE(l.x.v0(), 1.0);
    EXPECT_GE(l.x.v1(), 3000.0);
    // Decade labels on the n_p axis.
    std::vector<std::string> labels;
    for (const Tick& t : l.x_ticks.major) labels.push_back(t.label);
    EXPECT_EQ(labels, (std::vector<std::string>{"1", "10", "100", "1000"}));
    // The dashed exact line at y = px(exact), across the plot's area (left of the legend).
    const float y = std::round(l.y.px(exact[i])) + 0.5f;
    int on = 0;
    for (const ImVec2& p : ref)
      if (p.x < l.area_max.x - 250.0f && p.y > l.area_min.y && p.y < l.area_max.y) {
        EXPECT_NEAR(p.y, y, 1.5f);
        ++on;
      }
    EXPECT_GT(on, 40) << i;
    // The curve converges onto it: at n_p = 3000 the series is within a pixel or two.
    const auto curve = vertices_with(*dl, colours[i]);
    const float x3000 = l.x.px(3000.0);
    bool near_end = false;
    for (const ImVec2& p : curve) near_end |= std::fabs(p.x - x3000) < 2.0f && std::fabs(p.y - y) < 4.0f;
    EXPECT_TRUE(near_end) << i;
  }
  EXPECT_TRUE(vertices_with(*dl, colour::kProgress).empty());  // no job: no progress bar
}

TEST(ConvergenceView, ProgressBarWhileRunningAndPartialRows) {
  ImGuiHarness h;
  ConvergenceJob job;
  job.start(test::bundled_flight("flight2.csv"), Integrator::Rk4, heavy_steps());
  ConvergenceViewInput in;
  in.study = job.snapshot();
  in.status = job.poll();
  in.status->progress = 0.25;  // pin it for the geometry
  ConvergenceViewState st;
  ImDrawList* dl = h.fresh_list();
  draw_convergence_view(dl, ImVec2(0, 0), ImVec2(1000, 700), in, st);
  EXPECT_EQ(order_text(in), "observed order: computing");
  const ConvergenceLayout cl = layout_convergence_view(ImVec2(0, 0), ImVec2(1000, 700));
  const auto bar = vertices_with(*dl, colour::kProgress);
  ASSERT_FALSE(bar.empty());
  EXPECT_NEAR(bounds(bar).min.x, cl.bar_min.x, 1.0f);
  EXPECT_NEAR(bounds(bar).max.x - bounds(bar).min.x, 0.25f * (cl.bar_max.x - cl.bar_min.x), 1.5f);
  job.cancel();
  job.wait();
  // A cancelled study still draws, with what it has.
  in.study = job.snapshot();
  in.status = job.poll();
  dl = h.fresh_list();
  draw_convergence_view(dl, ImVec2(0, 0), ImVec2(1000, 700), in, st);
  EXPECT_EQ(st.cached_study, in.study);
}

TEST(ConvergencePixels, SeedFlightsFigures15To17) {
  ImGuiHarness h;
  int figure = 15;
  for (const char* name : test::kSeedFlights) {
    ConvergenceViewInput in;
    in.study = std::make_shared<ConvergenceStudy>(
        run_convergence(test::bundled_flight(name), Integrator::Euler, seed_step_sweep()));
    in.flight_name = name;
    ConvergenceViewState st;
    ImDrawList* dl = h.fresh_list();
    draw_convergence_view(dl, ImVec2(0, 0), ImVec2(1280, 800), in, st);
    const auto img = testing::rasterize(*dl, h);
    testing::keep_png(img, "convergence-figure" + std::to_string(figure++));
    const ConvergenceLayout cl = layout_convergence_view(ImVec2(0, 0), ImVec2(1280, 800));
    const ImU32 colours[3] = {colour::kNorth, colour::kEast, colour::kUp};
    for (int i = 0; i < 3; ++i) {
      const int x0 = int(cl.plot_min[i].x), y0 = int(cl.plot_min[i].y), x1 = int(cl.plot_max[i].x),
                y1 = int(cl.plot_max[i].y);
      EXPECT_GT(img.count(x0, y0, x1, y1, colours[i], 30), 200) << name << " " << i;
      EXPECT_GT(img.count(x0, y0, x1, y1, colour::kReference, 30), 200) << name << " " << i;
    }
  }
}

}  // namespace
}  // namespace gyropanel::views
