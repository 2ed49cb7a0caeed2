#pragma once
// The track fit's last pass: rows merged where the search (fit_search) left more than the
// tolerance needs. A row is taken out when the row after it can take values that bring the
// path to where the one after that starts, unchanged (so the rest of the table flies as it
// did), and the two maneuvers still hold the tolerance and the aircraft's limits.
#include <cstddef>
#include <vector>

#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/fit_segment.hpp"

namespace gyropanel::interop::fit {

// At most this many passes over the rows.
inline constexpr int kMergePasses = 3;
// Each merge tried flies the rest of the track again, so a track of more fixes than this is not
// merged (it would cost rows times fixes; such dense tracks come from a simulation, not a GPS).
inline constexpr std::size_t kMaxMergeFixes = 20000;

// True when the maneuver from row a to row b turns no more than max_turn_rad allows.
bool turn_allowed(const FitInput& in, const Knot& a, const Knot& b);

// The positions of knots[from + 1 ..] flown again from knots[from]; true when each maneuver from
// there holds (within_tolerance; the positions are left half done where one does not).
bool fly_from(const FitInput& in, std::vector<Knot>& knots, std::size_t from);

// `knots` as the search gives them (the first at the first fix, the last at the last).
void merge_rows(const FitInput& in, std::vector<Knot>& knots);

}  // namespace gyropanel::interop::fit
