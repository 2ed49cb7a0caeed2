#include "gyropanel/model/instrument_models/vsi.hpp"

#include <cmath>

#include "gyropanel/model/units.hpp"

namespace gyropanel::instrument_models {

VsiState vsi_start(double static_alt_m) { return VsiState{static_alt_m, static_alt_m}; }

// The lag integrated exactly for a static pressure altitude that changes linearly over the
// step (a first-order hold), so a steady climb reads its rate without a bias from the step size.
void vsi_step(VsiState& s, const RealInstrumentParams& p, double static_alt_m, double dt_s) {
  const double u0 = s.static_alt_m;
  const double u1 = static_alt_m;
  if (dt_s > 0.0 && p.vsi_lag_s > 0.0) {
    const double h = dt_s / p.vsi_lag_s;
    const double one_minus_a = -std::expm1(-h);
    const double ramp = h < 1e-4 ? h / 2.0 - h * h / 6.0 : 1.0 - one_minus_a / h;
    s.case_alt_m = (1.0 - one_minus_a) * s.case_alt_m + one_minus_a * u0 + (u1 - u0) * ramp;
  } else if (p.vsi_lag_s <= 0.0) {
    s.case_alt_m = u1;
  }
  s.static_alt_m = u1;
}

double vsi_read_fpm(const VsiState& s, const RealInstrumentParams& p, double static_alt_m) {
  return units::mps_to_fpm((static_alt_m - s.case_alt_m) / p.vsi_lag_s);
}

}  // namespace gyropanel::instrument_models
