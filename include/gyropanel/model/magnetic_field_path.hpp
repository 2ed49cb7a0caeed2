#pragma once
// The variation and dip along a flight for the real instruments: the magnetic model's
// (magnetic_field.hpp) at the aircraft's position every kMagneticSampleIntervalS of flight
// time, linear in time between those samples, so any instant (a seek, a checkpoint) gets the
// same value however it is reached. Positions: the trajectory's local x north, y east from
// the origin as an azimuthal equidistant projection (as the exports place them), height the
// field elevation plus z. An explicit variation or dip (the file's, --variation, --dip) holds
// for the whole flight.
#include <vector>

#include "gyropanel/model/real_environment.hpp"

namespace gyropanel {

class MagneticModel;
class Trajectory;

// At 250 km/h a sample is 0.7 km from the next: the field changes by a few thousandths of a
// degree over that, except near the magnetic poles.
inline constexpr double kMagneticSampleIntervalS = 10.0;

class MagneticFieldAlongPath {
 public:
  MagneticFieldAlongPath() = default;
  MagneticFieldAlongPath(const Trajectory& trajectory, const FlightEnvironment& env, const MagneticModel& model,
                         double year);
  double variation_deg(double t_s) const;  // east +
  double dip_deg(double t_s) const;        // down +

 private:
  double sample(const std::vector<double>& v, double t_s, bool angle) const;
  std::vector<double> variation_deg_, dip_deg_;  // at 0, interval, 2 interval, ..., the end
  double duration_s_ = 0.0;
};

}  // namespace gyropanel
