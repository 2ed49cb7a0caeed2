#pragma once
// What the track fit (track_fit) reads off the track before fitting: its velocity at each fix,
// smoothed, and the altitude of the ground it starts from.
#include <vector>

#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_fit.hpp"

namespace gyropanel::interop::fit {

// The track's velocity at each fix: local linear regression over a few seconds either side
// (at least one fix either side), and the course unwrapped along the track.
struct SmoothedVelocity {
  std::vector<double> v_hor_mps, v_vert_mps, course_rad;
};

SmoothedVelocity smooth_velocity(const std::vector<LocalFix>& fixes);

// The ground's altitude: the median while the track starts still (at least 10 s of it, at
// most the first 2 minutes); else the first fix's altitude. `local` are `fixes` in the frame.
double field_elevation_m(const std::vector<Fix>& fixes, const SmoothedVelocity& v, const std::vector<LocalFix>& local);

}  // namespace gyropanel::interop::fit
