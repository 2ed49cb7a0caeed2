// The recording's entry into the track fit: today fit_track.
#include "gyropanel/interop/flown_fit_adapter.hpp"

namespace gyropanel::interop {

TrackFit fit_flown_fixes(const std::vector<Fix>& fixes, const FitTolerance& tolerance) {
  return fit_track(fixes, tolerance);
}

}  // namespace gyropanel::interop
