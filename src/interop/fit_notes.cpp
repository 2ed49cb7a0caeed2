// The notes of a fitted table: what each maneuver does, in words.
#include "gyropanel/interop/fit_notes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyropanel/interop/track_smoothing.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop::fit {
namespace {

// Near the field (both ends of the row within kGroundHeightM of it) a row starting and ending
// below this speed (54 km/h) is taxiing: its climb or sink is the fixes' noise, however large.
constexpr double kTaxiSpeedMps = 15.0;
// Speed changes of this much (km/h) are named: "speeding up", and on the ground the take-off or
// landing roll.
constexpr double kNamedSpeedChangeKmh = 20.0;
constexpr double kClimbMps = 0.5;  // a vertical rate below this is level

// What the aircraft does on the ground, at rolling speed at one end at least.
std::string roll_word(double dv_kmh) {
  if (dv_kmh >= kNamedSpeedChangeKmh) return "take-off roll";
  if (dv_kmh <= -kNamedSpeedChangeKmh) return "landing roll";
  return "ground roll";
}

// What the aircraft does vertically (and on the ground), before the turn is added. A climb near
// the field is a take-off only at rolling speed at the end, a descent onto it only from rolling
// speed: slower, the aircraft is on the ground.
std::string motion_word(const Knot& a, const Knot& b, double mean_climb_mps) {
  const bool low = std::max(a.position_m.z, b.position_m.z) < kGroundHeightM;
  if (!low) return mean_climb_mps > kClimbMps ? "climb" : mean_climb_mps < -kClimbMps ? "descent" : "level";
  if (mean_climb_mps > kClimbMps && b.values.v_hor_mps >= kTaxiSpeedMps) return "take-off, climb";
  if (mean_climb_mps < -kClimbMps && a.values.v_hor_mps >= kTaxiSpeedMps) return "descent to the ground";
  if (std::max(a.values.v_hor_mps, b.values.v_hor_mps) < kTaxiSpeedMps) return "taxi";
  return roll_word(units::mps_to_kmh(b.values.v_hor_mps - a.values.v_hor_mps));
}

}  // namespace

std::string maneuver_note(const Knot& a, const Knot& b) {
  const double duration_s = b.t_s - a.t_s;
  const double mean_speed_mps = 0.5 * (a.values.v_hor_mps + b.values.v_hor_mps);
  const double mean_climb_mps = (b.position_m.z - a.position_m.z) / duration_s;
  const double turn_deg = b.values.heading_deg - a.values.heading_deg;
  const bool low = std::max(a.position_m.z, b.position_m.z) < kGroundHeightM;
  if (mean_speed_mps < 1.0 && std::abs(mean_climb_mps) < kClimbMps) return low ? "still on the ground" : "hovering";
  std::string note = motion_word(a, b, mean_climb_mps);
  if (std::abs(turn_deg) >= 10.0) {
    char turn[64];
    std::snprintf(turn, sizeof turn, ", %s turn %.0f°", turn_deg > 0 ? "right" : "left", std::abs(turn_deg));
    note += turn;
  } else if (note != "taxi") {
    note += ", straight";
  }
  const double dv_kmh = units::mps_to_kmh(b.values.v_hor_mps - a.values.v_hor_mps);
  if (std::abs(dv_kmh) >= kNamedSpeedChangeKmh) note += dv_kmh > 0 ? ", speeding up" : ", slowing down";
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
