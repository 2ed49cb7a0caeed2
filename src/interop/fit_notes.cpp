// The notes of a fitted table: what each maneuver does, in words.
#include "gyropanel/interop/fit_notes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

// What the aircraft does vertically (and on the ground), before the turn is added.
std::string motion_word(double mean_speed_mps, double mean_climb_mps, bool low) {
  if (low && mean_speed_mps < 15.0 && std::abs(mean_climb_mps) < 0.5) return "taxi";
  if (low && mean_climb_mps > 0.5) return "take-off, climb";
  if (mean_climb_mps > 0.5) return "climb";
  if (mean_climb_mps < -0.5) return low ? "descent to the ground" : "descent";
  return low && mean_speed_mps >= 15.0 ? "ground roll" : "level";
}

}  // namespace

std::string maneuver_note(const Knot& a, const Knot& b) {
  const double duration_s = b.t_s - a.t_s;
  const double mean_speed_mps = 0.5 * (a.values.v_hor_mps + b.values.v_hor_mps);
  const double mean_climb_mps = (b.position_m.z - a.position_m.z) / duration_s;
  const double turn_deg = b.values.heading_deg - a.values.heading_deg;
  const bool low = std::max(a.position_m.z, b.position_m.z) < 15.0;
  if (mean_speed_mps < 1.0 && std::abs(mean_climb_mps) < 0.5) return low ? "still on the ground" : "hovering";
  std::string note = motion_word(mean_speed_mps, mean_climb_mps, low);
  if (std::abs(turn_deg) >= 10.0) {
    char turn[64];
    std::snprintf(turn, sizeof turn, ", %s turn %.0f°", turn_deg > 0 ? "right" : "left", std::abs(turn_deg));
    note += turn;
  } else if (!low || mean_speed_mps >= 15.0) {
    note += ", straight";
  }
  const double dv_kmh = units::mps_to_kmh(b.values.v_hor_mps - a.values.v_hor_mps);
  if (std::abs(dv_kmh) >= 20.0) note += dv_kmh > 0 ? ", speeding up" : ", slowing down";
  return note;
}

FlightPlan plan_of(const std::vector<Knot>& knots) {
  FlightPlan plan;
  for (std::size_t k = 0; k < knots.size(); ++k) {
    Maneuver m;
    m.v_hor_mps = knots[k].values.v_hor_mps;
    m.v_vert_mps = knots[k].values.v_vert_mps;
    m.heading_deg = knots[k].values.heading_deg;
    if (knots[k].wings_level) m.roll_deg = 0.0;
    if (k > 0) {
      m.duration_s = knots[k].t_s - knots[k - 1].t_s;
      m.note = maneuver_note(knots[k - 1], knots[k]);
    } else {
      m.note = "start of the track";
    }
    plan.maneuvers.push_back(m);
  }
  return plan;
}

}  // namespace gyropanel::interop::fit
