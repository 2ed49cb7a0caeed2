#pragma once
// Where the track fit's rows may end (fit_search): the fixes where the motion's course, speed
// or climb rate changes its rate, found by a Douglas-Peucker simplification of the three
// against time (a table row is linear in each), with fixes a few seconds either side of each
// (the motion's local fits round a corner over their window), and the track's ends.
#include <vector>

#include "gyropanel/interop/fit_segment.hpp"

namespace gyropanel::interop::fit {

// The simplification's thresholds at the default tolerance (25 m, 12 m), scaled with it.
inline constexpr double kBreakCourseDeg = 2.0;
inline constexpr double kBreakSpeedMps = 1.0;
inline constexpr double kBreakClimbMps = 0.5;

// The candidate fixes, increasing, the first and the last among them.
std::vector<int> break_candidates(const FitInput& in);

}  // namespace gyropanel::interop::fit
