#pragma once
// The rows of the track fit chosen globally: the fewest maneuvers from the first fix to the
// last, each ending at a candidate fix (fit_breaks) or where the longest maneuver from its
// start ends (fit_walk), each holding the tolerance from the state the one before ends in.
#include <cstddef>
#include <vector>

#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/fit_segment.hpp"

namespace gyropanel::interop::fit {

// A maneuver looks this many candidates ahead at most, and stops after this many in a row
// that do not hold the tolerance (which keeps the search near-linear in the fixes).
inline constexpr int kSearchWindow = 128;
inline constexpr int kSearchMisses = 6;
// A maneuver over more fixes than this is first checked at this many of them (spread evenly),
// and in full only once it is chosen.
inline constexpr int kSampledFixes = 256;

// The search's bounds: a track of more fixes than this, and one whose search tries more than
// this many maneuvers a candidate, is left to the walks (fit_walk), as the fit before did.
// Dense tracks come from simulations and flown recordings at 0.1 s, not from GPS at 1 s.
inline constexpr std::size_t kMaxSearchFixes = 20000;
inline constexpr long kAttemptsPerCandidate = 200;

// The rows, the first at the first fix and the last at the last (none where the search goes
// beyond its bounds). Each maneuver's end row is
// taken from the motion at its end or averaged about it, corrected a little towards the track
// (end_values' Correction::Damped), and with `fitted` also fitted to the track
// (Correction::Fitted: fewer rows on a track with little noise, more on a noisy one, whose
// rows then ring about the motion).
std::vector<Knot> search_rows(const FitInput& in, bool fitted);

}  // namespace gyropanel::interop::fit
