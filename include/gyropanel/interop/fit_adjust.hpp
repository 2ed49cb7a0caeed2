#pragma once
// The track fit's final adjustment (track_fit): the rows' values chosen jointly by least squares
// against the fixes, and rows taken out where their neighbours, so adjusted, hold the tolerance
// without them. The search (fit_search) takes a row's values from the motion at one instant,
// which over a long leg is not precise enough: an airliner's 50-minute cruise at 850 km/h, held
// within 25 m over 750 km, needs its speed right to 3e-5 and its heading to 0.002 degrees, and
// a row's values are also the start of the maneuver after it.
#include <cstddef>
#include <vector>

#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/fit_segment.hpp"

namespace gyropanel::interop::fit {

// Each try adjusts this many rows about the row taken out (fewer at the table's ends):
// three either side of it.
inline constexpr int kAdjustedRowsEachSide = 3;
// At most this many passes over the rows, then this many that move rows too (each take-out
// tried up to five times: on tables of at most kMaxMoveRows rows).
inline constexpr int kAdjustPasses = 3;
inline constexpr int kMovePasses = 1;
inline constexpr std::size_t kMaxMoveRows = 100;
// Each take-out tried flies the rest of the track again, so a table whose rows times the
// track's fixes pass this is not adjusted (the glider's, 582 rows of 2 470 fixes, costs about
// 2 s; eight glider flights one after another, 19 760 fixes in 11 708 rows, cost 16 s).
inline constexpr double kMaxAdjustWork = 4e6;

// Takes out the rows of `knots` (as the search and the merge leave them: the first at the first
// fix, the last at the last) that the adjustment makes unneeded: row k goes when rows
// k - 3 .. k + 3 (but k), their values fitted by Levenberg-Marquardt to the fixes of their
// maneuvers (the path flown by the exact scheme from row k - 4, to reach row k + 4 where it
// was), then rounded as the table writes them, fly every maneuver from there within the
// tolerance and the turn limits; then, on smaller tables, also with the row before k moved
// later or the row after it earlier, by a third or two of the way to k (the search puts rows at
// its candidate fixes, which may be a fix or two from where the aircraft changed what it did:
// 30 s on an airliner's ADS-B track). Rows about a take-off or a landing stay as they are (in a
// wind, when the table leaves the ground moves every fix after it). Tracks of more than
// kMaxMergeFixes fixes, and tables beyond kMaxAdjustWork, are left as they are.
void adjust_rows(const FitInput& in, std::vector<Knot>& knots);

}  // namespace gyropanel::interop::fit
