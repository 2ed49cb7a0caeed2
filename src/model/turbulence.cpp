// Dryden turbulence (MIL-F-8785C) as first-order discrete filters (turbulence.hpp).
#include "gyropanel/model/turbulence.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

// MIL-F-8785C Figure 7, sigma in ft/s by altitude (ft), for probabilities of exceedance
// 1e-2 (light), 1e-3 (moderate), 1e-5 (severe).
constexpr double kTableAltitudeFt[6] = {500, 1750, 3750, 7500, 15000, 25000};
constexpr double kTableSigmaFps[3][6] = {
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0},
};
constexpr double kWind20ftKt[3] = {15.0, 30.0, 45.0};
constexpr double kHighScaleLengthFt = 1750.0;
constexpr double kLowBelowFt = 1000.0, kHighAboveFt = 2000.0, kLeastHeightFt = 10.0;

double high_sigma_fps(int level, double h_ft) {
  const double* s = kTableSigmaFps[level];
  if (h_ft <= kTableAltitudeFt[0]) return s[0];
  for (int i = 1; i < 6; ++i)
    if (h_ft <= kTableAltitudeFt[i]) {
      const double f = (h_ft - kTableAltitudeFt[i - 1]) / (kTableAltitudeFt[i] - kTableAltitudeFt[i - 1]);
      return s[i - 1] + (s[i] - s[i - 1]) * f;
    }
  return s[5];
}

struct FeetParams {
  double su, sv, sw, lu, lv, lw;
};

FeetParams low_params(int level, double h_ft) {
  const double k = 0.177 + 0.000823 * h_ft;
  const double sw = 0.1 * units::m_to_ft(units::kt_to_mps(kWind20ftKt[level]));
  const double su = sw / std::pow(k, 0.4);
  const double lu = h_ft / std::pow(k, 1.2);
  return {su, su, sw, lu, lu, h_ft};
}

FeetParams high_params(int level, double h_ft) {
  const double s = high_sigma_fps(level, h_ft);
  return {s, s, s, kHighScaleLengthFt, kHighScaleLengthFt, kHighScaleLengthFt};
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double unit_open(std::uint64_t bits) { return (double(bits >> 11) + 0.5) * 0x1.0p-53; }  // (0, 1)

}  // namespace

std::optional<TurbulenceLevel> parse_turbulence_level(std::string_view name) {
  for (TurbulenceLevel l :
       {TurbulenceLevel::None, TurbulenceLevel::Light, TurbulenceLevel::Moderate, TurbulenceLevel::Severe})
    if (name == turbulence_level_name(l)) return l;
  if (name.empty()) return TurbulenceLevel::None;
  return std::nullopt;
}

const char* turbulence_level_name(TurbulenceLevel level) {
  switch (level) {
    case TurbulenceLevel::None: return "none";
    case TurbulenceLevel::Light: return "light";
    case TurbulenceLevel::Moderate: return "moderate";
    case TurbulenceLevel::Severe: return "severe";
  }
  return "none";
}

DrydenParams dryden_params(TurbulenceLevel level, double height_agl_m) {
  if (level == TurbulenceLevel::None) return {};
  const int l = int(level) - 1;
  const double h_ft = std::max(kLeastHeightFt, units::m_to_ft(height_agl_m));
  FeetParams p;
  if (h_ft <= kLowBelowFt) {
    p = low_params(l, h_ft);
  } else if (h_ft >= kHighAboveFt) {
    p = high_params(l, h_ft);
  } else {  // linear between the low form at 1000 ft and the high one at 2000 ft
    const FeetParams a = low_params(l, kLowBelowFt), b = high_params(l, kHighAboveFt);
    const double f = (h_ft - kLowBelowFt) / (kHighAboveFt - kLowBelowFt);
    const auto mix = [f](double x, double y) { return x + (y - x) * f; };
    p = {mix(a.su, b.su), mix(a.sv, b.sv), mix(a.sw, b.sw), mix(a.lu, b.lu), mix(a.lv, b.lv), mix(a.lw, b.lw)};
  }
  using units::ft_to_m;
  return {ft_to_m(p.su), ft_to_m(p.sv), ft_to_m(p.sw), ft_to_m(p.lu), ft_to_m(p.lv), ft_to_m(p.lw)};
}

double counter_normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t key = splitmix64(splitmix64(seed) ^ (stream * 0xd1b54a32d192ed03ULL)) ^ index * 2;
  const double u1 = unit_open(splitmix64(key)), u2 = unit_open(splitmix64(key + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * units::kPi * u2);
}

Gust gust_step(const Gust& previous, TurbulenceLevel level, std::uint64_t seed, double step_s, long long k,
               double height_agl_m, double tas_mps) {
  const DrydenParams p = dryden_params(level, height_agl_m);
  const double v_mps = std::max(1.0, tas_mps);
  const auto filter = [&](double before, double sigma, double tau_s, int axis) {
    const double nu = counter_normal(seed, std::uint64_t(axis), std::uint64_t(k));
    if (k == 0) return sigma * nu;
    const double a = std::exp(-step_s / tau_s);
    return a * before + sigma * std::sqrt(1.0 - a * a) * nu;
  };
  Gust g;
  g.u_mps = filter(previous.u_mps, p.sigma_u_mps, p.length_u_m / v_mps, 0);
  g.v_mps = filter(previous.v_mps, p.sigma_v_mps, p.length_v_m / (2.0 * v_mps), 1);
  g.w_mps = filter(previous.w_mps, p.sigma_w_mps, p.length_w_m / (2.0 * v_mps), 2);
  return g;
}

GustSeries::GustSeries(const Trajectory& trajectory, TurbulenceLevel level, std::uint64_t seed, double step_s)
    : step_s_(step_s) {
  if (level == TurbulenceLevel::None || !(step_s > 0.0)) return;
  const long long steps = (long long)std::floor(trajectory.duration_s() / step_s + 1e-9) + 1;
  gusts_.reserve(std::size_t(steps));
  Gust g;
  for (long long k = 0; k < steps; ++k) {
    const FlightState s = trajectory.state_at(double(k) * step_s);
    g = gust_step(g, level, seed, step_s, k, s.position.z, s.tas_mps);
    gusts_.push_back(g);
  }
}

Gust GustSeries::at(double t_s) const {
  if (gusts_.empty()) return {};
  const double k = std::floor(std::max(0.0, t_s) / step_s_ + 1e-9);
  return gusts_[std::size_t(std::min(k, double(gusts_.size() - 1)))];
}

}  // namespace gyropanel
