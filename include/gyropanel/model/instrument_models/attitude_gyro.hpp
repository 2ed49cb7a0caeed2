#pragma once
// The vacuum attitude indicator: indicated = true attitude + error (+ FG's under-spin error).
// The erection system drives the error toward that of the apparent vertical (-f) at most
// ai_erection_rate_dpm x spin x suction, proportionally below (time constant
// ai_erection_tau_s): in a coordinated turn toward wings level, under acceleration toward
// nose up, in straight steady flight back to true. Crossing the bank or pitch limit (on the
// aircraft's attitude) tumbles it: the gyro topples by the tumble kicks and re-erects at
// ai_tumbled_erection_rate_dpm until it is within 2 deg of erect. Caged it reads 0/0;
// uncaged it starts erect to the aircraft's attitude of that moment.
#include "gyropanel/model/real_instrument_params.hpp"
#include "gyropanel/model/vec3.hpp"

namespace gyropanel::instrument_models {

struct AttitudeGyroState {
  double spin = 1.0;
  double err_roll_deg = 0.0;
  double err_pitch_deg = 0.0;
  bool tumbled = false;
  bool beyond_limits = false;  // the aircraft was past a limit at the last step
  bool caged = false;
};

struct AttitudeGyroInputs {
  double bank_deg = 0.0;  // the aircraft's (rolled-in) bank
  double pitch_deg = 0.0;
  Vec3 f_body_mps2;      // specific force in body axes (frames.hpp)
  double suction = 1.0;  // vacuum.hpp
  double dt_s = 0.0;
};

struct AttitudeGyroReading {
  double roll_deg = 0.0;   // (-180, 180]
  double pitch_deg = 0.0;  // [-90, 90]
};

bool beyond_attitude_limits(const RealInstrumentParams& p, double bank_deg, double pitch_deg);
// Erect at the start, knowing whether the aircraft is already past a limit.
AttitudeGyroState attitude_gyro_start(const RealInstrumentParams& p, double bank_deg, double pitch_deg);
void attitude_gyro_step(AttitudeGyroState& s, const RealInstrumentParams& p, const AttitudeGyroInputs& in);
void attitude_gyro_cage(AttitudeGyroState& s);
void attitude_gyro_uncage(AttitudeGyroState& s, double bank_deg, double pitch_deg);
AttitudeGyroReading attitude_gyro_read(const AttitudeGyroState& s, const RealInstrumentParams& p, double bank_deg,
                                       double pitch_deg);

}  // namespace gyropanel::instrument_models
