// The sampled flight and the derived state at any instant.
#include "gyropanel/model/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/angles.hpp"
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/step_schemes.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

// Fuel model (the seed's section 6(e)): burn grows with the square of true airspeed, so the
// fuel used over a step is idle * dt + (cruise - idle) / V_cruise^2 * integral(TAS^2 dt).
double fuel_used_kg(const AircraftProfile& p, double dt_s, double tas_squared_dt) {
  const double v_cruise_mps = units::kmh_to_mps(p.cruise_speed_kmh);
  const double idle_kgps = p.burn_idle_kg_per_h / units::kSecondsPerHour;
  const double extra_kgps = (p.burn_cruise_kg_per_h - p.burn_idle_kg_per_h) / units::kSecondsPerHour;
  return idle_kgps * dt_s + extra_kgps * tas_squared_dt / (v_cruise_mps * v_cruise_mps);
}

// Grid step k (1..n) of a maneuver starting at start_s: the stored trajectory, the summary and
// the replay of a thinned grid all advance through this one function, so they agree bit for bit.
void advance(Sample& cur, const Segment& seg, double start_s, int k, int n, Integrator integrator,
             const AircraftProfile& profile, const WindField& wind) {
  const detail::StepIncrement d = detail::step(integrator, seg, k, n);
  if (!wind.calm()) {  // the ground path: the air's plus the wind carried along it
    const WindDrift w = detail::wind_step(integrator, wind, seg, cur.position.z, d.dz_m, k, n);
    cur.position.x += w.north_m;
    cur.position.y += w.east_m;
  }
  cur.position.x += d.dx_m;
  cur.position.y += d.dy_m;
  cur.position.z += d.dz_m;
  cur.path_length_m += d.dpath_m;
  cur.fuel_used_kg += fuel_used_kg(profile, seg.duration_s / n, d.tas_squared_dt);
  cur.t_s = start_s + seg.duration_s * (double(k) / n);  // no drift from summing dt
}

// Walks the step grid once, handing every sample to on_sample; the stored trajectory and the
// sample-free summary share this loop so they cannot disagree.
template <typename OnSample>
FlightSummary walk(const FlightPlan& plan, const AircraftProfile& profile, const SimOptions& options,
                   std::vector<double>& maneuver_start_s, OnSample&& on_sample) {
  FlightSummary summary;
  const int n = std::max(1, options.steps_per_maneuver);
  const int maneuvers = plan.maneuver_count();
  maneuver_start_s.assign(std::size_t(maneuvers) + 2, 0.0);
  const WindField wind(plan.settings.environment.wind, plan.settings.environment.field_elevation_m);
  Sample cur{};
  on_sample(cur, 0, 0);
  for (int m = 1; m <= maneuvers; ++m) {
    const Segment seg = segment_of(plan, m);
    const double start_s = maneuver_start_s[std::size_t(m)];
    for (int k = 1; k <= n; ++k) {
      advance(cur, seg, start_s, k, n, options.integrator, profile, wind);
      on_sample(cur, m, k);
      summary.extents.widen_to(cur.position);
    }
    maneuver_start_s[std::size_t(m) + 1] = start_s + seg.duration_s;
  }
  summary.accelerations = maneuver_accelerations(plan);
  summary.final_position = cur.position;
  summary.path_length_m = cur.path_length_m;
  summary.duration_s = maneuver_start_s.back();
  summary.steps = (long long)maneuvers * n;
  summary.integrator = options.integrator;
  summary.fuel_used_kg = cur.fuel_used_kg;
  return summary;
}

// The wind at the aircraft and the ground's velocity: the air's plus the wind, or on the ground
// (on_ground) the wheels' along the heading, the wind blowing past.
void set_ground_velocity(FlightState& s, const WindVector& wind) {
  const double h = units::deg_to_rad(s.heading_deg);
  const bool carried = !on_ground(s.position.z, s.v_hor_mps, s.v_vert_mps);
  s.wind = wind;
  s.ground_north_mps = s.v_hor_mps * std::cos(h) + (carried ? wind.north_mps : 0.0);
  s.ground_east_mps = s.v_hor_mps * std::sin(h) + (carried ? wind.east_mps : 0.0);
}

}  // namespace

std::vector<ManeuverAcceleration> maneuver_accelerations(const FlightPlan& plan) {
  std::vector<ManeuverAcceleration> out;
  auto vx = [](const Maneuver& r) { return r.v_hor_mps * std::cos(units::deg_to_rad(r.heading_deg)); };
  auto vy = [](const Maneuver& r) { return r.v_hor_mps * std::sin(units::deg_to_rad(r.heading_deg)); };
  for (int m = 1; m <= plan.maneuver_count(); ++m) {
    const Maneuver& a = plan.maneuvers[std::size_t(m - 1)];
    const Maneuver& b = plan.maneuvers[std::size_t(m)];
    out.push_back(ManeuverAcceleration{(vx(b) - vx(a)) / b.duration_s, (vy(b) - vy(a)) / b.duration_s,
                                       (b.v_vert_mps - a.v_vert_mps) / b.duration_s});
  }
  return out;
}

double FlightState::track_deg() const {
  if (ground_north_mps == 0.0 && ground_east_mps == 0.0) return wrap_360(heading_deg);
  return wrap_360(units::rad_to_deg(std::atan2(ground_east_mps, ground_north_mps)));
}

FlightSummary summarize_flight(const FlightPlan& plan, const AircraftProfile& profile, const SimOptions& options) {
  // Euler's closed form is the air path's; in wind the steps are walked.
  if (options.integrator == Integrator::Euler && plan.settings.environment.wind.empty())
    if (std::optional<FlightSummary> s = summarize_euler_closed_form(plan, profile, options.steps_per_maneuver))
      return *s;
  return summarize_flight_stepped(plan, profile, options);
}

FlightSummary summarize_flight_stepped(const FlightPlan& plan, const AircraftProfile& profile,
                                       const SimOptions& options) {
  std::vector<double> starts;
  return walk(plan, profile, options, starts, [](const Sample&, int, int) {});
}

Trajectory::Trajectory(FlightPlan plan, AircraftProfile profile, SimOptions options, long long kept_sample_budget)
    : plan_(std::move(plan)),
      profile_(std::move(profile)),
      options_(options),
      wind_(plan_.settings.environment.wind, plan_.settings.environment.field_elevation_m) {
  options_.steps_per_maneuver = std::max(1, options_.steps_per_maneuver);
  const long long n = options_.steps_per_maneuver, maneuvers = std::max(0, plan_.maneuver_count());
  const long long budget = std::max(1LL, kept_sample_budget);
  stride_ = int(std::min(n, std::max(1LL, (maneuvers * n + budget - 1) / budget)));
  const long long kept_per_maneuver = (n - 1) / stride_ + 1;  // k = s, 2s, ... below n, and n
  samples_.reserve(std::size_t(maneuvers * kept_per_maneuver + 1));
  first_sample_.assign(std::size_t(maneuvers) + 2, 0);
  summary_ = walk(plan_, profile_, options_, maneuver_start_s_, [&](const Sample& s, int m, int k) {
    if (k == 0 && m == 0) {
      samples_.push_back(s);
      return;
    }
    if (k == n) first_sample_[std::size_t(m) + 1] = samples_.size();
    if (k == n || k % stride_ == 0) samples_.push_back(s);
  });
  first_sample_[1] = 0;
}

Sample Trajectory::grid_point(int m, int k) const {
  const int n = options_.steps_per_maneuver;
  if (stride_ == 1) return samples_[first_sample_[std::size_t(m)] + std::size_t(k)];
  if (k == n) return samples_[first_sample_[std::size_t(m) + 1]];
  const int k0 = k / stride_ * stride_;
  Sample cur = samples_[first_sample_[std::size_t(m)] + std::size_t(k0 / stride_)];
  if (k0 == k) return cur;
  // The same steps, in the same order, as the walk that built the grid: the same bits.
  const Segment seg = segment_of(plan_, m);
  for (int j = k0 + 1; j <= k; ++j)
    advance(cur, seg, maneuver_start_s_[std::size_t(m)], j, n, options_.integrator, profile_, wind_);
  return cur;
}

double Trajectory::start_time_s(int maneuver) const {
  const int last = int(maneuver_start_s_.size()) - 1;
  return maneuver_start_s_[std::size_t(std::clamp(maneuver, 1, last))];
}

FlightState Trajectory::state_at(double t_s) const {
  FlightState s;
  t_s = std::clamp(std::isfinite(t_s) ? t_s : 0.0, 0.0, duration_s());
  s.t_s = t_s;

  // Position, path and fuel: linear between the two grid points around t (the first at or
  // after t and the one before it).
  const int maneuvers = plan_.maneuver_count();
  if (maneuvers < 1 || t_s <= 0.0) {
    s.position = samples_.front().position;
    s.path_length_m = samples_.front().path_length_m;
    s.fuel_used_kg = samples_.front().fuel_used_kg;
  } else {
    // The maneuver whose span (start, end] holds t, then its first grid step at or after t.
    const auto end_it = std::lower_bound(maneuver_start_s_.begin() + 2, maneuver_start_s_.begin() + maneuvers + 2, t_s);
    const int m = std::clamp(int(end_it - maneuver_start_s_.begin()) - 1, 1, maneuvers);
    const int n = options_.steps_per_maneuver;
    const double start = maneuver_start_s_[std::size_t(m)];
    const double duration = maneuver_start_s_[std::size_t(m) + 1] - start;
    const auto grid_t = [&](int k) {
      return k == n ? maneuver_start_s_[std::size_t(m) + 1]
                    : start + plan_.maneuvers[std::size_t(m)].duration_s * (double(k) / n);
    };
    int kb = std::clamp(int(std::ceil((t_s - start) / duration * n)), 1, n);
    while (kb > 1 && grid_t(kb - 1) >= t_s) --kb;
    while (kb < n && grid_t(kb) < t_s) ++kb;
    const Sample a = grid_point(m, kb - 1), b = grid_point(m, kb);
    const double f = (b.t_s > a.t_s) ? std::clamp((t_s - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0) : 1.0;
    auto lerp = [f](double u, double v) { return u + (v - u) * f; };
    s.position =
        Vec3{lerp(a.position.x, b.position.x), lerp(a.position.y, b.position.y), lerp(a.position.z, b.position.z)};
    s.path_length_m = lerp(a.path_length_m, b.path_length_m);
    s.fuel_used_kg = lerp(a.fuel_used_kg, b.fuel_used_kg);
  }

  // Speeds and angles: the table's profiles at t.
  const ProfilePoint p = profile_at(plan_, t_s);
  s.maneuver = p.maneuver;
  s.v_hor_mps = p.v_hor_mps;
  s.v_vert_mps = p.v_vert_mps;
  s.tas_mps = std::hypot(p.v_hor_mps, p.v_vert_mps);
  s.heading_deg = p.heading_deg;
  s.turn_rate_dps = p.heading_rate_dps;
  set_ground_velocity(s, wind_.at(s.position.z));
  // The seed: pitch equals the flight-path angle unless the table says otherwise.
  s.pitch_deg =
      p.pitch_deg ? *p.pitch_deg : (s.tas_mps > 0.0 ? units::rad_to_deg(std::atan2(p.v_vert_mps, p.v_hor_mps)) : 0.0);

  // A turn needs centripetal acceleration v_hor * omega; with no roll column the bank is the
  // coordinated one, tan(bank) = v_hor * omega / g, so the ball stays centred.
  const double omega_rps = units::deg_to_rad(p.heading_rate_dps);
  const double centripetal_mps2 = p.v_hor_mps * omega_rps;
  s.roll_deg = p.roll_deg ? *p.roll_deg : units::rad_to_deg(std::atan2(centripetal_mps2, isa::kG0_mps2));
  const double bank_rad = units::deg_to_rad(s.roll_deg);
  s.lateral_accel_mps2 = centripetal_mps2 * std::cos(bank_rad) - isa::kG0_mps2 * std::sin(bank_rad);
  s.normal_accel_mps2 = centripetal_mps2 * std::sin(bank_rad) + isa::kG0_mps2 * std::cos(bank_rad);

  // RPM follows true airspeed (the seed's section 5), from idle to max at full speed.
  const double tas_kmh = units::mps_to_kmh(s.tas_mps);
  const double throttle = std::clamp(tas_kmh / profile_.rpm_full_speed_kmh, 0.0, 1.0);
  s.rpm = profile_.rpm_idle + (profile_.rpm_max - profile_.rpm_idle) * throttle;

  // Fuel comes out of every tank in proportion to what it held at the start.
  const double initial_kg = profile_.total_initial_fuel_kg();
  const double remaining_fraction = initial_kg > 0.0 ? std::max(0.0, 1.0 - s.fuel_used_kg / initial_kg) : 0.0;
  s.tank_count = std::min<int>(kMaxTanks, int(profile_.tanks.size()));
  for (int i = 0; i < s.tank_count; ++i)
    s.fuel_kg[std::size_t(i)] = profile_.tanks[std::size_t(i)].initial_kg * remaining_fraction;

  s.air = isa_at(s.position.z);
  s.mach = s.air.speed_of_sound_mps > 0.0 ? s.tas_mps / s.air.speed_of_sound_mps : 0.0;
  return s;
}

}  // namespace gyropanel
