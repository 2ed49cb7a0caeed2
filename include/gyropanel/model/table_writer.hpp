#pragma once
// The one writer of a maneuver table's text: the header line and a row per maneuver, with
// numbers that read back exactly. The track fit (interop) writes its tables with it, and the
// table document (document) starts a new flight from it.
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/flight_plan.hpp"

namespace gyropanel {

// The columns the writer gives, in its order.
inline constexpr std::string_view kTableHeaderLine = "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note";
// With a roll column, when some row gives its roll (the rows that do not leave it empty).
inline constexpr std::string_view kTableHeaderLineWithRoll =
    "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,roll_deg,note";

// v to 3 decimals, as the double that its 3-decimal text reads back as (so that the table,
// written with the shortest round-trip text, shows "123.456", not "123.45600000000002").
double round_to_3_decimals(double v);

// Durations are written to 5 decimals of a minute by default (0.6 ms; "0.93333", not
// "0.9333333333333333"): finer than the millisecond of the recorders' fix times.
inline constexpr int kDurationDecimals = 5;
inline constexpr int kExactDurations = -1;  // the shortest text that reads back as the double

// The plan's durations in minutes as the writer gives them: with `decimals` >= 0, each
// maneuver's end time is rounded to 10^-decimals of a minute (so that the roundings do not
// add up along the flight: every row ends within half a step of the plan's), and a maneuver
// that lasts keeps at least one step; kExactDurations gives them as they are.
std::vector<double> table_durations_min(const FlightPlan& plan, int decimals = kDurationDecimals);

// The plan as a maneuver table's text: `comment_lines` (each given "# "), the setting lines,
// then the header and one row per maneuver (speeds in km/h to 3 decimals, the heading as it
// is, the duration as table_durations_min gives it).
std::string format_table_text(const FlightPlan& plan, const std::vector<std::string>& comment_lines,
                              int duration_decimals = kDurationDecimals);

}  // namespace gyropanel
