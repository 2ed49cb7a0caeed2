#pragma once
// Keeps a path's maneuver markers legible however many there are: a dot too close to one
// already placed is left out, and so is a number whose box would overlap another number or
// a dot. Markers are offered in maneuver order, so in a crowded place the earliest shows.
#include <cstdint>
#include <vector>

#include "gyropanel/views/path_view.hpp"

namespace gyropanel::views {

class MarkerPlacer {
 public:
  // Markers outside bounds (clipped anyway) are never placed; on its edge they are.
  explicit MarkerPlacer(const Rect& bounds, float dot_gap_px = 10.0f);

  // True (and the dot's place taken) when a dot at p is at least about dot_gap_px from
  // every dot placed so far.
  bool place_dot(ImVec2 p);
  // True (and the box taken) when the box touches no number and no other dot placed.
  bool place_label(const Rect& box);

 private:
  int cell_x(float x) const;
  int cell_y(float y) const;
  std::uint8_t& cell(int cx, int cy) { return cells_[std::size_t(cy) * std::size_t(columns_) + std::size_t(cx)]; }

  static constexpr std::uint8_t kDot = 1, kLabel = 2;
  Rect bounds_;
  float cell_px_;
  int columns_ = 0, rows_ = 0;
  std::vector<std::uint8_t> cells_;        // what occupies each cell_px_ square
  int last_dot_x_ = -1, last_dot_y_ = -1;  // the newest dot's cell: its own number may touch it
};

}  // namespace gyropanel::views
