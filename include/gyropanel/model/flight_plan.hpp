#pragma once
// A validated maneuver table in SI units. Row 0 is the initial state (duration 0);
// maneuver n (n >= 1) goes linearly from the values of row n-1 to those of row n.
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/model/flight_settings.hpp"

namespace gyropanel {

struct Maneuver {
  double v_hor_mps = 0.0;           // horizontal (ground) speed, >= 0
  double v_vert_mps = 0.0;          // vertical speed, + up
  double heading_deg = 0.0;         // clockwise from north, NOT wrapped (-360 and 0 differ)
  double duration_s = 0.0;          // 0 for row 0, > 0 for every later row
  std::optional<double> roll_deg;   // + right wing down; present iff the table has the column
  std::optional<double> pitch_deg;  // + nose up; present iff the table has the column
  std::string note;
  int source_line = 0;  // 1-based line in the file, for messages
};

struct FlightPlan {
  std::string name;  // file name or built-in name, for titles
  std::vector<Maneuver> maneuvers;
  bool has_roll = false;
  bool has_pitch = false;
  FlightSettings settings;  // the `#!` lines above the header; defaults when there are none

  double total_duration_s() const {
    double t = 0.0;
    for (const auto& m : maneuvers) t += m.duration_s;
    return t;
  }
  // Number of maneuvers after the initial state row.
  int maneuver_count() const { return maneuvers.empty() ? 0 : int(maneuvers.size()) - 1; }
};

}  // namespace gyropanel
