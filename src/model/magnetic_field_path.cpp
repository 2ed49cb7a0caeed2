// The field along a flight, sampled in time (magnetic_field_path.hpp).
#include "gyropanel/model/magnetic_field_path.hpp"

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <algorithm>
#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/magnetic_field.hpp"
#include "gyropanel/model/trajectory.hpp"

namespace gyropanel {

MagneticFieldAlongPath::MagneticFieldAlongPath(const Trajectory& trajectory, const FlightEnvironment& env,
                                               const MagneticModel& model, double year)
    : duration_s_(trajectory.duration_s()) {
  const GeographicLib::AzimuthalEquidistant projection(GeographicLib::Geodesic::WGS84());
  const long long last = std::max(0LL, (long long)std::ceil(duration_s_ / kMagneticSampleIntervalS));
  for (long long i = 0; i <= last; ++i) {
    const double t = std::min(duration_s_, double(i) * kMagneticSampleIntervalS);
    const FlightState fs = trajectory.state_at(t);
    double lat = env.origin_lat_deg, lon = env.origin_lon_deg, azimuth = 0.0, scale = 0.0;
    if (i > 0)  // GeographicLib's projection has x east and y north
      projection.Reverse(env.origin_lat_deg, env.origin_lon_deg, fs.position.y, fs.position.x, lat, lon, azimuth,
                         scale);
    const MagneticElements e = model.at(lat, lon, env.field_elevation_m + fs.position.z, year);
    variation_deg_.push_back(env.variation_deg ? *env.variation_deg : e.declination_deg);
    dip_deg_.push_back(env.dip_deg ? *env.dip_deg : e.inclination_deg);
  }
}

double MagneticFieldAlongPath::sample(const std::vector<double>& v, double t_s, bool angle) const {
  if (v.empty()) return 0.0;
  const double t = std::clamp(std::isfinite(t_s) ? t_s : 0.0, 0.0, duration_s_);
  const double u = t / kMagneticSampleIntervalS;
  const std::size_t i = std::min(v.size() - 1, std::size_t(std::floor(u)));
  if (i + 1 >= v.size()) return v[i];
  // The last interval may be short: its end sample is at the flight's end.
  const double t0 = double(i) * kMagneticSampleIntervalS;
  const double t1 = std::min(duration_s_, t0 + kMagneticSampleIntervalS);
  const double f = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  const double step = angle ? wrap_180(v[i + 1] - v[i]) : v[i + 1] - v[i];
  return v[i] + f * step;
}

double MagneticFieldAlongPath::variation_deg(double t_s) const { return sample(variation_deg_, t_s, true); }
double MagneticFieldAlongPath::dip_deg(double t_s) const { return sample(dip_deg_, t_s, false); }

}  // namespace gyropanel
