#pragma once
// The inclinometer's ball: -(lateral / normal specific force) / full-scale ratio, clamped to
// the stops, through a first-order lag (FG slip_skid_ball.cxx). Centred in a coordinated turn.
#include "gyropanel/model/instrument_models/frames.hpp"
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

struct SlipBallState {
  double position = 0.0;  // -1 left stop ... +1 right stop
};

// Where the ball settles under the specific force of `frames`.
double ball_target(const Frames& frames, double full_scale_ratio);
SlipBallState slip_ball_start(const Frames& frames, const RealInstrumentParams& p);
void slip_ball_step(SlipBallState& s, const RealInstrumentParams& p, const Frames& frames, double dt_s);
double slip_ball_read(const SlipBallState& s);

}  // namespace gyropanel::instrument_models
