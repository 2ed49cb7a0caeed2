#pragma once
// The one call from a flown path's recording into the track fit (track_fit.hpp), kept in one
// small file so that a change of the fit's entry point is a change here only.
#include <vector>

#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_fit.hpp"

namespace gyropanel::interop {

// `fixes` strictly increasing in time, two or more.
TrackFit fit_flown_fixes(const std::vector<Fix>& fixes, const FitTolerance& tolerance);

}  // namespace gyropanel::interop
