#pragma once
// One window of the track fit's final adjustment (fit_adjust): the values of a few consecutive
// rows fitted together to the fixes of their maneuvers by least squares, the rows before and
// after them kept as they are.
#include <cstddef>
#include <vector>

#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/fit_segment.hpp"

namespace gyropanel::interop::fit {

struct WindowFit {
  std::vector<RowValues> values;  // of rows first .. last, not rounded
  double farthest = 0;            // the path's farthest from a fitted fix, in tolerances
};

// The values (speed, heading, climb rate) of rows first .. last of `knots` (0 <= first <= last
// < size) fitted by Levenberg-Marquardt: the path, flown by the exact scheme from row first - 1
// (from the first row's position when first is 0), passes near the fixes of the maneuvers to
// last + 1 (at most 24 of each, evenly spread; each residual weighed steeply more from 0.9 of
// the tolerance on, which is on the farthest fix), and reaches row last + 1 where it is, so
// that the rows after it fly as they did. A weak pull keeps the values the fixes hardly fix
// (the heading of a row standing still) where they were.
WindowFit fit_window_values(const FitInput& in, const std::vector<Knot>& knots, std::size_t first, std::size_t last);

}  // namespace gyropanel::interop::fit
