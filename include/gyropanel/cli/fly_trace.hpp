#pragma once
// `gyropanel fly --trace`: the flown path as CSV, one row per 0.1 s sample:
// t_s,x_m,y_m,z_m,tas_kt,heading_deg,bank_deg,pitch_deg,vs_fpm,throttle.
#include <string>

#include "gyropanel/model/fly_schedule.hpp"

namespace gyropanel::cli {

std::string fly_trace_text(const FlownPath& path);

}  // namespace gyropanel::cli
