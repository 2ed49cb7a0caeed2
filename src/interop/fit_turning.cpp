// The turning of a fitted table and of its track.
#include "gyropanel/interop/fit_turning.hpp"

#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop {

double table_turn_deg(const FlightPlan& plan) {
  double total_deg = 0;
  for (std::size_t k = 1; k < plan.maneuvers.size(); ++k)
    total_deg += std::abs(plan.maneuvers[k].heading_deg - plan.maneuvers[k - 1].heading_deg);
  return total_deg;
}

double track_turn_deg(const std::vector<LocalFix>& fixes) {
  if (fixes.empty()) return 0.0;
  double total_deg = 0, last_course_deg = 0;
  bool have_course = false;
  Vec3 leg_start_m = fixes.front().position_m;
  for (const LocalFix& f : fixes) {
    const double dx_m = f.position_m.x - leg_start_m.x, dy_m = f.position_m.y - leg_start_m.y;
    if (std::hypot(dx_m, dy_m) < kTurningLegM) continue;
    const double course_deg = units::rad_to_deg(std::atan2(dy_m, dx_m));
    if (have_course) total_deg += std::abs(wrap_180(course_deg - last_course_deg));
    last_course_deg = course_deg;
    have_course = true;
    leg_start_m = f.position_m;
  }
  return total_deg;
}

}  // namespace gyropanel::interop
