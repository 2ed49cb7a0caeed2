#pragma once
// Fixed-step integration of a maneuver table (the seed's Eqs 1-18).
// Within maneuver n of duration T_n, horizontal speed, vertical speed, heading (and roll and
// pitch when the table has them) go linearly from row n-1 to row n over n_p steps of
// dt = T_n / n_p. x is north, y east, z up.
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/vec3.hpp"

namespace gyropanel {

enum class Integrator {
  Euler,  // the seed's: each step uses the interpolated values at the END of the step
  Rk4,    // classical RK4; for a velocity that depends on time only, Simpson's rule per step
  Exact,  // closed-form integral of the linear profiles (n_p only sets the sample grid)
};

std::optional<Integrator> parse_integrator(std::string_view name);
const char* integrator_name(Integrator integrator);

struct SimOptions {
  int steps_per_maneuver = 10000;  // n_p, the setting of the seed's Table 2
  Integrator integrator = Integrator::Euler;
};

// What the convergence study needs: where the flight ends and how far it flew.
struct FinalPosition {
  Vec3 position;
  double path_length_m = 0.0;  // Eq 18: sum of |dr| over the steps
};

// Final position and path length only, no samples stored. Euler is summed in closed form per
// maneuver (euler_closed_form.hpp): the same cost at n_p = 10 as at 10^9.
FinalPosition integrate_final(const FlightPlan& plan, const SimOptions& options);

// The same, stepping: Euler through the blocked, vectorised kernel (the closed form's twin,
// for the benchmarks and the tests), the other schemes as integrate_final.
FinalPosition integrate_final_stepped(const FlightPlan& plan, const SimOptions& options);

// The same result computed the plain way, one step at a time with a sin and cos per step:
// the reference the fast path is tested and benchmarked against.
FinalPosition integrate_final_direct(const FlightPlan& plan, const SimOptions& options);

// The table's linear profiles evaluated at time t (clamped to the flight).
struct ProfilePoint {
  int maneuver = 0;  // maneuver in progress: 0 at t = 0, then 1 ... N; n from its
                     // first instant on (the last one to the end of the flight)
  double v_hor_mps = 0.0;
  double v_vert_mps = 0.0;
  double heading_deg = 0.0;  // unwrapped, as in the table
  double heading_rate_dps = 0.0;
  std::optional<double> roll_deg;
  std::optional<double> pitch_deg;
  double a_hor_mps2 = 0.0;  // d(v_hor)/dt within the maneuver (Eq 11-13)
  double a_vert_mps2 = 0.0;
};
ProfilePoint profile_at(const FlightPlan& plan, double t_s);

}  // namespace gyropanel
