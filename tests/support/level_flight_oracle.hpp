#pragma once
// The shaft power a level, unaccelerated flight needs, from the drag polar: the oracle of the
// engine's and the instruments' tests (one copy: test files are compiled together, docs/build.md).
#include "gyropanel/model/real_instrument_params.hpp"
#include "support/test_constants.hpp"

namespace gyropanel::test {

// (D V) / eta at true airspeed v (m/s) in air of density rho (kg/m³), D from the drag polar.
inline double level_power_w(const RealInstrumentParams& p, double v, double rho) {
  const double qs = 0.5 * rho * v * v * p.wing_area_m2;
  const double cl = p.mass_kg * kG / qs;
  return qs * (p.cd0 + p.induced_drag_k * cl * cl) * v / p.prop_efficiency;
}

}  // namespace gyropanel::test
