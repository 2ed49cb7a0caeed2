#pragma once
// The whole dynamic state of the real instruments after step `k` (t = k x step_s): one value,
// a struct of the models' states, so a checkpoint is a copy and a seek from it repeats the
// same steps bit for bit.
#include <cstddef>
#include <limits>

#include "gyropanel/model/instrument_models/attitude_gyro.hpp"
#include "gyropanel/model/instrument_models/engine.hpp"
#include "gyropanel/model/instrument_models/heading_gyro.hpp"
#include "gyropanel/model/instrument_models/magnetic_compass.hpp"
#include "gyropanel/model/instrument_models/roll_in.hpp"
#include "gyropanel/model/instrument_models/slip_ball.hpp"
#include "gyropanel/model/instrument_models/turn_coordinator.hpp"
#include "gyropanel/model/instrument_models/vsi.hpp"
#include "gyropanel/model/real_environment.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/turbulence_response.hpp"

namespace gyropanel::instrument_models {

// What the flight gives the instruments at one instant.
struct FlightInputs {
  double t_s = 0.0;  // clamped to the flight
  FlightState fs;
  double a_hor_mps2 = 0.0;
  double a_vert_mps2 = 0.0;
  IsaState air;  // of the day, at the aircraft
  FailureMask failures = 0;
  double variation_deg = 0.0;  // the magnetic field at the aircraft (magnetic_field_path.hpp)
  double dip_deg = 0.0;
  bool take_off_roll = false;  // full throttle (real_instruments.cpp)
  GustResponse gust;           // the aircraft's answer to the turbulence (turbulence_response.hpp)
  // The pilot's throttle (0 .. 1) while the aircraft is flown (live_instruments.hpp): the engine
  // gives its power (engine.hpp's propeller_at). NaN for a table: the power the path needs.
  double throttle = std::numeric_limits<double>::quiet_NaN();
};

struct InstrumentState {
  long long k = 0;
  std::size_t next_action = 0;  // pilot actions before this index have been applied
  double kollsman_hpa = 1013.25;
  RollInState roll_in;
  VsiState vsi;
  CompassState compass;
  AttitudeGyroState attitude;
  HeadingGyroState heading;
  TurnCoordinatorState turn;
  SlipBallState ball;
  EngineState engine;
};

}  // namespace gyropanel::instrument_models
