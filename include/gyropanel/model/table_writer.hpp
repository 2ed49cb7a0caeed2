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

// v to 3 decimals, as the double that its 3-decimal text reads back as (so that the table,
// written with the shortest round-trip text, shows "123.456", not "123.45600000000002").
double round_to_3_decimals(double v);

// The plan as a maneuver table's text: `comment_lines` (each given "# "), the setting lines,
// then the header and one row per maneuver (speeds in km/h to 3 decimals, the heading and the
// duration as they are).
std::string format_table_text(const FlightPlan& plan, const std::vector<std::string>& comment_lines);

}  // namespace gyropanel
