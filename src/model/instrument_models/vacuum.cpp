#include "gyropanel/model/instrument_models/vacuum.hpp"

#include <algorithm>

namespace gyropanel::instrument_models {

double vacuum_suction(const RealInstrumentParams& p, double engine_rpm, bool failed) {
  return failed ? 0.0 : std::clamp(engine_rpm / p.vacuum_full_suction_rpm, 0.0, 1.0);
}

}  // namespace gyropanel::instrument_models
