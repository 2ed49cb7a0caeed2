// US Standard Atmosphere 1976 up to 47 km (geopotential altitude): piecewise-linear
// temperature, pressure from the hydrostatic equation integrated layer by layer.
#include "gyropanel/model/atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace gyropanel {
namespace {

using isa::kLayers;
using isa::kMaxAltitude_m;
using isa::kMinAltitude_m;
using isa::Layer;

double layer_pressure(const Layer& layer, double tb_K, double pb_Pa, double h_m) {
  return isa::layer_pressure(layer, tb_K, pb_Pa, h_m, isa::kR_JkgK);
}

struct LayerBase {
  double temperature_K;
  double pressure_Pa;
};

// Base temperature and pressure of every layer, chained up from sea level once.
const std::array<LayerBase, kLayers.size()>& layer_bases() {
  static const auto bases = [] {
    std::array<LayerBase, kLayers.size()> b{};
    b[0] = {isa::kT0_K, isa::kP0_Pa};
    for (std::size_t i = 1; i < kLayers.size(); ++i) {
      const Layer& below = kLayers[i - 1];
      const double top_m = kLayers[i].base_m;
      b[i].temperature_K = b[i - 1].temperature_K + below.lapse_K_per_m * (top_m - below.base_m);
      b[i].pressure_Pa = layer_pressure(below, b[i - 1].temperature_K, b[i - 1].pressure_Pa, top_m);
    }
    return b;
  }();
  return bases;
}

}  // namespace

IsaState isa_at(double altitude_m) {
  // NaN goes to sea level rather than poisoning every dial.
  const double h = std::isnan(altitude_m) ? 0.0 : std::clamp(altitude_m, kMinAltitude_m, kMaxAltitude_m);
  std::size_t i = kLayers.size() - 1;
  while (i > 0 && h < kLayers[i].base_m) --i;
  const Layer& layer = kLayers[i];
  const LayerBase& base = layer_bases()[i];

  IsaState s;
  s.temperature_k = base.temperature_K + layer.lapse_K_per_m * (h - layer.base_m);
  s.pressure_pa = layer_pressure(layer, base.temperature_K, base.pressure_Pa, h);
  s.density_kgm3 = s.pressure_pa / (isa::kR_JkgK * s.temperature_k);
  s.speed_of_sound_mps = std::sqrt(isa::kGamma * isa::kR_JkgK * s.temperature_k);
  return s;
}

}  // namespace gyropanel
