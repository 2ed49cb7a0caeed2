#include "gyropanel/views/trajectory_series.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "gyropanel/model/units.hpp"

namespace gyropanel::views {

const char* unit_symbol(DistanceUnit unit) { return unit == DistanceUnit::Kilometres ? "km" : "m"; }
double metres_per(DistanceUnit unit) { return unit == DistanceUnit::Kilometres ? 1000.0 : 1.0; }

std::string flight_title(const FlightPlan& plan) { return std::filesystem::path(plan.name).filename().string(); }

DistanceUnit pick_distance_unit(const Extents& e) {
  const double span_m = std::max({e.x_max_m - e.x_min_m, e.y_max_m - e.y_min_m, e.z_max_m - e.z_min_m});
  return span_m >= 10'000.0 ? DistanceUnit::Kilometres : DistanceUnit::Metres;
}

FlightSeries make_flight_series(const Trajectory& trajectory, std::optional<DistanceUnit> unit) {
  FlightSeries fs;
  fs.flight_name = flight_title(trajectory.plan());
  fs.distance_unit = unit ? *unit : pick_distance_unit(trajectory.summary().extents);
  const double per = 1.0 / metres_per(fs.distance_unit);
  const auto& samples = trajectory.samples();
  const std::size_t n = samples.size();

  auto t = std::make_shared<std::vector<double>>(n);
  std::vector<double> vn(n), ve(n), vu(n), xn(n), ye(n), zu(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Sample& s = samples[i];
    (*t)[i] = s.t_s / units::kSecondsPerMinute;
    const ProfilePoint p = profile_at(trajectory.plan(), s.t_s);
    const double h = units::deg_to_rad(p.heading_deg);
    vn[i] = units::mps_to_kmh(p.v_hor_mps * std::cos(h));
    ve[i] = units::mps_to_kmh(p.v_hor_mps * std::sin(h));
    vu[i] = units::mps_to_kmh(p.v_vert_mps);
    xn[i] = s.position.x * per;
    ye[i] = s.position.y * per;
    zu[i] = s.position.z * per;
  }
  fs.t_min = t;
  fs.v_north_kmh = SampledSeries(t, std::move(vn));
  fs.v_east_kmh = SampledSeries(t, std::move(ve));
  fs.v_up_kmh = SampledSeries(t, std::move(vu));
  fs.x_north = SampledSeries(t, std::move(xn));
  fs.y_east = SampledSeries(t, std::move(ye));
  fs.z_up = SampledSeries(t, std::move(zu));
  for (int m = 1; m <= trajectory.plan().maneuver_count(); ++m)
    fs.maneuver_start_min.push_back(trajectory.start_time_s(m) / units::kSecondsPerMinute);
  fs.duration_min = trajectory.duration_s() / units::kSecondsPerMinute;
  return fs;
}

}  // namespace gyropanel::views
