#pragma once
// The full simulated flight: samples on the fixed-dt grid plus the summary of the seed's
// Table 2 (final position, path length, extents), and the state at any time for replay.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/atmosphere.hpp"
#include "gyropanel/model/kinematics.hpp"
#include "gyropanel/model/wind.hpp"

namespace gyropanel {

struct Sample {  // one point of the step grid
  double t_s = 0.0;
  Vec3 position;
  double path_length_m = 0.0;
  double fuel_used_kg = 0.0;
};

struct Extents {  // Eqs 19-21
  double x_min_m = 0.0, x_max_m = 0.0;
  double y_min_m = 0.0, y_max_m = 0.0;
  double z_min_m = 0.0, z_max_m = 0.0;

  void widen_to(const Vec3& p) {
    x_min_m = std::min(x_min_m, p.x);
    x_max_m = std::max(x_max_m, p.x);
    y_min_m = std::min(y_min_m, p.y);
    y_max_m = std::max(y_max_m, p.y);
    z_min_m = std::min(z_min_m, p.z);
    z_max_m = std::max(z_max_m, p.z);
  }
};

struct ManeuverAcceleration {  // Eqs 11-13, per maneuver
  double a_x_mps2 = 0.0, a_y_mps2 = 0.0, a_z_mps2 = 0.0;
};

struct FlightSummary {
  Vec3 final_position;
  double path_length_m = 0.0;
  double duration_s = 0.0;
  long long steps = 0;  // total steps, n_p x maneuvers
  Integrator integrator = Integrator::Euler;
  Extents extents;
  double fuel_used_kg = 0.0;
  std::vector<ManeuverAcceleration> accelerations;  // index n-1 for maneuver n
};

// Everything the instruments need, at one instant.
struct FlightState {
  double t_s = 0.0;
  int maneuver = 0;
  Vec3 position;
  double path_length_m = 0.0;
  double v_hor_mps = 0.0, v_vert_mps = 0.0, tas_mps = 0.0;
  double heading_deg = 0.0;         // unwrapped
  double turn_rate_dps = 0.0;       // + clockwise (right turn)
  double pitch_deg = 0.0;           // + nose up
  double roll_deg = 0.0;            // + right wing down
  double lateral_accel_mps2 = 0.0;  // body-axis specific force, + to the right
  double normal_accel_mps2 = 0.0;   // body-axis specific force along the floor normal
  double rpm = 0.0;
  int tank_count = 0;
  std::array<double, kMaxTanks> fuel_kg{};
  double fuel_used_kg = 0.0;
  IsaState air;
  double mach = 0.0;
  WindVector wind;                // at the aircraft (calm without a wind setting)
  double ground_north_mps = 0.0;  // the ground's velocity: the air's horizontal part plus the wind
  double ground_east_mps = 0.0;
  double ground_speed_mps() const { return std::hypot(ground_north_mps, ground_east_mps); }
  // The ground track, [0, 360); the heading (wrapped) when the aircraft does not move.
  double track_deg() const;
};

// The summary alone, without storing samples (any n_p, constant memory). The extents, the
// maximum altitude and the fuel are those of the n_p step grid, as the stored trajectory has
// them. Euler's is computed in closed form (summarize_euler_closed_form), in time independent
// of n_p; the other schemes step through the grid (summarize_flight_stepped).
FlightSummary summarize_flight(const FlightPlan& plan, const AircraftProfile& profile, const SimOptions& options);
FlightSummary summarize_flight_stepped(const FlightPlan& plan, const AircraftProfile& profile,
                                       const SimOptions& options);
// Nothing for a maneuver that turns through more than about 90 million degrees (too many
// extremes to visit one by one).
std::optional<FlightSummary> summarize_euler_closed_form(const FlightPlan& plan, const AircraftProfile& profile,
                                                         int steps_per_maneuver);
// Eqs 11-13: the mean acceleration of the velocity components over each maneuver.
std::vector<ManeuverAcceleration> maneuver_accelerations(const FlightPlan& plan);

// The step grid of a replayed trajectory has maneuvers x n_p + 1 points; commands refuse
// grids bigger than this (building one costs about a second per 10 million steps).
inline constexpr long long kMaxStoredSamples = 20'000'000;
// At most about this many grid points are kept (48 bytes each, so about 48 MiB): a finer
// grid keeps every s-th step of each maneuver and its last one, and state_at steps forward
// from the kept point before t (at most s - 1 steps), so every state is still the grid's,
// bit for bit.
inline constexpr long long kKeptSampleBudget = 1'000'000;

class Trajectory {
 public:
  Trajectory(FlightPlan plan, AircraftProfile profile, SimOptions options,
             long long kept_sample_budget = kKeptSampleBudget);

  const FlightPlan& plan() const { return plan_; }
  const AircraftProfile& profile() const { return profile_; }
  const SimOptions& options() const { return options_; }
  // The kept grid points: all of them, or every sample_stride()-th step of each maneuver
  // and its last (for display and seeking; state_at is exact at any time either way).
  const std::vector<Sample>& samples() const { return samples_; }
  int sample_stride() const { return stride_; }
  std::size_t memory_bytes() const {
    return samples_.capacity() * sizeof(Sample) + maneuver_start_s_.capacity() * sizeof(double);
  }
  const FlightSummary& summary() const { return summary_; }
  double duration_s() const { return summary_.duration_s; }
  // Start time of maneuver n (1..N); start_time_s(N+1) is the end of the flight.
  double start_time_s(int maneuver) const;

  // Position interpolated linearly between samples; speeds, angles and derived values from
  // the table's profiles at t. t is clamped to [0, duration].
  FlightState state_at(double t_s) const;

 private:
  FlightPlan plan_;
  AircraftProfile profile_;
  SimOptions options_;
  WindField wind_;
  std::vector<Sample> samples_;
  std::vector<double> maneuver_start_s_;
  std::vector<std::size_t> first_sample_;  // index in samples_ of maneuver m's step 0 (m >= 1)
  int stride_ = 1;
  FlightSummary summary_;

  Sample grid_point(int maneuver, int k) const;  // step k (0..n) of a maneuver, replayed if not kept
};

}  // namespace gyropanel
