#pragma once
// Turbulence: gusts from the Dryden spectra of MIL-F-8785C (as JSBSim's `Milspec` model), the
// `#! turbulence = light|moderate|severe` and `#! turbulence_seed = N` settings. The gusts are
// first-order discrete filters stepped at the instruments' fixed step from a counter-based
// generator (the noise of step k is a function of the seed, the axis and k alone), run once
// over the whole flight: the gust at a time is the same bits however the flight is reached.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace gyropanel {

class Trajectory;

enum class TurbulenceLevel { None, Light, Moderate, Severe };
// "none", "light", "moderate", "severe" (the setting's words; "" reads as none).
std::optional<TurbulenceLevel> parse_turbulence_level(std::string_view name);
const char* turbulence_level_name(TurbulenceLevel level);

// The Dryden parameters at a height above the ground (MIL-F-8785C): above 2000 ft, L = 1750 ft
// for every axis and sigma from the spec's Figure 7 by altitude (linear between its points);
// below 1000 ft, L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2, sigma_w = 0.1 W20 and
// sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4 (W20 = 15, 30, 45 kt); linear between
// the two from 1000 to 2000 ft. h is taken as at least 10 ft.
struct DrydenParams {
  double sigma_u_mps = 0.0, sigma_v_mps = 0.0, sigma_w_mps = 0.0;
  double length_u_m = 0.0, length_v_m = 0.0, length_w_m = 0.0;
};
DrydenParams dryden_params(TurbulenceLevel level, double height_agl_m);

// Gusts along the flight path's axes: u along it (+ adds to the airspeed), v to the right,
// w down (the spec's signs); the trace's gust_u_mps, gust_v_mps, gust_w_mps.
struct Gust {
  double u_mps = 0.0, v_mps = 0.0, w_mps = 0.0;
  bool operator==(const Gust&) const = default;
};

// A standard normal number that depends on (seed, stream, index) alone: splitmix64 of the
// three, two uniforms, Box-Muller.
double counter_normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

// One step of those filters: the gust of step k from the one before it (not used at k = 0), at
// the aircraft's height above the field and true airspeed at step k. GustSeries runs it over a
// table's flight; the fly mode's instruments run it as the aircraft is flown.
Gust gust_step(const Gust& previous, TurbulenceLevel level, std::uint64_t seed, double step_s, long long k,
               double height_agl_m, double tas_mps);

// The gusts of one flight at every instrument step k (t = k step_s):
//   g_k = a_k g_{k-1} + sigma_k sqrt(1 - a_k^2) nu_k,  a_k = exp(-step / tau_k),
// tau = L_u / V for u and L / (2 V) for v and w (the Dryden forms' first-order filters; the
// exponential makes the variance sigma^2 at any step), V the true airspeed (at least 1 m/s),
// sigma and L at the aircraft's height above the field. g_0 = sigma_0 nu_0.
class GustSeries {
 public:
  GustSeries() = default;  // calm: every gust 0
  GustSeries(const Trajectory& trajectory, TurbulenceLevel level, std::uint64_t seed, double step_s);
  bool calm() const { return gusts_.empty(); }
  // The gust of the last step at or before t (clamped to the flight).
  Gust at(double t_s) const;
  const std::vector<Gust>& steps() const { return gusts_; }
  double step_s() const { return step_s_; }

 private:
  std::vector<Gust> gusts_;
  double step_s_ = 0.05;
};

}  // namespace gyropanel
