#include "gyropanel/model/instrument_models/attitude_gyro.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/instrument_models/sensor_dynamics.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::instrument_models {
namespace {

// The gyro topples by the tumble kicks, in the direction the aircraft was going.
void tumble(AttitudeGyroState& s, const RealInstrumentParams& p, double bank_deg, double pitch_deg) {
  s.tumbled = true;
  s.err_roll_deg = wrap_180(s.err_roll_deg + (bank_deg >= 0.0 ? 1.0 : -1.0) * p.ai_tumble_roll_kick_deg);
  s.err_pitch_deg += (pitch_deg >= 0.0 ? 1.0 : -1.0) * p.ai_tumble_pitch_kick_deg;
}

// The erection system drives the error toward that of the apparent vertical.
void erect(AttitudeGyroState& s, const RealInstrumentParams& p, const AttitudeGyroInputs& in) {
  // The apparent vertical, as the attitude it would give.
  const Vec3 g_app = -1.0 * in.f_body_mps2;
  const double app_roll = units::rad_to_deg(std::atan2(g_app.y, g_app.z));
  const double app_pitch = units::rad_to_deg(std::atan2(-g_app.x, std::hypot(g_app.y, g_app.z)));
  const double d_roll = wrap_180(wrap_180(app_roll - in.bank_deg) - s.err_roll_deg);
  const double d_pitch = (app_pitch - in.pitch_deg) - s.err_pitch_deg;
  const double rate_dps =
      (s.tumbled ? p.ai_tumbled_erection_rate_dpm : p.ai_erection_rate_dpm) / 60.0 * std::min(s.spin, in.suction);
  const auto erection = [&](double d) { return std::clamp(d / p.ai_erection_tau_s, -rate_dps, rate_dps) * in.dt_s; };
  s.err_roll_deg = wrap_180(s.err_roll_deg + erection(d_roll));
  s.err_pitch_deg += erection(d_pitch);
  if (s.tumbled && std::abs(d_roll) < 2.0 && std::abs(d_pitch) < 2.0) s.tumbled = false;
}

}  // namespace

bool beyond_attitude_limits(const RealInstrumentParams& p, double bank_deg, double pitch_deg) {
  return std::abs(wrap_180(bank_deg)) > p.ai_bank_limit_deg || std::abs(pitch_deg) > p.ai_pitch_limit_deg;
}

AttitudeGyroState attitude_gyro_start(const RealInstrumentParams& p, double bank_deg, double pitch_deg) {
  AttitudeGyroState s;
  s.beyond_limits = beyond_attitude_limits(p, bank_deg, pitch_deg);
  return s;
}

void attitude_gyro_step(AttitudeGyroState& s, const RealInstrumentParams& p, const AttitudeGyroInputs& in) {
  s.spin = spin_toward(s.spin, in.suction, in.dt_s, p);
  const bool beyond = beyond_attitude_limits(p, in.bank_deg, in.pitch_deg);
  if (s.caged) {
    s.err_roll_deg = 0.0;
    s.err_pitch_deg = 0.0;
  } else {
    // Only the crossing tumbles it: staying past a limit does not kick it again.
    if (beyond && !s.beyond_limits) tumble(s, p, in.bank_deg, in.pitch_deg);
    erect(s, p, in);
  }
  s.beyond_limits = beyond;
}

void attitude_gyro_cage(AttitudeGyroState& s) {
  s.caged = true;
  s.tumbled = false;
}

void attitude_gyro_uncage(AttitudeGyroState& s, double bank_deg, double pitch_deg) {
  if (!s.caged) return;
  s.caged = false;
  s.err_roll_deg = wrap_180(-bank_deg);
  s.err_pitch_deg = -pitch_deg;
}

AttitudeGyroReading attitude_gyro_read(const AttitudeGyroState& s, const RealInstrumentParams& p, double bank_deg,
                                       double pitch_deg) {
  AttitudeGyroReading r;
  if (s.caged) return r;
  // FG's under-spin error: ((spin0 - spin) / spin0)^2 x the under-spin angles below spin0.
  double under = 0.0;
  if (s.spin < p.ai_underspin_spin && p.ai_underspin_spin > 0.0) {
    const double x = (p.ai_underspin_spin - s.spin) / p.ai_underspin_spin;
    under = x * x;
  }
  r.roll_deg = -wrap_180(-(bank_deg + s.err_roll_deg + under * p.ai_underspin_roll_deg));  // (-180, 180]
  r.pitch_deg = std::clamp(pitch_deg + s.err_pitch_deg + under * p.ai_underspin_pitch_deg, -90.0, 90.0);
  return r;
}

}  // namespace gyropanel::instrument_models
