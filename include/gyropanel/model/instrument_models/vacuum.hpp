#pragma once
// The engine-driven vacuum pump of the attitude and heading gyros: with its regulator it gives
// full suction from vacuum_full_suction_rpm up, proportional below, nothing once it failed.
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

// The suction as a fraction of full, [0, 1].
double vacuum_suction(const RealInstrumentParams& p, double engine_rpm, bool failed);

}  // namespace gyropanel::instrument_models
