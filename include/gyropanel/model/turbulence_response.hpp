#pragma once
// How the aircraft answers the turbulence's gusts (turbulence.hpp), as the real instruments feel
// it: stated first-order responses, run once over the whole flight at the gusts' steps, so the
// response at a time is the same bits however the flight is reached (seek, checkpoints, trace
// interval). The table's kinematic path is kept on average: every response is a lag of a
// zero-mean gust, so none drifts away from the table. docs/instruments.md gives the reasoning.
//
// With a = exp(-T / tau) for the step T (the lags exact for an input held over the step),
// x_0 = 0 and, for k >= 1,
//   height (m, up):  h_k = a_h h_{k-1} + (1 - a_h) (-tau_h w_k)   tau_h = 2 s
//     (dh/dt = -w - h / tau_h: carried by the vertical gust, restored with tau_h)
//   bank (deg):      b_k = a_r b_{k-1} + (1 - a_r) K_bank v_k      tau_r = 1 s, K_bank = 1 deg per m/s
//   pitch (deg):     p_k = a_r p_{k-1} + (1 - a_r) K_pitch w_k     K_pitch = 0.5 deg per m/s
//   roll rate (deg/s): (b_k - b_{k-1}) / T.
// The airspeed is the true airspeed plus the longitudinal gust u (the pitot sees it directly).
// On the ground (the flight's height above the field below kGustGroundHeightM, at any speed, or
// on_ground by the wind's rule, wind.hpp: slow within 15 m of the field or level higher) the
// wheels hold the aircraft: height, bank and pitch responses are 0 there (the pitot still feels
// u). The live point-mass flight (live_instruments.cpp) holds it below kGustGroundHeightM.
#include <vector>

#include "gyropanel/model/turbulence.hpp"

namespace gyropanel {

inline constexpr double kGustHeightTauS = 2.0;
inline constexpr double kGustAttitudeTauS = 1.0;
inline constexpr double kGustBankDegPerMps = 1.0;
inline constexpr double kGustPitchDegPerMps = 0.5;
inline constexpr double kGustGroundHeightM = 0.5;

class Trajectory;

struct GustResponse {
  double u_mps = 0.0;  // the longitudinal gust (added to the airspeed)
  double height_m = 0.0;
  double bank_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_rate_dps = 0.0;
  bool operator==(const GustResponse&) const = default;
};

// One step of those responses: step k's from the one before it and the gust of step k (at k = 0
// only u), held at 0 (but for u) when on_ground. GustResponseSeries runs it over a table's
// flight; the fly mode's instruments run it as the aircraft is flown.
GustResponse gust_response_step(const GustResponse& previous, const Gust& g, long long k, double step_s,
                                bool on_ground);

class GustResponseSeries {
 public:
  GustResponseSeries() = default;  // calm: every response 0
  explicit GustResponseSeries(const GustSeries& gusts);
  // As above, held at 0 (but for u) while `trajectory` is on the ground.
  GustResponseSeries(const GustSeries& gusts, const Trajectory& trajectory);
  bool calm() const { return steps_.empty(); }
  // The response of the last step at or before t (clamped to the flight), as GustSeries::at.
  GustResponse at(double t_s) const;
  const std::vector<GustResponse>& steps() const { return steps_; }

 private:
  GustResponseSeries(const GustSeries& gusts, const Trajectory* trajectory);
  std::vector<GustResponse> steps_;
  double step_s_ = 0.05;
};

}  // namespace gyropanel
