// The summary of the seed's Euler scheme at any n_p without stepping through it (what
// `gyropanel simulate` prints): the final position and path length from the closed form, the
// fuel from closed-form sums of TAS^2, and the extents exactly over the Euler step grid.
//
// Within a maneuver, an axis' position moves one way until its step changes sign: x's step
// v_k cos(h_k) changes sign where the heading crosses 90 deg + m 180 deg, y's v_k sin(h_k)
// where it crosses m 180 deg, z's w_k where the vertical speed crosses 0, and any of them
// where v_k does. So an axis' extremes over the grid are at the maneuver's ends and at the
// steps next to those crossings, and each of those positions is a closed-form partial sum.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "gyropanel/model/euler_closed_form.hpp"
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

// More candidate steps than this in one maneuver (a heading change of about 90 million
// degrees) and the summary is stepped instead.
constexpr std::size_t kMaxCandidates = 2'000'000;

// Where the first k of a maneuver's n Euler steps have taken it.
Vec3 prefix_displacement(const Segment& s, std::int64_t k, std::int64_t n) {
  if (k <= 0) return {};
  if (k >= n) return euler_displacement_closed_form(s, n);
  const double f = double(k) / double(n);
  const Segment prefix{s.v_hor0_mps,    s.v_hor0_mps + (s.v_hor1_mps - s.v_hor0_mps) * f,
                       s.v_vert0_mps,   s.v_vert0_mps + (s.v_vert1_mps - s.v_vert0_mps) * f,
                       s.heading0_rad,  s.heading0_rad + (s.heading1_rad - s.heading0_rad) * f,
                       s.duration_s * f};
  return euler_displacement_closed_form(prefix, k);
}

// The steps around k = n (g0 - target) / (g0 - g1), where a quantity linear in the step index
// (g0 at k = 0, g1 at k = n) meets target.
void add_crossing(std::vector<std::int64_t>& ks, double g0, double g1, double target, std::int64_t n) {
  if (g1 == g0) return;
  const double kc = double(n) * (target - g0) / (g1 - g0);
  if (!(kc > -1.0 && kc < double(n) + 1.0)) return;
  const auto k = std::int64_t(std::floor(kc));
  for (std::int64_t j = k - 1; j <= k + 1; ++j)
    if (j >= 1 && j <= n) ks.push_back(j);
}

// Every crossing of heading = offset + m * pi for the headings of steps 1 ... n.
bool add_heading_crossings(std::vector<std::int64_t>& ks, const Segment& s, double offset_rad, std::int64_t n) {
  const double h0 = s.heading0_rad, h1 = s.heading1_rad;
  if (h1 == h0) return true;
  const double lo = std::min(h0, h1), hi = std::max(h0, h1);
  const double m_first = std::ceil((lo - offset_rad) / units::kPi), m_last = std::floor((hi - offset_rad) / units::kPi);
  if (m_last - m_first > double(kMaxCandidates)) return false;
  for (double m = m_first; m <= m_last; ++m) add_crossing(ks, h0, h1, offset_rad + m * units::kPi, n);
  return true;
}

// sum_{k=1..n} (a + b k / n)^2, exactly as a polynomial in n.
double sum_of_squares(double a, double b, std::int64_t n) {
  const double nd = double(n);
  const double s1 = nd * (nd + 1.0) / 2.0, s2 = nd * (nd + 1.0) * (2.0 * nd + 1.0) / 6.0;
  return nd * a * a + 2.0 * a * (b / nd) * s1 + (b / nd) * (b / nd) * s2;
}

}  // namespace

std::optional<FlightSummary> summarize_euler_closed_form(const FlightPlan& plan, const AircraftProfile& profile,
                                                         int steps_per_maneuver) {
  if (!plan.settings.environment.wind.empty()) return std::nullopt;  // the air path's closed form only
  const std::int64_t n = std::max(1, steps_per_maneuver);
  FlightSummary summary;
  summary.integrator = Integrator::Euler;
  summary.steps = (long long)plan.maneuver_count() * n;
  const double v_cruise_mps = units::kmh_to_mps(profile.cruise_speed_kmh);
  const double idle_kgps = profile.burn_idle_kg_per_h / units::kSecondsPerHour;
  const double extra_kgps = (profile.burn_cruise_kg_per_h - profile.burn_idle_kg_per_h) / units::kSecondsPerHour;

  Vec3 start;
  std::vector<std::int64_t> ks;
  for (int m = 1; m <= plan.maneuver_count(); ++m) {
    const Segment s = segment_of(plan, m);
    const EulerManeuverSum whole = euler_maneuver_closed_form(s, n);

    ks.assign({n});
    if (!add_heading_crossings(ks, s, units::kPi / 2.0, n) || !add_heading_crossings(ks, s, 0.0, n))
      return std::nullopt;
    add_crossing(ks, s.v_vert0_mps, s.v_vert1_mps, 0.0, n);
    add_crossing(ks, s.v_hor0_mps, s.v_hor1_mps, 0.0, n);
    std::sort(ks.begin(), ks.end());
    ks.erase(std::unique(ks.begin(), ks.end()), ks.end());
    for (const std::int64_t k : ks) {
      const Vec3 d = k == n ? whole.displacement : prefix_displacement(s, k, n);
      summary.extents.widen_to(Vec3{start.x + d.x, start.y + d.y, start.z + d.z});
    }

    // The fuel model's integral of TAS^2, by the same end-of-step rule.
    const double dt = s.duration_s / double(n);
    const double tas2_dt = dt * (sum_of_squares(s.v_hor0_mps, s.v_hor1_mps - s.v_hor0_mps, n) +
                                 sum_of_squares(s.v_vert0_mps, s.v_vert1_mps - s.v_vert0_mps, n));
    summary.fuel_used_kg += idle_kgps * s.duration_s + extra_kgps * tas2_dt / (v_cruise_mps * v_cruise_mps);

    start = Vec3{start.x + whole.displacement.x, start.y + whole.displacement.y, start.z + whole.displacement.z};
    summary.path_length_m += whole.path_length_m;
    summary.duration_s += s.duration_s;
  }
  summary.final_position = start;
  summary.accelerations = maneuver_accelerations(plan);
  return summary;
}

}  // namespace gyropanel
