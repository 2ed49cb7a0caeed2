#include "gyropanel/model/instrument_models/slip_ball.hpp"

#include <algorithm>

#include "gyropanel/model/instrument_models/sensor_dynamics.hpp"

namespace gyropanel::instrument_models {

double ball_target(const Frames& frames, double full_scale_ratio) {
  const double lateral = frames.f_body_mps2.y;
  const double normal = -frames.f_body_mps2.z;
  if (normal > 0.0) return std::clamp(-(lateral / normal) / full_scale_ratio, -1.0, 1.0);
  // Nothing holds it to the floor: it goes to the stop the lateral force pushes it to.
  if (lateral != 0.0) return lateral > 0.0 ? -1.0 : 1.0;
  return 0.0;
}

SlipBallState slip_ball_start(const Frames& frames, const RealInstrumentParams& p) {
  return SlipBallState{ball_target(frames, p.ball_full_scale_ratio)};
}

void slip_ball_step(SlipBallState& s, const RealInstrumentParams& p, const Frames& frames, double dt_s) {
  s.position = lag(s.position, ball_target(frames, p.ball_full_scale_ratio), dt_s, p.ball_lag_s);
}

double slip_ball_read(const SlipBallState& s) { return s.position; }

}  // namespace gyropanel::instrument_models
