#pragma once
// The time series of the seed's Figures 11 and 12, from a sampled trajectory: speed per axis
// (km/h) and displacement per axis (m or km), on the trajectory's own time grid (minutes,
// the unit of the maneuver table). Built once per trajectory; the plots only read it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/views/series.hpp"

namespace gyropanel::views {

enum class DistanceUnit { Metres, Kilometres };
const char* unit_symbol(DistanceUnit unit);  // "m" / "km"
double metres_per(DistanceUnit unit);        // 1 / 1000
// The plan's name without its directories ("flight1.csv"), for titles.
std::string flight_title(const FlightPlan& plan);

// Kilometres once the flight spans 10 km or more in any direction; metres below.
DistanceUnit pick_distance_unit(const Extents& extents);

struct FlightSeries {
  std::string flight_name;
  std::shared_ptr<const std::vector<double>> t_min;  // sample times
  // Figure 11: v_x = v_hor cos(heading) (north), v_y = v_hor sin(heading) (east), v_z (up),
  // from the table's linear profiles at each sample time, in km/h.
  SampledSeries v_north_kmh, v_east_kmh, v_up_kmh;
  // Figure 12: x (north), y (east), z (up) of the samples, in distance_unit.
  DistanceUnit distance_unit = DistanceUnit::Metres;
  SampledSeries x_north, y_east, z_up;
  std::vector<double> maneuver_start_min;  // maneuver n starts at [n - 1]
  double duration_min = 0.0;
};

// unit: nullopt picks it from the flight's extents.
FlightSeries make_flight_series(const Trajectory& trajectory, std::optional<DistanceUnit> unit = std::nullopt);

}  // namespace gyropanel::views
