// One maneuver tried to a fix, and the longest one from a row (fit_walk.hpp).
#include "gyropanel/interop/fit_walk.hpp"

#include <algorithm>

namespace gyropanel::interop::fit {

Attempt attempt_to(const FitInput& in, const Knot& a, int j, Correction correction, bool averaged, int stride) {
  Attempt t;
  t.end.fix = j;
  t.end.t_s = in.fixes[std::size_t(j)].t_s;
  t.end.values = end_values(in, a, j, correction, averaged);
  t.end.wings_level = in.on_ground(j);
  const Segment s = segment_between(a.values, t.end.values, t.end.t_s - a.t_s);
  t.end.position_m = a.position_m + exact_displacement(s);
  t.within = stride > 1 ? within_tolerance_sampled(in, a, j, s, stride) : within_tolerance(in, a, j, s);
  return t;
}

Attempt attempt_either(const FitInput& in, const Knot& a, int j, bool prefer_averaged, Correction correction) {
  const Attempt first = attempt_to(in, a, j, correction, prefer_averaged);
  // The other way of taking the values, where it is another (else the same attempt again).
  if (first.within || correction != Correction::Damped || !averaged_differs(in, a, j)) return first;
  const Attempt second = attempt_to(in, a, j, correction, !prefer_averaged);
  return second.within ? second : first;
}

Knot longest_maneuver(const FitInput& in, const Knot& a, bool prefer_averaged, int& length_hint) {
  const int last = int(in.fixes.size()) - 1;
  Attempt best = attempt_either(in, a, a.fix + 1, prefer_averaged);
  if (!best.within) {
    // Even the next fix alone is off: the motion's own values may do better, else values
    // fitted to get back to the track (the last resort, bounded only by what can be flown).
    length_hint = 1;
    for (const Correction c : {Correction::None, Correction::Free, Correction::FreeOwnFixes}) {
      const Attempt other = attempt_either(in, a, a.fix + 1, prefer_averaged, c);
      if (other.within || c == Correction::FreeOwnFixes) return other.end;
    }
  }
  int good = a.fix + 1;
  int bad = -1;
  // Start from the length of the maneuver before: neighbours are alike.
  for (int step = std::max(2, length_hint); good < last; step *= 2) {
    const int j = std::min(a.fix + step, last);
    const Attempt t = attempt_either(in, a, j, prefer_averaged);
    if (!t.within) {
      bad = j;
      break;
    }
    best = t;
    good = j;
  }
  while (bad > good + 1) {
    const int mid = good + (bad - good) / 2;
    const Attempt t = attempt_either(in, a, mid, prefer_averaged);
    if (t.within) {
      best = t;
      good = mid;
    } else {
      bad = mid;
    }
  }
  length_hint = good - a.fix;
  return best.end;
}

Knot start_knot(const FitInput& in) {
  Knot start;
  start.values = rounded(in.motion.v_hor_mps[0], in.motion.v_vert_mps[0], in.motion.course_rad[0]);
  start.wings_level = in.on_ground(0);
  return start;
}

}  // namespace gyropanel::interop::fit
