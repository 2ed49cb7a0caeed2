#pragma once
// How much a fitted table turns against how much its track does, for the import's report.
#include <vector>

#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/model/flight_plan.hpp"

namespace gyropanel::interop {

// Legs shorter than this between fixes are not counted in a track's turning: at walking
// pace GPS noise turns the course every second.
inline constexpr double kTurningLegM = 150.0;

// The sum of |heading change| over the table's rows (degrees).
double table_turn_deg(const FlightPlan& plan);

// The track's own turning: the sum of |course change| between legs of at least kTurningLegM
// (degrees), each leg from the last leg's end to the first fix that far from it.
double track_turn_deg(const std::vector<LocalFix>& fixes);

}  // namespace gyropanel::interop
