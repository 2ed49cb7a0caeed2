#pragma once
// International Standard Atmosphere (US Standard Atmosphere 1976 = ICAO ISA below 32 km),
// for geopotential altitude. Below sea level the tropospheric lapse rate is extended.

namespace gyropanel {

struct IsaState {
  double temperature_k = 0.0;
  double pressure_pa = 0.0;
  double density_kgm3 = 0.0;
  double speed_of_sound_mps = 0.0;
};

namespace isa {
inline constexpr double kT0_K = 288.15;
inline constexpr double kP0_Pa = 101325.0;
inline constexpr double kRho0_kgm3 = 1.225;
inline constexpr double kR_JkgK = 287.053;
inline constexpr double kGamma = 1.4;
inline constexpr double kG0_mps2 = 9.80665;
}  // namespace isa

// Valid for altitude_m in [-5000, 47000]; clamped outside it.
IsaState isa_at(double altitude_m);

}  // namespace gyropanel
