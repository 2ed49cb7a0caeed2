// The atmosphere of the day and the pitot-static relations (see real_air_data.hpp).
#include "gyropanel/model/real_air_data.hpp"

#include <algorithm>
#include <cmath>

namespace gyropanel::air {
namespace {

constexpr double kMinH_m = isa::kMinAltitude_m;
constexpr double kMaxH_m = isa::kMaxAltitude_m;
using isa::Layer;
constexpr const auto& kIsaLayers = isa::kLayers;

// The standard's layer law with the unrounded gas constant.
double layer_pressure(const Layer& layer, double tb_K, double pb_Pa, double h_m) {
  return isa::layer_pressure(layer, tb_K, pb_Pa, h_m, kR_JkgK);
}

std::size_t layer_index(double h_m) {
  std::size_t i = kIsaLayers.size() - 1;
  while (i > 0 && h_m < kIsaLayers[i].base_m) --i;
  return i;
}

// The standard day, for the altimeter's inverse relation.
const DayAtmosphere& standard_day() {
  static const DayAtmosphere day(kStandardQnh_hPa, 0.0);
  return day;
}

}  // namespace

double geopotential_m(double geometric_m) {
  return kEarthRadiusForGeopotential_m * geometric_m / (kEarthRadiusForGeopotential_m + geometric_m);
}

double sea_level_speed_of_sound_mps() {
  static const double a0 = std::sqrt(isa::kGamma * kR_JkgK * isa::kT0_K);
  return a0;
}

DayAtmosphere::DayAtmosphere(double qnh_hpa, double isa_dev_c) : qnh_hpa_(qnh_hpa), isa_dev_c_(isa_dev_c) {
  double t_isa = isa::kT0_K;
  base_temperature_k_[0] = t_isa + isa_dev_c;
  base_pressure_pa_[0] = qnh_hpa * 100.0;
  for (std::size_t i = 1; i < kIsaLayers.size(); ++i) {
    const Layer& below = kIsaLayers[i - 1];
    const double top = kIsaLayers[i].base_m;
    base_pressure_pa_[i] = layer_pressure(below, base_temperature_k_[i - 1], base_pressure_pa_[i - 1], top);
    t_isa += below.lapse_K_per_m * (top - below.base_m);
    base_temperature_k_[i] = t_isa + isa_dev_c;
  }
}

IsaState DayAtmosphere::at_geopotential(double h_m) const {
  const double h = std::isnan(h_m) ? 0.0 : std::clamp(h_m, kMinH_m, kMaxH_m);
  const std::size_t i = layer_index(h);
  const Layer& layer = kIsaLayers[i];
  IsaState s;
  s.temperature_k = base_temperature_k_[i] + layer.lapse_K_per_m * (h - layer.base_m);
  s.pressure_pa = layer_pressure(layer, base_temperature_k_[i], base_pressure_pa_[i], h);
  s.density_kgm3 = s.pressure_pa / (kR_JkgK * s.temperature_k);
  s.speed_of_sound_mps = std::sqrt(isa::kGamma * kR_JkgK * s.temperature_k);
  return s;
}

IsaState DayAtmosphere::at_geometric(double geometric_msl_m) const {
  return at_geopotential(geopotential_m(geometric_msl_m));
}

double standard_pressure_altitude_m(double static_pa) {
  if (!(static_pa > 0.0)) return kMaxH_m;
  struct Base {
    double temperature_k, pressure_pa;
  };
  // The standard day's layer bases, once.
  static const std::array<Base, kIsaLayers.size()> bases = [] {
    std::array<Base, kIsaLayers.size()> b{};
    for (std::size_t i = 0; i < kIsaLayers.size(); ++i) {
      const IsaState s = standard_day().at_geopotential(kIsaLayers[i].base_m);
      b[i] = {s.temperature_k, s.pressure_pa};
    }
    return b;
  }();
  // Pressure falls with height: layer i holds the pressures in (p_{i+1}, p_i].
  std::size_t i = 0;
  while (i + 1 < kIsaLayers.size() && static_pa <= bases[i + 1].pressure_pa) ++i;
  const Layer& layer = kIsaLayers[i];
  const double tb = bases[i].temperature_k, pb = bases[i].pressure_pa;
  if (layer.lapse_K_per_m == 0.0) return layer.base_m + kR_JkgK * tb / isa::kG0_mps2 * std::log(pb / static_pa);
  const double t = tb * std::pow(static_pa / pb, -layer.lapse_K_per_m * kR_JkgK / isa::kG0_mps2);
  return layer.base_m + (t - tb) / layer.lapse_K_per_m;
}

double altimeter_indicated_m(double static_pa, double kollsman_hpa) {
  return standard_pressure_altitude_m(static_pa) - standard_pressure_altitude_m(kollsman_hpa * 100.0);
}

double impact_pressure_pa(double tas_mps, double static_pa, double static_temperature_k) {
  if (!(tas_mps > 0.0) || !(static_pa > 0.0) || !(static_temperature_k > 0.0)) return 0.0;
  const double m = tas_mps / std::sqrt(isa::kGamma * kR_JkgK * static_temperature_k);
  if (m < 1.0) return static_pa * (std::pow(1.0 + 0.2 * m * m, 3.5) - 1.0);
  // Rayleigh pitot formula (normal shock ahead of the probe), gamma = 1.4.
  const double m2 = m * m;
  return static_pa * (166.92158 * std::pow(m, 7.0) / std::pow(7.0 * m2 - 1.0, 2.5) - 1.0);
}

double cas_from_impact_pressure_mps(double qc_pa) {
  if (!(qc_pa > 0.0)) return 0.0;
  const double a0 = sea_level_speed_of_sound_mps();
  const double ratio = qc_pa / isa::kP0_Pa + 1.0;
  // Subsonic relation; valid while it gives CAS < a0 (ratio < 1.8929).
  const double sub = a0 * std::sqrt(5.0 * (std::pow(ratio, 1.0 / 3.5) - 1.0));
  if (sub < a0) return sub;
  // Rayleigh: ratio = 166.92158 M^7 / (7 M^2 - 1)^2.5 with M = CAS / a0; the usual iteration
  // M = 0.881285 sqrt(ratio (1 - 1/(7 M^2))^2.5), a fixed number of times.
  double m = sub / a0;
  for (int k = 0; k < 30; ++k) m = 0.88128485 * std::sqrt(ratio * std::pow(1.0 - 1.0 / (7.0 * m * m), 2.5));
  return m * a0;
}

double ram_temperature_k(double static_temperature_k, double mach, double recovery_factor) {
  return static_temperature_k * (1.0 + 0.2 * recovery_factor * mach * mach);
}

}  // namespace gyropanel::air
