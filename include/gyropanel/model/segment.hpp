#pragma once
// One maneuver as linear profiles over [0, T]: the shared input of every integration scheme,
// and of the track fit (interop), which flies its candidate maneuvers with the closed form.
#include <utility>
#include <vector>

#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/vec3.hpp"

namespace gyropanel {

struct Segment {
  double v_hor0_mps, v_hor1_mps;    // horizontal speed at the start and the end
  double v_vert0_mps, v_vert1_mps;  // vertical speed
  double heading0_rad, heading1_rad;
  double duration_s;
};

// Maneuver n of the plan (n >= 1) as a segment.
Segment segment_of(const FlightPlan& plan, int n);
std::vector<Segment> segments_of(const FlightPlan& plan);

// The part of a segment between times a and b (0 <= a < b <= T), itself linear.
Segment sub_segment(const Segment& s, double a_s, double b_s);

// Closed-form integrals over the whole segment (the `exact` scheme's oracle).
struct SegmentIntegral {
  Vec3 displacement_m;  // north, east, up
  double path_m;
  double tas_squared_integral;  // integral of (v_hor^2 + v_vert^2) dt, for the fuel model
};
SegmentIntegral integrate_exact(const Segment& s);
// Its displacement alone (the same bits), without the path length and the TAS integral.
Vec3 exact_displacement(const Segment& s);
// The parts of a segment's displacement that depend on its headings alone (and not on its
// speeds): integral_0^1 cis(h0 + u s) ds (ix0, iy0) and integral_0^1 s cis(h0 + u s) ds (ix1, iy1).
struct HeadingMoments {
  double ix0, iy0, ix1, iy1;
};
HeadingMoments heading_moments(const Segment& s);
// The displacement of s with the moments of its headings (or of a segment with the same
// headings and duration): the same bits as exact_displacement(s).
Vec3 exact_displacement(const Segment& s, const HeadingMoments& m);
// The displacements of two segments that differ in their speeds alone (the same headings and
// duration), the same bits as exact_displacement of each: the headings' functions taken once.
std::pair<Vec3, Vec3> exact_displacements(const Segment& s, const Segment& t);

}  // namespace gyropanel
