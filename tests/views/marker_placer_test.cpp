// The path views' marker thinning (MarkerPlacer) and titles cut to fit (fit_text).
#include "gyropanel/views/marker_placer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gyropanel/views/view_style.hpp"

namespace gyropanel::views {
namespace {

const Rect kPanel{ImVec2(0, 0), ImVec2(400, 300)};

bool overlap(const Rect& a, const Rect& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

Rect label_box(ImVec2 p) { return Rect{ImVec2(p.x + 5, p.y - 16), ImVec2(p.x + 25, p.y - 3)}; }

TEST(MarkerPlacer, MarkersWellApartAreAllPlacedWithTheirNumbers) {
  MarkerPlacer placer(kPanel, 10.0f);
  for (int i = 0; i < 8; ++i) {
    const ImVec2 p(30.0f + 45.0f * float(i), 150.0f + (i % 2 ? 40.0f : -40.0f));
    EXPECT_TRUE(placer.place_dot(p)) << i;
    EXPECT_TRUE(placer.place_label(label_box(p))) << i;
  }
}

TEST(MarkerPlacer, AThousandMarkersInACrowdKeepTheirDistanceAndNumbersNeverOverlap) {
  MarkerPlacer placer(kPanel, 10.0f);
  std::vector<ImVec2> dots;
  std::vector<Rect> labels;
  for (int i = 0; i < 1000; ++i) {  // a tight spiral, as a long flight of circuits looks
    const float a = 0.37f * float(i), r = 20.0f + 0.1f * float(i);
    const ImVec2 p(200.0f + r * std::cos(a), 150.0f + r * std::sin(a) * 0.6f);
    if (!placer.place_dot(p)) continue;
    dots.push_back(p);
    if (placer.place_label(label_box(p))) labels.push_back(label_box(p));
  }
  ASSERT_FALSE(dots.empty());
  EXPECT_LT(dots.size(), 400u);  // thinned: far fewer than offered
  for (std::size_t i = 0; i < dots.size(); ++i)
    for (std::size_t j = i + 1; j < dots.size(); ++j)
      EXPECT_GE(std::hypot(dots[i].x - dots[j].x, dots[i].y - dots[j].y), 5.0f) << i << " " << j;
  EXPECT_GT(labels.size(), 5u);
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t j = i + 1; j < labels.size(); ++j) EXPECT_FALSE(overlap(labels[i], labels[j])) << i << " " << j;
}

TEST(MarkerPlacer, ANumberOverAnotherDotIsLeftOutButNotOverItsOwn) {
  MarkerPlacer placer(kPanel, 10.0f);
  ASSERT_TRUE(placer.place_dot(ImVec2(110, 100)));  // where the next number would go
  ASSERT_TRUE(placer.place_dot(ImVec2(100, 108)));
  EXPECT_FALSE(placer.place_label(Rect{ImVec2(105, 95), ImVec2(125, 105)}));
  EXPECT_TRUE(placer.place_label(Rect{ImVec2(101, 120), ImVec2(121, 130)}));  // below: clear
}

TEST(MarkerPlacer, OutsideThePanelNothingIsPlaced) {
  MarkerPlacer placer(kPanel);
  EXPECT_FALSE(placer.place_dot(ImVec2(-10, 10)));
  EXPECT_FALSE(placer.place_dot(ImVec2(10, 310)));
  EXPECT_TRUE(placer.place_dot(ImVec2(100, 300)));  // on the edge: half a dot shows
  EXPECT_FALSE(placer.place_dot(ImVec2(NAN, 10)));
  EXPECT_FALSE(placer.place_label(Rect{ImVec2(400, 0), ImVec2(420, 10)}));
  EXPECT_TRUE(placer.place_dot(ImVec2(399, 299)));
}

// A number partly outside the plot would be cut by its edge: it is refused, so the marker is
// numbered on another side of its dot.
TEST(MarkerPlacer, ANumberCutByThePlotsEdgeIsRefused) {
  MarkerPlacer placer(kPanel);
  ASSERT_TRUE(placer.place_dot(ImVec2(200, kPanel.min.y + 2)));
  EXPECT_FALSE(placer.place_label(Rect{ImVec2(205, kPanel.min.y - 12), ImVec2(215, kPanel.min.y - 1)}));
  EXPECT_TRUE(placer.place_label(Rect{ImVec2(205, kPanel.min.y + 5), ImVec2(215, kPanel.min.y + 16)}));
}

TEST(FitText, WholeWhenItFitsCutWithDotsWhenNotEmptyWhenNothingDoes) {
  const ViewStyle style;  // no ImGui context: 0.6 x font_px a character
  const float ch = 0.6f * style.font_px;
  EXPECT_EQ(fit_text(style, "Top view", 8 * ch), "Top view");
  const std::string cut = fit_text(style, "Top view, north up - flight1.csv", 12 * ch);
  EXPECT_EQ(cut, "Top view,...");
  EXPECT_LE(measure_text(style, cut).x, 12 * ch);
  EXPECT_EQ(fit_text(style, "Top view", 2 * ch), "");
  // Never half a character. Without a font each byte counts as one character wide, so in 5
  // the cut inside the two bytes of the o-umlaut ("H\xC3...") would fit: it must not be made.
  EXPECT_EQ(fit_text(style, "H\xC3\xB6he und mehr", 5 * ch), "H...");
}

}  // namespace
}  // namespace gyropanel::views
