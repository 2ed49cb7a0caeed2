#pragma once
// Renders one instrument off-screen from hand-made readings and reads pixels back.
#include <cmath>
#include <cstdlib>
#include <string>

#include "gyropanel/render/panel_painter.hpp"

namespace gyropanel::test {

inline render::Image render_instrument(gauges::InstrumentId id, const gauges::PanelData& data, int size = 400,
                                       const std::string& png_name = "") {
  render::OffscreenRenderer r(size, size);
  const auto layout = gauges::layout_single(id, ImVec2(0, 0), ImVec2(float(size), float(size)), 3);
  r.render(layout, data, gauges::UnitSystem::Aviation, nullptr);
  // GYROPANEL_PROBE_PNG_DIR=/tmp/probes keeps the pictures for a person to look at.
  if (const char* dir = std::getenv("GYROPANEL_PROBE_PNG_DIR"); dir && !png_name.empty())
    r.write_png(std::string(dir) + "/" + png_name + ".png");
  return r.read();
}

// The single-instrument layout's dial: centre and radius in a size x size image.
struct Dial {
  float cx, cy, r;
};
inline Dial dial_of(gauges::InstrumentId id, int size = 400) {
  const auto l = gauges::layout_single(id, ImVec2(0, 0), ImVec2(float(size), float(size)), 3);
  return {l.slots[0].centre.x, l.slots[0].centre.y, l.slots[0].radius};
}

// A point at dial angle a (degrees clockwise from 12 o'clock), distance d from the centre.
inline render::Image::Rgb at_polar(const render::Image& img, const Dial& d, float dist, float angle_deg) {
  const float a = angle_deg * 3.14159265f / 180.0f;
  return img.at(int(std::lround(d.cx + dist * std::sin(a))), int(std::lround(d.cy - dist * std::cos(a))));
}

inline bool is_sky(render::Image::Rgb p) { return p.b > 150 && p.r < 100 && p.g > 70 && p.g < 170; }
inline bool is_ground(render::Image::Rgb p) { return p.r > 100 && p.g > 50 && p.g < 120 && p.b < 80; }
inline bool is_symbol(render::Image::Rgb p) { return p.r > 200 && p.g > 140 && p.g < 230 && p.b < 90; }
inline bool is_red(render::Image::Rgb p) { return p.r > 180 && p.g < 90 && p.b < 90; }
inline bool is_white(render::Image::Rgb p) { return p.r > 200 && p.g > 200 && p.b > 200; }

}  // namespace gyropanel::test
