#pragma once
// One maneuver of the track fit tried to a given fix (its end row and whether its path holds
// the tolerance), and the longest maneuver from a row found by walking forward: doubling from
// the length of the one before, then bisecting. The search (fit_search) uses both.
#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/fit_segment.hpp"

namespace gyropanel::interop::fit {

struct Attempt {
  Knot end;
  bool within = false;
};

// The maneuver from row a to fix j, its end values taken as `correction` and `averaged` say
// (end_values). With `stride` above 1 only every stride-th fix (and fix j) is checked, and not
// the path between sparse fixes: a quick test that a full check (stride 1) can only confirm.
Attempt attempt_to(const FitInput& in, const Knot& a, int j, Correction correction, bool averaged, int stride = 1);

// The maneuver to fix j with the motion's values at j or with its speed and climb averaged
// about j: the preferred one where it holds the tolerance, else the other.
Attempt attempt_either(const FitInput& in, const Knot& a, int j, bool prefer_averaged,
                       Correction correction = Correction::Damped);

// The longest maneuver from row a that holds the tolerance (the fall-backs of end_values where
// even the next fix alone does not). `length_hint` is the length (in fixes) of the maneuver
// before, where the doubling starts; it is set to this one's.
Knot longest_maneuver(const FitInput& in, const Knot& a, bool prefer_averaged, int& length_hint);

// The first row of every fit: the motion at the first fix.
Knot start_knot(const FitInput& in);

}  // namespace gyropanel::interop::fit
