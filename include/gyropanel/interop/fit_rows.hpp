#pragma once
// The rows of a table being fitted to a track (track_fit): their values as the table writes
// them, where the simulation is at each, and the exact scheme's flight between two of them.
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/vec3.hpp"

namespace gyropanel::interop::fit {

// Below this speed (m/s) the track's course is noise: it is held.
inline constexpr double kStillSpeedMps = 1.0;

// The values a table row holds, rounded as the table is written (km/h and degrees to 0.001).
struct RowValues {
  double v_hor_mps = 0.0;
  double v_vert_mps = 0.0;
  double heading_deg = 0.0;
};

RowValues rounded(double v_hor_mps, double v_vert_mps, double heading_rad);

// A row of the table being built: where the simulation is at that instant, and its values.
struct Knot {
  int fix = 0;  // the fix at the row's time
  double t_s = 0.0;
  Vec3 position_m;  // north, east, up from the origin at field elevation
  RowValues values;
  bool wings_level = false;  // on the ground: the row gives roll 0 (a nosewheel turn between two such rows)
};

Segment segment_between(const RowValues& a, const RowValues& b, double duration_s);

// The displacement after tau seconds of segment s, by the exact scheme (its closed form).
Vec3 displacement_after(const Segment& s, double tau_s);
// The part of s that displacement_after flies: its first tau seconds (all of it from T on).
Segment first_part(const Segment& s, double tau_s);
// The same of two segments that differ in their speeds alone (exact_displacements).
std::pair<Vec3, Vec3> displacements_after(const Segment& s, const Segment& t, double tau_s);

}  // namespace gyropanel::interop::fit
