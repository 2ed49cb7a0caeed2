// The point-mass aircraft's thrust, in one place: the fixed-pitch propeller of the real
// instruments' engine model (instrument_models::propeller_at, engine.cpp), so the thrust a
// flown flight integrates is the one whose RPM and fuel flow the instruments show.
#include "gyropanel/model/instrument_models/engine.hpp"
#include "gyropanel/model/point_mass.hpp"

namespace gyropanel {

double point_mass_thrust_n(const PointMassAircraft& a, double throttle, double tas_mps, double density_kgm3) {
  if (!a.has_engine) return 0.0;
  return instrument_models::propeller_at(a.engine_params, a.engine, throttle, tas_mps, density_kgm3).thrust_n;
}

// The throttle (0..1) whose thrust is thrust_n, by bisection: the thrust rises with the throttle
// (more power turns the propeller faster). 0 when even idle gives that much, 1 when full
// throttle does not.
double point_mass_throttle_for_thrust(const PointMassAircraft& a, double thrust_n, double tas_mps,
                                      double density_kgm3) {
  if (!a.has_engine) return 0.0;
  if (point_mass_thrust_n(a, 0.0, tas_mps, density_kgm3) >= thrust_n) return 0.0;
  if (point_mass_thrust_n(a, 1.0, tas_mps, density_kgm3) <= thrust_n) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (point_mass_thrust_n(a, mid, tas_mps, density_kgm3) < thrust_n ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace gyropanel
