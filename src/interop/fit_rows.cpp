// The fitted rows' values as the table writes them, and the flight between two rows.
#include "gyropanel/interop/fit_rows.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/table_writer.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {

RowValues rounded(double v_hor_mps, double v_vert_mps, double heading_rad) {
  RowValues r;
  if (!std::isfinite(v_hor_mps) || !std::isfinite(v_vert_mps) || !std::isfinite(heading_rad)) return r;
  // Standing still is 0 and 0: a noise-sized climb rate at no speed would show as the nose
  // pointing straight up (pitch = atan2(v_vert, v_hor)).
  if (v_hor_mps < kStillSpeedMps && std::abs(v_vert_mps) < 0.5) v_vert_mps = 0.0;
  if (v_hor_mps < 0.3) v_hor_mps = 0.0;
  r.v_hor_mps = units::kmh_to_mps(std::max(0.0, round_to_3_decimals(units::mps_to_kmh(v_hor_mps))));
  r.v_vert_mps = units::kmh_to_mps(round_to_3_decimals(units::mps_to_kmh(v_vert_mps)));
  r.heading_deg = round_to_3_decimals(units::rad_to_deg(heading_rad));
  return r;
}

Segment segment_between(const RowValues& a, const RowValues& b, double duration_s) {
  return Segment{a.v_hor_mps,
                 b.v_hor_mps,
                 a.v_vert_mps,
                 b.v_vert_mps,
                 units::deg_to_rad(a.heading_deg),
                 units::deg_to_rad(b.heading_deg),
                 duration_s};
}

Vec3 displacement_after(const Segment& s, double tau_s) { return exact_displacement(first_part(s, tau_s)); }

Segment first_part(const Segment& s, double tau_s) { return tau_s >= s.duration_s ? s : sub_segment(s, 0.0, tau_s); }

std::pair<Vec3, Vec3> displacements_after(const Segment& s, const Segment& t, double tau_s) {
  if (tau_s >= s.duration_s) return exact_displacements(s, t);
  return exact_displacements(sub_segment(s, 0.0, tau_s), sub_segment(t, 0.0, tau_s));
}

}  // namespace gyropanel::interop::fit
