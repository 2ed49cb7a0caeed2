// The draw-once technique: faces come from textures after the first frame, and a cached
// frame looks the same as one drawn from scratch.
#include <gtest/gtest.h>

#include <cstdlib>

#include "gyropanel/model/instruments.hpp"
#include "gyropanel/render/panel_painter.hpp"

namespace gyropanel::test {
namespace {

gauges::PanelData sample_data() {
  gauges::PanelData d;
  d.readings.compass_ind_deg = 123;
  d.readings.heading_ind_deg = 121;
  d.readings.ai_roll_deg = 20;
  d.readings.ai_pitch_deg = 5;
  d.readings.turn_ind_dps = 2;
  d.readings.ball_ind = -0.35;
  d.readings.rpm_ind = 2100;
  d.readings.altimeter_ft = 1234 / 0.3048;
  d.readings.ias_kt = 95;
  d.readings.mach = 0.15;
  d.readings.tank_count = 3;
  for (int i = 0; i < 3; ++i) {
    d.readings.tank_fuel_kg[std::size_t(i)] = 30 + i;
    d.tank_capacity_kg[std::size_t(i)] = 60;
    d.tank_names[std::size_t(i)] = "tank" + std::to_string(i);
  }
  d.readings.oat_ind_c = 4;
  d.readings.static_pressure_hpa = 870;
  d.clock = {754, 3000, 4, 7, "a turn"};
  return d;
}

TEST(FaceCache, FacesAreDrawnOnceAndReused) {
  render::OffscreenRenderer r(640, 400);
  const auto layout = gauges::layout_panel(ImVec2(0, 0), ImVec2(640, 400), 3);
  r.render(layout, sample_data(), gauges::UnitSystem::Aviation, nullptr);
  const auto first = r.painter().cache().renders();
  EXPECT_EQ(first, layout.slots.size());
  auto d = sample_data();
  d.readings.compass_ind_deg = 200;
  r.render(layout, d, gauges::UnitSystem::Aviation, nullptr);
  EXPECT_EQ(r.painter().cache().renders(), first);  // nothing redrawn for new readings
  // New units: new faces (the scales differ).
  r.render(layout, d, gauges::UnitSystem::Si, nullptr);
  EXPECT_GT(r.painter().cache().renders(), first);
}

TEST(FaceCache, ACachedFrameMatchesADirectlyDrawnOne) {
  render::OffscreenRenderer cached(640, 400), direct(640, 400);
  direct.painter().cache().enabled = false;
  const auto layout = gauges::layout_panel(ImVec2(0, 0), ImVec2(640, 400), 3);
  for (int frame = 0; frame < 2; ++frame) {
    cached.render(layout, sample_data(), gauges::UnitSystem::Aviation, nullptr);
    direct.render(layout, sample_data(), gauges::UnitSystem::Aviation, nullptr);
  }
  const auto a = cached.read(), b = direct.read();
  ASSERT_EQ(a.rgb.size(), b.rgb.size());
  std::size_t differ = 0;
  long long worst = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    const int d = std::abs(int(a.rgb[i]) - int(b.rgb[i]));
    if (d > 8) ++differ;
    worst = std::max<long long>(worst, d);
  }
  // The same geometry, only blended in a different order at the faces' edges.
  EXPECT_LT(double(differ) / double(a.rgb.size()), 0.01) << "worst channel difference " << worst;
}

TEST(PanelLayout, HasEveryInstrumentOfFigure10AndTheClock) {
  const auto l = gauges::layout_panel(ImVec2(0, 0), ImVec2(1280, 800), 3);
  int count[gauges::kInstrumentCount] = {};
  for (const auto& s : l.slots) ++count[int(s.id)];
  for (int i = 0; i < gauges::kInstrumentCount; ++i)
    EXPECT_EQ(count[i], gauges::InstrumentId(i) == gauges::InstrumentId::Fuel ? 3 : 1)
        << gauges::instrument_name(gauges::InstrumentId(i));
  // Faces stay inside the panel and do not overlap each other.
  for (std::size_t i = 0; i < l.slots.size(); ++i) {
    const auto& a = l.slots[i];
    EXPECT_GE(a.box_min.x, l.min.x - 1);
    EXPECT_LE(a.box_max.x, l.max.x + 1);
    for (std::size_t j = i + 1; j < l.slots.size(); ++j) {
      const auto& b = l.slots[j];
      const bool overlap = a.box_min.x < b.box_max.x - 1 && b.box_min.x < a.box_max.x - 1 &&
                           a.box_min.y < b.box_max.y - 1 && b.box_min.y < a.box_max.y - 1;
      EXPECT_FALSE(overlap) << gauges::instrument_name(a.id) << " / " << gauges::instrument_name(b.id);
    }
  }
}

}  // namespace
}  // namespace gyropanel::test
