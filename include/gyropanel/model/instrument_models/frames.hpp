#pragma once
// The specific force the instruments feel, in the local frame and in body axes, from the
// flight path and the aircraft's attitude.
#include "gyropanel/model/vec3.hpp"

namespace gyropanel::instrument_models {

struct FlightPathInputs {
  double heading_deg = 0.0;
  double pitch_deg = 0.0;
  double bank_deg = 0.0;  // the rolled-in bank, + right wing down
  double v_hor_mps = 0.0;
  double turn_rate_dps = 0.0;  // + clockwise
  double a_hor_mps2 = 0.0;     // along the track
  double a_vert_mps2 = 0.0;    // up
};

struct Frames {
  Vec3 f_ned_mps2;   // specific force a - g, local frame (north, east, down)
  Vec3 f_body_mps2;  // the same in body axes: x forward, y right wing, z down
  Vec3 x_body;       // the nose, a unit vector in the local frame
};

// a = a_hor along the track + v_hor x omega across it + a_vert up; body axes by the 3-2-1
// Euler angles heading, pitch, bank.
Frames frames_of(const FlightPathInputs& in);

}  // namespace gyropanel::instrument_models
