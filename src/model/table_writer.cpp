// A maneuver table's text from a plan.
#include "gyropanel/model/table_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {

double round_to_3_decimals(double v) {
  // Away from a tie (and below 10^6) the nearest whole number of thousandths is the one "%.3f"
  // writes (v * 1000 is off the exact product by less than 10^-7), and k / 1000 is the double
  // nearest to it, as strtod reads it: the same bits without the text.
  const double thousandths = v * 1000.0, k = std::nearbyint(thousandths);
  if (std::abs(thousandths) < 1e9 && std::abs(thousandths - k) < 0.5 - 1e-6) return k / 1000.0;
  char text[64];
  std::snprintf(text, sizeof text, "%.3f", v);
  return std::strtod(text, nullptr);
}

std::vector<double> table_durations_min(const FlightPlan& plan, int decimals) {
  std::vector<double> out;
  out.reserve(plan.maneuvers.size());
  const double steps_per_min = std::pow(10.0, decimals);
  double end_min = 0.0;
  long long end_steps_before = 0;
  for (const Maneuver& m : plan.maneuvers) {
    end_min += m.duration_s / units::kSecondsPerMinute;
    if (decimals < 0 || !(m.duration_s > 0.0)) {  // as it is; an instant (the first row) stays one
      out.push_back(m.duration_s / units::kSecondsPerMinute);
      continue;
    }
    const long long end_steps = std::max(std::llround(end_min * steps_per_min), end_steps_before + 1);
    out.push_back(double(end_steps - end_steps_before) / steps_per_min);
    end_steps_before = end_steps;
  }
  return out;
}

std::string format_table_text(const FlightPlan& plan, const std::vector<std::string>& comment_lines,
                              int duration_decimals) {
  std::string out;
  for (const std::string& c : comment_lines) out += "# " + c + "\n";
  out += format_setting_lines(plan.settings);
  // The roll column only when a row gives its roll; a row without one leaves it empty.
  const bool with_roll = std::any_of(plan.maneuvers.begin(), plan.maneuvers.end(),
                                     [](const Maneuver& m) { return m.roll_deg.has_value(); });
  out += with_roll ? kTableHeaderLineWithRoll : kTableHeaderLine;
  out += '\n';
  const std::vector<double> durations_min = table_durations_min(plan, duration_decimals);
  for (std::size_t k = 0; k < plan.maneuvers.size(); ++k) {
    const Maneuver& m = plan.maneuvers[k];
    out += std::to_string(k) + ',' + number_text(round_to_3_decimals(units::mps_to_kmh(m.v_hor_mps))) + ',' +
           number_text(round_to_3_decimals(units::mps_to_kmh(m.v_vert_mps))) + ',' + number_text(m.heading_deg) + ',' +
           number_text(durations_min[k]) + ',';
    if (with_roll) out += (m.roll_deg ? number_text(round_to_3_decimals(*m.roll_deg)) : std::string()) + ',';
    out += csv::escape_field(m.note) + '\n';
  }
  return out;
}

}  // namespace gyropanel
