#pragma once
// Air data for the `real` instrument mode: the atmosphere of the day (ISA temperature plus a
// constant deviation, pressure integrated hydrostatically from the QNH at sea level) and the
// relations a perfect pitot-static system obeys (impact pressure, calibrated airspeed,
// pressure altitude against a Kollsman setting, ram rise of an OAT probe).
//
// Sources: US Standard Atmosphere 1976 (= ICAO ISA below 32 km) for the layers and
// constants; the compressible (St Venant) pitot formula and the CAS relation as used by
// FlightGear (airspeed_indicator.cxx, "CAS as IAS") and JSBSim (FGAtmosphere); the altimeter
// relation of FlightGear's Environment/atmosphere.cxx (`a_vs_p`). g0, gamma, T0 and p0 are
// those of atmosphere.hpp (isa::); the gas constant is the 1976 standard's unrounded
// R*/M0 = 8314.32 / 28.9644 = 287.05287 J/(kg K), as the guide gives it (atmosphere.hpp
// rounds it to 287.053; the difference, 4.5e-7, moves nothing a dial can show).
#include <array>

#include "gyropanel/model/atmosphere.hpp"

namespace gyropanel::air {

inline constexpr double kR_JkgK = 287.05287;                        // US Std Atm 1976, R*/M0
inline constexpr double kEarthRadiusForGeopotential_m = 6356766.0;  // US Std Atm 1976, r0
inline constexpr double kLapseTroposphere_Kpm = 0.0065;             // -dT/dH below 11 km
// n = R L / g0 of the standard atmosphere's troposphere (0.190263).
inline constexpr double kAltimeterExponent = kR_JkgK * kLapseTroposphere_Kpm / isa::kG0_mps2;
inline constexpr double kStandardQnh_hPa = 1013.25;

// Geopotential height H = r z / (r + z) of a geometric height z (both above mean sea level).
double geopotential_m(double geometric_m);

// The atmosphere of the day. Temperature T(H) = T_ISA(H) + deviation in every layer;
// pressure from dp/dH = -p g0 / (R T(H)) with p(0) = QNH. Integrating through a layer whose
// temperature is T_b + dev + L (H - H_b) gives exactly
//   p = p_b ((T_b + dev + L (H - H_b)) / (T_b + dev))^(-g0 / (R L))   (L != 0)
//   p = p_b exp(-g0 (H - H_b) / (R (T_b + dev)))                       (L  = 0)
// i.e. the ISA's closed forms with every temperature shifted by the deviation (a constant
// deviation leaves the lapse rates unchanged, so the power laws keep their exponents and only
// their base temperatures move). The layer bases' pressures are chained from the QNH once.
// QNH is taken as the pressure at mean sea level of this atmosphere, as the issue asks.
// Heights are clamped to [-5000, 47000] m geopotential, like isa_at.
class DayAtmosphere {
 public:
  explicit DayAtmosphere(double qnh_hpa = kStandardQnh_hPa, double isa_dev_c = 0.0);

  double qnh_hpa() const { return qnh_hpa_; }
  double isa_dev_c() const { return isa_dev_c_; }

  IsaState at_geopotential(double geopotential_m) const;
  // z above mean sea level, geometric (metres): converted to geopotential first.
  IsaState at_geometric(double geometric_msl_m) const;

 private:
  static constexpr int kLayers = 4;
  double qnh_hpa_;
  double isa_dev_c_;
  std::array<double, kLayers> base_temperature_k_{};  // ISA base temperature + deviation
  std::array<double, kLayers> base_pressure_pa_{};
};

// Pressure altitude (geopotential metres) of a static pressure in the ISA: the inverse of the
// standard atmosphere's pressure-height relation, through all its layers.
double standard_pressure_altitude_m(double static_pa);

// What a perfect pressure altimeter set to `kollsman_hpa` shows (geopotential metres):
// H_p(p) - H_p(K). In the troposphere this is FlightGear's (T0/L)((K/p0)^n - (p/p0)^n).
double altimeter_indicated_m(double static_pa, double kollsman_hpa);

// Impact pressure qc = p ((1 + 0.2 M^2)^3.5 - 1) below Mach 1 (isentropic); Rayleigh's pitot
// formula above. M = TAS / sqrt(gamma R T).
double impact_pressure_pa(double tas_mps, double static_pa, double static_temperature_k);

// Calibrated airspeed from an impact pressure: CAS = a0 sqrt(5 ((qc/p0 + 1)^(2/7) - 1)) while
// CAS < a0 (Rayleigh, solved by fixed-point iteration, above). 0 for qc <= 0.
double cas_from_impact_pressure_mps(double qc_pa);

// Total (probe) temperature: SAT (1 + 0.2 r M^2), r the probe's recovery factor.
double ram_temperature_k(double static_temperature_k, double mach, double recovery_factor);

// a0 = sqrt(gamma R T0), the speed of sound of the ISA at sea level (340.294 m/s).
double sea_level_speed_of_sound_mps();

}  // namespace gyropanel::air
