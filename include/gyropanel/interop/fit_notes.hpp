#pragma once
// The English note the track fit gives each row ("climb, left turn 270°"), and the plan of the
// fitted rows with their notes.
#include <string>
#include <vector>

#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/model/flight_plan.hpp"

namespace gyropanel::interop::fit {

// What the maneuver from row a to row b does: "climb, left turn 270°", "level, straight",
// "still on the ground".
std::string maneuver_note(const Knot& a, const Knot& b);

// The rows as a plan (settings left empty), the first row noted "start of the track".
FlightPlan plan_of(const std::vector<Knot>& knots);

}  // namespace gyropanel::interop::fit
