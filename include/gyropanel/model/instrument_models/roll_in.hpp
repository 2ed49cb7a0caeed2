#pragma once
// Roll-in: the aircraft's bank follows the flight's (the table's roll, or the coordinated
// bank of its turn rate) at most at params.roll_rate_dps, instead of snapping to it.
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

struct RollInState {
  double bank_deg = 0.0;
  double roll_rate_dps = 0.0;  // of the last step that had a length
};

void roll_in_step(RollInState& s, const RealInstrumentParams& p, double target_bank_deg, double dt_s);

}  // namespace gyropanel::instrument_models
