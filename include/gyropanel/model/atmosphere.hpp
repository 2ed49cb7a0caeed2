#pragma once
// International Standard Atmosphere (US Standard Atmosphere 1976 = ICAO ISA below 32 km),
// for geopotential altitude. Below sea level the tropospheric lapse rate is extended.
#include <array>
#include <cmath>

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

namespace isa {
// The layers below 47 km (geopotential), the first also covering -5000 .. 0 m, shared by the
// standard atmosphere and the atmosphere of the day (real_air_data.hpp).
inline constexpr double kMinAltitude_m = -5000.0;
inline constexpr double kMaxAltitude_m = 47000.0;
struct Layer {
  double base_m;
  double lapse_K_per_m;  // dT/dh
};
inline constexpr std::array<Layer, 4> kLayers{{
    {0.0, -0.0065},
    {11000.0, 0.0},
    {20000.0, 0.0010},
    {32000.0, 0.0028},
}};
// Hydrostatic pressure at h within a layer whose base has temperature tb and pressure pb,
// for the gas constant r (the standard's 287.053 rounded, or 287.05287).
inline double layer_pressure(const Layer& layer, double tb_K, double pb_Pa, double h_m, double r_JkgK) {
  const double dh = h_m - layer.base_m;
  if (layer.lapse_K_per_m == 0.0)  // isothermal: exponential decay
    return pb_Pa * std::exp(-kG0_mps2 * dh / (r_JkgK * tb_K));
  const double t = tb_K + layer.lapse_K_per_m * dh;  // power law
  return pb_Pa * std::pow(t / tb_K, -kG0_mps2 / (layer.lapse_K_per_m * r_JkgK));
}
}  // namespace isa

}  // namespace gyropanel
