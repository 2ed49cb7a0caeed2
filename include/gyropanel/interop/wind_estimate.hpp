#pragma once
// The wind a recorded track flew in, from its circling: the drift of the circles' centres, as
// glider computers estimate it ("circling drift"). In a steady wind an aircraft turning at a
// steady rate flies a circle through the air that the wind carries along, so over one full
// turn its mean position is the air circle's centre at the turn's middle instant; the centres
// of successive circles move with the wind. docs/interop.md describes it.
#include <optional>
#include <vector>

#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/model/wind.hpp"

namespace gyropanel::interop {

// A circling phase turns one way at least this fast (the ground course's rate over 10 s, each
// fix's course that of the chord between the fixes 4 s either side of it, wind_estimate.cpp);
// a full circle takes at most kMaxCircleS.
inline constexpr double kMinCirclingRateDps = 1.5;
inline constexpr double kMaxCircleS = 200.0;

struct CirclingWind {
  std::optional<WindVector> wind;  // none with fewer than two full circles in one phase
  int circles = 0;                 // the full circles it was estimated from
};

// `fixes` in a local frame (x north, y east), in time order. The wind is the least-squares
// drift of the circles' centres against their times, pooled over the circling phases that hold
// two full circles or more (each phase with its own offset: a new thermal is elsewhere).
CirclingWind estimate_wind_from_circling(const std::vector<LocalFix>& fixes);

}  // namespace gyropanel::interop
