// The flown path's CSV (fly_trace.hpp), in fixed decimals so that the same flight is the same
// bytes.
#include "gyropanel/cli/fly_trace.hpp"

#include <cmath>
#include <cstdio>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::cli {

std::string fly_trace_text(const FlownPath& path) {
  std::string text = "t_s,x_m,y_m,z_m,tas_kt,heading_deg,bank_deg,pitch_deg,vs_fpm,throttle\n";
  char row[256];
  for (const PointMassState& s : path.samples) {
    const double vs_fpm = units::mps_to_fpm(s.tas_mps * std::sin(s.path_angle_rad));
    std::snprintf(row, sizeof row, "%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.1f,%.3f\n", s.t_s, s.position_m.x,
                  s.position_m.y, s.position_m.z, units::mps_to_kt(s.tas_mps),
                  wrap_360(units::rad_to_deg(s.heading_rad)), units::rad_to_deg(s.bank_rad),
                  units::rad_to_deg(pitch_rad(s)), vs_fpm, s.throttle);
    text += row;
  }
  return text;
}

}  // namespace gyropanel::cli
