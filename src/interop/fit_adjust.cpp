// The rows' final adjustment and the take-outs it allows (fit_adjust.hpp): each row taken out
// where the rows about it, their values fitted together (fit_window), hold the tolerance.
#include "gyropanel/interop/fit_adjust.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/interop/fit_cancel.hpp"
#include "gyropanel/interop/fit_merge.hpp"
#include "gyropanel/interop/fit_window.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

// A row is not taken out where the table would then turn more than this (deg) further: where
// the fixes hardly fix a heading (standing still), the adjustment may turn it.
constexpr double kTurningSlackDeg = 10.0;
// Rows about one taken out are moved only where, not moved, the path came this near the fixes
// (in tolerances): moving a row by a few fixes does not take back more.
constexpr double kMoveWithin = 3.0;

// The fitted values of rows first .. first + values.size() - 1, rounded as the table writes
// them, put in `knots` (a copy), flown again; true when every maneuver from there holds.
bool apply(const FitInput& in, const std::vector<RowValues>& values, std::vector<Knot>& knots, std::size_t first) {
  for (std::size_t n = 0; n < values.size(); ++n) {
    const RowValues& v = values[n];
    knots[first + n].values = rounded(v.v_hor_mps, v.v_vert_mps, units::deg_to_rad(v.heading_deg));
  }
  const std::size_t from = first == 0 ? 0 : first - 1;
  const std::size_t to = std::min(first + values.size(), knots.size() - 1);
  for (std::size_t k = from + 1; k <= to; ++k)
    if (!turn_allowed(in, knots[k - 1], knots[k])) return false;
  return fly_from(in, knots, from);
}

// The sum of |heading change| over the rows.
double turning_deg(const std::vector<Knot>& knots) {
  double sum = 0;
  for (std::size_t k = 1; k < knots.size(); ++k)
    sum += std::abs(knots[k].values.heading_deg - knots[k - 1].values.heading_deg);
  return sum;
}

// True when the rows a take-out of row k flies (the window and the rows either side of it) hold
// fixes both on the ground and in the air. Those are left as the search gave them: in a wind,
// the instant the table leaves the ground (the model's rule, below 0.5 m and 35 kt) decides how
// long the air carries it, and the fit in a wind (track_wind) moves the fixes by that time; an
// adjusted climb rate by the runway moves that instant, and every fix after it (measured: the
// glider in its wind, 940 fixes beyond the tolerance instead of 280).
bool about_take_off_or_landing(const FitInput& in, const std::vector<Knot>& knots, std::size_t k) {
  const std::size_t reach = std::size_t(kAdjustedRowsEachSide) + 1;
  const int a = knots[k > reach ? k - reach : 0].fix, b = knots[std::min(knots.size() - 1, k + reach)].fix;
  return in.ground_between(a, b) && !in.all_ground(a, b);
}

// `fewer` (the rows with row k of `knots` taken out, its neighbours maybe moved) adjusted about
// k; true when it holds and turns no further than `knots` did. `farthest`: how far the adjusted
// path is from the fitted fixes, in tolerances.
bool adjusted(const FitInput& in, const std::vector<Knot>& knots, std::vector<Knot>& fewer, std::size_t k,
              double& farthest) {
  const std::size_t side = std::size_t(kAdjustedRowsEachSide);
  const std::size_t first = k > side ? k - side : 0, last = std::min(k + side - 1, fewer.size() - 1);
  const WindowFit fit = fit_window_values(in, fewer, first, last);
  farthest = fit.farthest;
  if (farthest > 1.0 || !apply(in, fit.values, fewer, first)) return false;
  return turning_deg(fewer) <= turning_deg(knots) + kTurningSlackDeg;
}

// Takes out row k (0 < k < size - 1) when the rows about it, adjusted, do without it; with
// `move`, also with the row before it moved later (towards k), or the row after it earlier, by
// a third or two of the way (the search's rows are at its candidates, not where the aircraft
// changed what it did).
bool try_take_out(const FitInput& in, std::vector<Knot>& knots, std::size_t k, bool move) {
  if (about_take_off_or_landing(in, knots, k)) return false;
  std::vector<Knot> fewer(knots.begin(), knots.begin() + std::ptrdiff_t(k));
  fewer.insert(fewer.end(), knots.begin() + std::ptrdiff_t(k + 1), knots.end());
  std::vector<Knot> tried = fewer;
  double farthest = 0;
  if (adjusted(in, knots, tried, k, farthest)) return knots = std::move(tried), true;
  if (!move || farthest > kMoveWithin) return false;
  // Row `row` of `fewer` moved into (fix a, fix b) of `knots`, not onto them.
  const auto moved = [&](std::size_t row, int a, int b) {
    for (const int part : {1, 2}) {
      const int fix = a + (b - a) * part / 3;
      if (fix <= a || fix >= b || (part == 2 && fix == a + (b - a) / 3)) continue;
      tried = fewer;
      tried[row].fix = fix;
      tried[row].t_s = in.fixes[std::size_t(fix)].t_s;
      tried[row].wings_level = in.on_ground(fix);
      if (adjusted(in, knots, tried, k, farthest)) return knots = std::move(tried), true;
    }
    return false;
  };
  return (k > 1 && moved(k - 1, knots[k - 1].fix, knots[k].fix)) ||
         (k + 2 < knots.size() && moved(k, knots[k].fix, knots[k + 1].fix));
}

}  // namespace

void adjust_rows(const FitInput& in, std::vector<Knot>& knots) {
  if (in.fixes.size() > kMaxMergeFixes || double(knots.size()) * double(in.fixes.size()) > kMaxAdjustWork) return;
  // Passes that take rows out as they are, then passes that also move their neighbours.
  for (const bool move : {false, true}) {
    if (move && knots.size() > kMaxMoveRows) return;
    for (int pass = 0; pass < (move ? kMovePasses : kAdjustPasses); ++pass) {
      bool merged = false;
      for (std::size_t k = 1; k + 1 < knots.size();)
        if (throw_if_cancelled(), try_take_out(in, knots, k, move))
          merged = true;
        else
          ++k;
      if (!merged) break;
    }
  }
}

}  // namespace gyropanel::interop::fit
