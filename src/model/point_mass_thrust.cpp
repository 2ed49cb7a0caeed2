// The point-mass aircraft's thrust, in one place: today the engine's power available (the
// Gagg-Ferrar lapse the engine model uses, engine.cpp) through the propeller's efficiency,
// P eta / V, held at the thrust of kThrustCapSpeedMps below it (a fixed-pitch propeller's
// static thrust is finite). The propeller's own thrust curve replaces this function.
#include <algorithm>

#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/point_mass.hpp"

namespace gyropanel {
namespace {

// Below this TAS the thrust stays P eta / 30 m/s (about 3.2 kN for the trainer: published C172
// static thrust estimates are 2.5-3.5 kN).
constexpr double kThrustCapSpeedMps = 30.0;

}  // namespace

double point_mass_thrust_n(const PointMassAircraft& a, double throttle, double tas_mps, double density_kgm3) {
  if (!a.has_engine) return 0.0;
  const double sigma = density_kgm3 / isa::kRho0_kgm3;
  const double available_w = a.max_power_kw * 1000.0 * std::max(0.0, 1.132 * sigma - 0.132);
  return std::clamp(throttle, 0.0, 1.0) * a.prop_efficiency * available_w / std::max(tas_mps, kThrustCapSpeedMps);
}

}  // namespace gyropanel
