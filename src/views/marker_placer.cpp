#include "gyropanel/views/marker_placer.hpp"

#include <algorithm>
#include <cmath>

namespace gyropanel::views {

MarkerPlacer::MarkerPlacer(const Rect& bounds, float dot_gap_px)
    : bounds_(bounds), cell_px_(std::max(2.0f, dot_gap_px * 0.5f)) {
  const float w = std::max(0.0f, bounds.max.x - bounds.min.x), h = std::max(0.0f, bounds.max.y - bounds.min.y);
  // A huge panel would only cost memory: the cells grow instead (one byte per cell).
  while ((w / cell_px_ + 1.0f) * (h / cell_px_ + 1.0f) > 4e6f) cell_px_ *= 2.0f;
  columns_ = int(w / cell_px_) + 1;
  rows_ = int(h / cell_px_) + 1;
  cells_.assign(std::size_t(columns_) * std::size_t(rows_), 0);
}

int MarkerPlacer::cell_x(float x) const {
  return std::clamp(int(std::floor((x - bounds_.min.x) / cell_px_)), 0, columns_ - 1);
}
int MarkerPlacer::cell_y(float y) const {
  return std::clamp(int(std::floor((y - bounds_.min.y) / cell_px_)), 0, rows_ - 1);
}

bool MarkerPlacer::place_dot(ImVec2 p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  // On the edge counts (a flight on the ground draws its dots on a side view's bottom edge).
  constexpr float kEdgePx = 4.0f;
  if (p.x < bounds_.min.x - kEdgePx || p.x > bounds_.max.x + kEdgePx || p.y < bounds_.min.y - kEdgePx ||
      p.y > bounds_.max.y + kEdgePx)
    return false;
  const int cx = cell_x(p.x), cy = cell_y(p.y);
  // Cells are half the gap: no dot within one cell each way means about a gap apart.
  for (int y = std::max(0, cy - 1); y <= std::min(rows_ - 1, cy + 1); ++y)
    for (int x = std::max(0, cx - 1); x <= std::min(columns_ - 1, cx + 1); ++x)
      if (cell(x, y) & kDot) return false;
  cell(cx, cy) |= kDot;
  last_dot_x_ = cx;
  last_dot_y_ = cy;
  return true;
}

bool MarkerPlacer::place_label(const Rect& box) {
  // Wholly inside: a number cut by the plot's edge ("5" at the top of an altitude plot) is
  // unreadable, and the caller tries another side of its dot.
  if (box.min.x < bounds_.min.x || box.max.x > bounds_.max.x || box.min.y < bounds_.min.y || box.max.y > bounds_.max.y)
    return false;
  const int x0 = cell_x(box.min.x), x1 = cell_x(box.max.x), y0 = cell_y(box.min.y), y1 = cell_y(box.max.y);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const std::uint8_t c = cell(x, y);
      if (c & kLabel) return false;
      if ((c & kDot) && !(x == last_dot_x_ && y == last_dot_y_)) return false;
    }
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) cell(x, y) |= kLabel;
  return true;
}

}  // namespace gyropanel::views
