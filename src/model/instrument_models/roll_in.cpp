#include "gyropanel/model/instrument_models/roll_in.hpp"

#include <algorithm>

namespace gyropanel::instrument_models {

void roll_in_step(RollInState& s, const RealInstrumentParams& p, double target_bank_deg, double dt_s) {
  const double old_bank = s.bank_deg;
  const double max_roll = p.roll_rate_dps * dt_s;
  s.bank_deg += std::clamp(target_bank_deg - s.bank_deg, -max_roll, max_roll);
  // A zero-length step keeps the rate of the last real one.
  if (dt_s > 0.0) s.roll_rate_dps = (s.bank_deg - old_bank) / dt_s;
}

}  // namespace gyropanel::instrument_models
