// The plotting component: layout, ranges, and what a drawn plot must show, probed on the
// draw list's vertices and on a software-rasterised picture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "gyropanel/views/plot.hpp"
#include "support/draw_probe.hpp"

namespace gyropanel::views {
namespace {

using testing::any_near;
using testing::bounds;
using testing::ImGuiHarness;
using testing::vertices_with;

constexpr ImU32 kSeriesA = IM_COL32(250, 10, 200, 255);  // colours no other element uses
constexpr ImU32 kSeriesB = IM_COL32(10, 250, 200, 255);

std::shared_ptr<std::vector<double>> linspace(double a, double b, std::size_t n) {
  auto x = std::make_shared<std::vector<double>>(n);
  for (std::size_t i = 0; i < n; ++i) (*x)[i] = a + (b - a) * double(i) / double(n - 1);
  return x;
}

SampledSeries sine(std::size_t n, double amplitude = 100.0) {
  auto x = linspace(0.0, 60.0, n);
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = amplitude * std::sin((*x)[i] / 5.0);
  return SampledSeries(x, std::move(y));
}

PlotSpec spec_with(const SampledSeries& s) {
  PlotSpec spec;
  spec.title = "test";
  spec.x = AxisSpec::of("t", "min");
  spec.y = AxisSpec::of("speed", "km/h");
  spec.series.push_back({"a", &s, kSeriesA});
  return spec;
}

TEST(PlotLayout, AreaInsideFrameAndRangesCoverTheData) {
  ImGuiHarness h;
  const SampledSeries s = sine(1000);
  const PlotSpec spec = spec_with(s);
  const PlotLayout l = layout_plot(spec, ImVec2(10, 20), ImVec2(810, 420), ViewStyle{});
  ASSERT_TRUE(l.valid());
  EXPECT_GT(l.area_min.x, 10.0f);   // room for the y tick labels
  EXPECT_GT(l.area_min.y, 20.0f);   // title
  EXPECT_LT(l.area_max.y, 420.0f);  // x tick labels and axis label
  EXPECT_LE(l.area_max.x, 810.0f);
  EXPECT_EQ(l.area_min.x, std::round(l.area_min.x));  // whole pixels: crisp lines, exact columns
  // x: exactly the data; y: the data with some room, rounded.
  EXPECT_DOUBLE_EQ(l.x.v0(), 0.0);
  EXPECT_DOUBLE_EQ(l.x.v1(), 60.0);
  EXPECT_LT(l.y.v0(), s.y_range().min);
  EXPECT_GT(l.y.v1(), s.y_range().max);
  EXPECT_GE(l.x_ticks.major.size(), 3u);
  EXPECT_GE(l.y_ticks.major.size(), 3u);
  // y grows upwards on screen.
  EXPECT_LT(l.y.px(50.0), l.y.px(-50.0));
}

TEST(PlotLayout, FittedYIncludesReferencesAndZeroWhenAsked) {
  ImGuiHarness h;
  const SampledSeries s = sine(100, 10.0);  // -10 ... 10
  PlotSpec spec = spec_with(s);
  spec.references.push_back({500.0, "exact"});
  Range r = fitted_y_range(spec, {0, 60});
  EXPECT_GE(r.hi, 500.0);
  spec.references.clear();
  auto x = linspace(0, 1, 10);
  const SampledSeries high(x, std::vector<double>(10, 3200.0));
  spec.series = {{"h", &high, kSeriesA}};
  r = fitted_y_range(spec, {0, 1});
  EXPECT_GT(r.lo, 0.0);  // a flat 3200 is shown around 3200...
  EXPECT_LT(r.lo, 3200.0);
  spec.y.include_zero = true;
  EXPECT_EQ(fitted_y_range(spec, {0, 1}).lo, 0.0);  // ...unless zero is asked for
}

TEST(PlotLayout, EqualAspectGivesTheSameScaleOnBothAxes) {
  ImGuiHarness h;
  PlotSpec spec;
  spec.x.range = Range{-10, 30};
  spec.y.range = Range{0, 5};
  spec.equal_aspect = true;
  const PlotLayout l = layout_plot(spec, ImVec2(0, 0), ImVec2(600, 600), ViewStyle{});
  EXPECT_NEAR(l.x.px_per_unit(), -l.y.px_per_unit(), 1e-6);
  // Both asked ranges are still visible.
  EXPECT_LE(l.x.v0(), -10.0);
  EXPECT_GE(l.x.v1(), 30.0);
  EXPECT_LE(l.y.v0(), 0.0);
  EXPECT_GE(l.y.v1(), 5.0);
}

TEST(PlotDraw, SeriesVerticesStayInsideTheArea) {
  ImGuiHarness h;
  for (std::size_t n : {50u, 5000u, 400000u}) {  // raw, near the switch, decimated
    const SampledSeries s = sine(n);
    ImDrawList* dl = h.fresh_list();
    const PlotLayout l = draw_plot(dl, ImVec2(0, 0), ImVec2(900, 500), spec_with(s), ViewStyle{});
    const auto v = vertices_with(*dl, kSeriesA);
    ASSERT_FALSE(v.empty()) << n;
    EXPECT_TRUE(bounds(v).inside(l.area_min, l.area_max, 2.0f)) << n;
    // The curve reaches its peaks: the top and bottom of the data land near px(+-100).
    EXPECT_NEAR(bounds(v).min.y, l.y.px(100.0), 2.5f) << n;
    EXPECT_NEAR(bounds(v).max.y, l.y.px(-100.0), 2.5f) << n;
  }
}

TEST(PlotDraw, DecimatedDrawCostIsBoundedByWidthAndKeepsSpikes) {
  ImGuiHarness h;
  const std::size_t n = 2'000'000;
  auto x = linspace(0.0, 1.0, n);
  std::vector<double> y(n, 0.0);
  y[777'777] = 50.0;  // a one-sample spike among two million
  y[1'500'001] = -20.0;
  const SampledSeries s(x, std::move(y));
  ImDrawList* dl = h.fresh_list();
  const PlotLayout l = draw_plot(dl, ImVec2(0, 0), ImVec2(1280, 600), spec_with(s), ViewStyle{});
  const auto v = vertices_with(*dl, kSeriesA);
  EXPECT_LT(v.size(), std::size_t(30 * l.columns()));  // O(W), not O(N)
  EXPECT_TRUE(any_near(v, ImVec2(l.x.px((*x)[777'777]), l.y.px(50.0)), 2.5f));
  EXPECT_TRUE(any_near(v, ImVec2(l.x.px((*x)[1'500'001]), l.y.px(-20.0)), 2.5f));
}

TEST(PlotDraw, CursorAndReferenceLineWhereTheyBelong) {
  ImGuiHarness h;
  const SampledSeries s = sine(1000);
  PlotSpec spec = spec_with(s);
  spec.cursor_x = 12.5;
  spec.references.push_back({42.0, "exact 42", colour::kReference});
  spec.legend = false;  // its swatch has the reference's colour too
  ImDrawList* dl = h.fresh_list();
  const PlotLayout l = draw_plot(dl, ImVec2(0, 0), ImVec2(800, 400), spec, ViewStyle{});
  const auto cursor = vertices_with(*dl, colour::kCursor);
  ASSERT_FALSE(cursor.empty());
  const float cx = std::round(l.x.px(12.5)) + 0.5f;
  // The line (and its small triangle on top) at x = px(12.5), spanning the area's height.
  EXPECT_NEAR(0.5f * (bounds(cursor).min.x + bounds(cursor).max.x), cx, 0.6f);
  EXPECT_LT(bounds(cursor).max.x - bounds(cursor).min.x, 12.0f);
  EXPECT_NEAR(bounds(cursor).max.y, l.area_max.y, 1.5f);
  EXPECT_NEAR(bounds(cursor).min.y, l.area_min.y, 1.5f);
  // The dashed reference: its vertices inside the area lie on y = px(42).
  const float ry = std::round(l.y.px(42.0)) + 0.5f;
  int on_line = 0;
  for (const ImVec2& p : vertices_with(*dl, colour::kReference))
    if (l.in_area(p)) {
      EXPECT_NEAR(p.y, ry, 1.5f);
      ++on_line;
    }
  EXPECT_GT(on_line, 20);  // many dashes across the width
}

TEST(PlotDraw, CursorOutsideTheRangeIsNotDrawn) {
  ImGuiHarness h;
  const SampledSeries s = sine(100);
  PlotSpec spec = spec_with(s);
  spec.cursor_x = 75.0;  // the data ends at 60
  ImDrawList* dl = h.fresh_list();
  draw_plot(dl, ImVec2(0, 0), ImVec2(800, 400), spec, ViewStyle{});
  EXPECT_TRUE(vertices_with(*dl, colour::kCursor).empty());
}

TEST(PlotHover, NearestSampleOfEverySeriesAndItsDot) {
  ImGuiHarness h;
  auto xa = std::make_shared<std::vector<double>>(std::vector<double>{0, 10, 20, 30});
  auto xb = std::make_shared<std::vector<double>>(std::vector<double>{0, 15, 30});
  const SampledSeries a(xa, {1, 2, 3, 4}), b(xb, {-5, -6, -7});
  PlotSpec spec;
  spec.series = {{"a", &a, kSeriesA}, {"b", &b, kSeriesB}};
  const auto hs = hover_samples(spec, 13.0);
  ASSERT_EQ(hs.size(), 2u);
  EXPECT_EQ(hs[0].x, 10.0);
  EXPECT_EQ(hs[0].y, 2.0);
  EXPECT_EQ(hs[1].x, 15.0);
  EXPECT_EQ(hs[1].y, -6.0);
  ImDrawList* dl = h.fresh_list();
  const PlotLayout l = draw_plot(dl, ImVec2(0, 0), ImVec2(800, 400), spec, ViewStyle{}, 13.0);
  // A dot of the series colour at each nearest sample (the line is there too, so look near).
  EXPECT_TRUE(any_near(vertices_with(*dl, kSeriesB), l.to_screen(15.0, -6.0), 4.0f));
  // The hover line at x = 13.
  const auto hover = vertices_with(*dl, colour::kHover);
  ASSERT_FALSE(hover.empty());
  // The line's centre; AddLine puts it on the pixel's centre.
  EXPECT_NEAR(0.5f * (bounds(hover).min.x + bounds(hover).max.x), std::round(l.x.px(13.0)) + 0.5f, 0.01f);
  EXPECT_LT(bounds(hover).max.x - bounds(hover).min.x, 3.5f);
  // Pointer to value: the inverse of the mapping, nothing outside the area.
  EXPECT_NEAR(*plot_x_at(l, ImVec2(l.x.px(22.0), 0.5f * (l.area_min.y + l.area_max.y))), 22.0, 1e-3);
  EXPECT_FALSE(plot_x_at(l, ImVec2(l.area_min.x - 5.0f, l.area_min.y + 5.0f)));
}

TEST(PlotHover, TheReadOutKeepsClearOfTheLegend) {
  ImGuiHarness h;
  const SampledSeries a = sine(100), b = sine(100, 50.0);
  PlotSpec spec = spec_with(a);
  spec.series.push_back({"b", &b, kSeriesB});
  spec.legend = true;
  const PlotLayout l = layout_plot(spec, ImVec2(0, 0), ImVec2(800, 400), ViewStyle{});
  const Legend legend = layout_legend(l, spec, ViewStyle{});
  ASSERT_EQ(legend.entries.size(), 2u);
  EXPECT_NEAR(legend.box.max.x, l.area_max.x - 6.0f, 0.5f);  // top right
  const ImVec2 size(150, 60);
  const auto overlaps = [&](ImVec2 m) {
    return m.x < legend.box.max.x && m.x + size.x > legend.box.min.x && m.y < legend.box.max.y &&
           m.y + size.y > legend.box.min.y;
  };
  // Near the right edge the box goes left of the line, where the legend is: it moves under it.
  const ImVec2 right = hover_box_corner(l, legend, l.area_max.x - 20.0f, size, l.area_min.y + 4.0f);
  EXPECT_FALSE(overlaps(right));
  EXPECT_GE(right.y, legend.box.max.y);
  EXPECT_LT(right.x + size.x, l.area_max.x - 20.0f);  // still left of the line
  // Far from the legend it stays at the top.
  const ImVec2 left = hover_box_corner(l, legend, l.area_min.x + 30.0f, size, l.area_min.y + 4.0f);
  EXPECT_FALSE(overlaps(left));
  EXPECT_NEAR(left.y, l.area_min.y + 4.0f, 0.01f);
  // Without a legend nothing moves down.
  EXPECT_NEAR(hover_box_corner(l, Legend{}, l.area_max.x - 20.0f, size, l.area_min.y + 4.0f).y, l.area_min.y + 4.0f,
              0.01f);
}

TEST(PlotDraw, ManyManeuverMarkersAreThinnedToLegibleLinesAndLabels) {
  ImGuiHarness h;
  const SampledSeries a = sine(1000);
  PlotSpec spec = spec_with(a);
  for (int i = 0; i < 7; ++i) spec.markers.push_back({5.0 + 8.0 * i, std::to_string(i + 1)});
  const PlotLayout l = layout_plot(spec, ImVec2(0, 0), ImVec2(800, 400), ViewStyle{});
  std::vector<PlacedMarker> placed = place_x_markers(l, spec, ViewStyle{});
  ASSERT_EQ(placed.size(), 7u);  // a few well apart: every one, every label
  for (const PlacedMarker& p : placed) EXPECT_TRUE(p.labelled);

  spec.markers.clear();
  for (int i = 0; i < 1000; ++i) spec.markers.push_back({0.06 * i, std::to_string(i + 1)});
  placed = place_x_markers(l, spec, ViewStyle{});
  const float width = l.area_max.x - l.area_min.x;
  EXPECT_LE(float(placed.size()), width / kMarkerGapPx + 1.0f);
  EXPECT_GT(placed.size(), 50u);
  EXPECT_EQ(placed.front().index, 0u);  // the first maneuver always shows
  float label_end = -1e30f;
  for (std::size_t k = 0; k < placed.size(); ++k) {
    if (k > 0) {
      EXPECT_GE(placed[k].x_px - placed[k - 1].x_px, kMarkerGapPx) << k;
    }
    if (!placed[k].labelled) continue;
    EXPECT_GE(placed[k].x_px + 3.0f, label_end) << k;  // no label runs into the next
    label_end = placed[k].x_px + 3.0f + measure_text(ViewStyle{}, spec.markers[placed[k].index].label).x;
  }
}

TEST(PlotPixels, RasterisedPlotShowsSeriesReferenceAndLabels) {
  ImGuiHarness h;
  const SampledSeries s = sine(20000);
  PlotSpec spec = spec_with(s);
  spec.references.push_back({42.0, "exact", colour::kReference});
  ImDrawList* dl = h.fresh_list();
  const PlotLayout l = draw_plot(dl, ImVec2(0, 0), ImVec2(800, 400), spec, ViewStyle{});
  const auto img = testing::rasterize(*dl, h);
  testing::keep_png(img, "plot-sine");
  const int ax0 = int(l.area_min.x), ax1 = int(l.area_max.x), ay0 = int(l.area_min.y), ay1 = int(l.area_max.y);
  // The series is drawn inside the area and nowhere else.
  EXPECT_GT(img.count(ax0, ay0, ax1, ay1, kSeriesA), 500);
  EXPECT_EQ(img.count(0, 0, 800, ay0 - 1, kSeriesA, 20), 0);
  EXPECT_EQ(img.count(0, ay1 + 2, 800, 400, kSeriesA, 20), 0);
  // The reference line's row is mostly dashes (and legend) of its colour.
  const int ry = int(std::round(l.y.px(42.0)));
  EXPECT_GT(img.count(ax0, ry, ax1, ry + 1, colour::kReference), (ax1 - ax0) / 3);
  // Tick labels: text pixels below the area and left of it.
  EXPECT_GT(img.count(ax0 - 20, ay1 + 4, ax1 + 20, ay1 + 18, colour::kText), 30);
  EXPECT_GT(img.count(0, ay0, ax0 - 5, ay1, colour::kText), 30);
}

}  // namespace
}  // namespace gyropanel::views
