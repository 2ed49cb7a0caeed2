// A maneuver table's text from a plan.
#include "gyropanel/model/table_writer.hpp"

#include <cstdio>
#include <cstdlib>

#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {

double round_to_3_decimals(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f", v);
  return std::strtod(text, nullptr);
}

std::string format_table_text(const FlightPlan& plan, const std::vector<std::string>& comment_lines) {
  std::string out;
  for (const std::string& c : comment_lines) out += "# " + c + "\n";
  out += format_setting_lines(plan.settings);
  out += kTableHeaderLine;
  out += '\n';
  for (std::size_t k = 0; k < plan.maneuvers.size(); ++k) {
    const Maneuver& m = plan.maneuvers[k];
    out += std::to_string(k) + ',' + number_text(round_to_3_decimals(units::mps_to_kmh(m.v_hor_mps))) + ',' +
           number_text(round_to_3_decimals(units::mps_to_kmh(m.v_vert_mps))) + ',' + number_text(m.heading_deg) + ',' +
           number_text(m.duration_s / units::kSecondsPerMinute) + ',' + csv::escape_field(m.note) + '\n';
  }
  return out;
}

}  // namespace gyropanel
