#pragma once
// The vacuum heading indicator (directional gyro): indicated = magnetic heading + error. The
// error drifts at -15.04 deg/h x sin(latitude) (the Earth's rate as an uncorrected gyro sees
// it: in the northern hemisphere the reading decreases) plus the mechanical drift; a spun-down
// gyro wanders and, below hi_stick_spin, is dragged round with the case.
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

inline constexpr double kEarthRate_dph = 15.041067;  // 360 deg per sidereal day (23.934 h)

struct HeadingGyroState {
  double spin = 1.0;
  double err_deg = 0.0;
};

struct HeadingGyroInputs {
  double suction = 1.0;  // vacuum.hpp
  double latitude_deg = 0.0;
  double turn_rate_dps = 0.0;
  double dt_s = 0.0;
};

// The pilot turns the knob until the card shows indicated_deg.
void heading_gyro_set(HeadingGyroState& s, double indicated_deg, double magnetic_heading_deg);
void heading_gyro_step(HeadingGyroState& s, const RealInstrumentParams& p, const HeadingGyroInputs& in);
double heading_gyro_read_deg(const HeadingGyroState& s, double magnetic_heading_deg);  // [0, 360)

}  // namespace gyropanel::instrument_models
