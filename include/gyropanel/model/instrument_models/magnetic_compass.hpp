#pragma once
// The magnetic compass: the card hangs along the apparent gravity -f and its magnet points
// along the Earth's field projected onto the card's plane; the target reading is the angle, in
// that plane, from the projected field to the projected nose. This one model gives the
// northerly turning error (the card banks with the aircraft in a coordinated turn; FG's
// Williams formula is its steady-turn case) and the acceleration error (ANDS) with the right
// signs in both hemispheres. The card swings to it as a damped second-order system:
// c'' + 2 zeta wn c' + wn^2 c = wn^2 target (semi-implicit Euler).
#include "gyropanel/model/instrument_models/frames.hpp"
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

struct CompassState {
  double card_deg = 0.0;
  double card_rate_dps = 0.0;
};

// The card's target reading (deg, [0, 360)) under the specific force of `frames`.
double compass_target_deg(const Frames& frames, double variation_deg, double dip_deg);
// Settled on the target.
CompassState compass_start(double target_deg);
void compass_step(CompassState& s, const RealInstrumentParams& p, double target_deg, double dt_s);
double compass_read_deg(const CompassState& s);  // [0, 360)

}  // namespace gyropanel::instrument_models
