// Integration of the maneuver table to the final position (the convergence study's hot loop).
#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/euler_closed_form.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/step_schemes.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {

std::optional<Integrator> parse_integrator(std::string_view name) {
  if (name == "euler") return Integrator::Euler;
  if (name == "rk4") return Integrator::Rk4;
  if (name == "exact") return Integrator::Exact;
  return std::nullopt;
}

const char* integrator_name(Integrator integrator) {
  switch (integrator) {
    case Integrator::Euler: return "euler";
    case Integrator::Rk4: return "rk4";
    case Integrator::Exact: return "exact";
  }
  return "euler";
}

namespace detail {
namespace {

constexpr int kBlock = 64;

// Euler over one segment with n steps. Heading is linear in the step index, so within a
// block of 64 steps cos/sin(h_b + j dh) = rotate(cos/sin h_b) by a per-maneuver table of
// cos/sin(j dh): one sincos per block instead of per step, and the inner loop is a plain
// vectorisable reduction. |dr| = dt * sqrt(v_hor^2 + v_vert^2) exactly, since cos^2+sin^2 = 1.
#ifndef GYROPANEL_NO_MULTIVERSION
__attribute__((target_clones("avx2", "default")))
#endif
void euler_segment(const Segment& s, int n, FinalPosition& out) {
  const double dt = s.duration_s / n;
  const double dv = (s.v_hor1_mps - s.v_hor0_mps) / n;
  const double dw = (s.v_vert1_mps - s.v_vert0_mps) / n;
  const double dh = (s.heading1_rad - s.heading0_rad) / n;
  const int table_size = std::min(kBlock, n);
  // The table by repeated rotation: one sincos per maneuver, not 64 (short maneuvers of a
  // sweep are dominated by it); 63 rotations cost about 1e-14 of accuracy.
  alignas(64) double cos_j[kBlock], sin_j[kBlock];
  const double cos_dh = std::cos(dh), sin_dh = std::sin(dh);
  cos_j[0] = 1.0;
  sin_j[0] = 0.0;
  for (int j = 1; j < table_size; ++j) {
    cos_j[j] = cos_j[j - 1] * cos_dh - sin_j[j - 1] * sin_dh;
    sin_j[j] = sin_j[j - 1] * cos_dh + cos_j[j - 1] * sin_dh;
  }
  double x = 0.0, y = 0.0, z = 0.0, path = 0.0;
  for (int k0 = 1; k0 <= n; k0 += kBlock) {
    const int count = std::min(kBlock, n - k0 + 1);
    const double base = s.heading0_rad + (s.heading1_rad - s.heading0_rad) * (double(k0) / n);
    const double cb = std::cos(base), sb = std::sin(base);
    double sum_c = 0.0, sum_s = 0.0, sum_w = 0.0, sum_speed = 0.0;
#pragma omp simd reduction(+ : sum_c, sum_s, sum_w, sum_speed)
    for (int j = 0; j < count; ++j) {
      const double k = double(k0 + j);
      const double v = s.v_hor0_mps + dv * k;
      const double w = s.v_vert0_mps + dw * k;
      sum_c += v * cos_j[j];
      sum_s += v * sin_j[j];
      sum_w += w;
      sum_speed += std::sqrt(v * v + w * w);
    }
    x += cb * sum_c - sb * sum_s;
    y += sb * sum_c + cb * sum_s;
    z += sum_w;
    path += sum_speed;
  }
  out.position.x += x * dt;
  out.position.y += y * dt;
  out.position.z += z * dt;
  out.path_length_m += path * dt;
}

// The wind carried over the flight, added to `out`: for each maneuver what the scheme's
// wind_step adds over its n steps, at the scheme's own heights (the wind does not change z).
// A uniform wind carries w T whatever the scheme in a maneuver that is never on the ground (too
// fast for it); the exact scheme takes a maneuver whole.
void add_wind_drift(const FlightPlan& plan, Integrator scheme, int n, FinalPosition& out) {
  const WindField wind(plan.settings.environment.wind, plan.settings.environment.field_elevation_m);
  if (wind.calm()) return;
  double z = 0.0;
  for (const Segment& s : segments_of(plan)) {
    WindDrift sum;
    const bool flying = s.v_hor0_mps >= kFlyingSpeedMps && s.v_hor1_mps >= kFlyingSpeedMps;  // never on the ground
    if (scheme == Integrator::Exact || (wind.uniform() && flying)) {
      const double a_vert_mps2 = (s.v_vert1_mps - s.v_vert0_mps) / s.duration_s;
      sum = flying ? wind.drift(z, s.v_vert0_mps, a_vert_mps2, s.duration_s)
                   : wind.drift_in_air(z, s.v_vert0_mps, a_vert_mps2, s.v_hor0_mps,
                                       (s.v_hor1_mps - s.v_hor0_mps) / s.duration_s, s.duration_s);
      z += integrate_exact(s).displacement_m.z;
    } else {
      const double dt = s.duration_s / n;
      for (int k = 1; k <= n; ++k) {
        const double dz =
            scheme == Integrator::Euler ? point_at(s, double(k) / n).v_vert_mps * dt : rk4_step(s, k, n).dz_m;
        const WindDrift d = wind_step(scheme, wind, s, z, dz, k, n);
        sum.north_m += d.north_m;
        sum.east_m += d.east_m;
        z += dz;
      }
    }
    out.position.x += sum.north_m;
    out.position.y += sum.east_m;
  }
}

}  // namespace
}  // namespace detail

FinalPosition integrate_final(const FlightPlan& plan, const SimOptions& options) {
  if (options.integrator != Integrator::Euler) return integrate_final_stepped(plan, options);
  FinalPosition out = euler_final_closed_form(plan, options.steps_per_maneuver);
  detail::add_wind_drift(plan, Integrator::Euler, std::max(1, options.steps_per_maneuver), out);
  return out;
}

FinalPosition integrate_final_stepped(const FlightPlan& plan, const SimOptions& options) {
  FinalPosition out;
  const int n = std::max(1, options.steps_per_maneuver);
  for (const Segment& s : segments_of(plan)) {
    switch (options.integrator) {
      case Integrator::Euler: detail::euler_segment(s, n, out); break;
      case Integrator::Exact: {
        const SegmentIntegral i = integrate_exact(s);
        out.position += i.displacement_m;
        out.path_length_m += i.path_m;
        break;
      }
      case Integrator::Rk4:
        for (int k = 1; k <= n; ++k) {
          const detail::StepIncrement d = detail::rk4_step(s, k, n);
          out.position.x += d.dx_m;
          out.position.y += d.dy_m;
          out.position.z += d.dz_m;
          out.path_length_m += d.dpath_m;
        }
        break;
    }
  }
  detail::add_wind_drift(plan, options.integrator, n, out);
  return out;
}

FinalPosition integrate_final_direct(const FlightPlan& plan, const SimOptions& options) {
  FinalPosition out;
  const int n = std::max(1, options.steps_per_maneuver);
  const WindField wind(plan.settings.environment.wind, plan.settings.environment.field_elevation_m);
  for (const Segment& s : segments_of(plan)) {
    for (int k = 1; k <= n; ++k) {
      const detail::StepIncrement d = detail::step(options.integrator, s, k, n);
      if (!wind.calm()) {
        const WindDrift w = detail::wind_step(options.integrator, wind, s, out.position.z, d.dz_m, k, n);
        out.position.x += w.north_m;
        out.position.y += w.east_m;
      }
      out.position.x += d.dx_m;
      out.position.y += d.dy_m;
      out.position.z += d.dz_m;
      out.path_length_m += d.dpath_m;
    }
  }
  return out;
}

ProfilePoint profile_at(const FlightPlan& plan, double t_s) {
  ProfilePoint p;
  const auto& rows = plan.maneuvers;
  if (rows.empty()) return p;
  const Maneuver* from = &rows.front();
  const Maneuver* to = &rows.front();
  double fraction = 0.0;
  double start_s = 0.0;
  if (t_s > 0.0) {
    int n = 1;
    const int last = plan.maneuver_count();
    // Half-open [start, end): at the instant one maneuver ends the next is in progress
    // (its rates, its number), so a jump to maneuver n shows maneuver n.
    while (n < last && t_s >= start_s + rows[std::size_t(n)].duration_s) {
      start_s += rows[std::size_t(n)].duration_s;
      ++n;
    }
    if (last >= 1) {
      from = &rows[std::size_t(n - 1)];
      to = &rows[std::size_t(n)];
      fraction = std::clamp((t_s - start_s) / to->duration_s, 0.0, 1.0);
      p.maneuver = n;
    }
  }
  auto lerp = [fraction](double a, double b) { return a + (b - a) * fraction; };
  p.v_hor_mps = lerp(from->v_hor_mps, to->v_hor_mps);
  p.v_vert_mps = lerp(from->v_vert_mps, to->v_vert_mps);
  p.heading_deg = lerp(from->heading_deg, to->heading_deg);
  if (from->roll_deg && to->roll_deg) p.roll_deg = lerp(*from->roll_deg, *to->roll_deg);
  if (from->pitch_deg && to->pitch_deg) p.pitch_deg = lerp(*from->pitch_deg, *to->pitch_deg);
  if (p.maneuver > 0) {
    const double T = to->duration_s;
    p.heading_rate_dps = (to->heading_deg - from->heading_deg) / T;
    p.a_hor_mps2 = (to->v_hor_mps - from->v_hor_mps) / T;
    p.a_vert_mps2 = (to->v_vert_mps - from->v_vert_mps) / T;
  }
  return p;
}

}  // namespace gyropanel
