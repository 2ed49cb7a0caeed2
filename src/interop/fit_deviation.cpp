// How far a plan, flown by the exact scheme, passes from the fixes of a track.
#include <cmath>

#include "gyropanel/interop/fit_rows.hpp"
#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/model/segment.hpp"

namespace gyropanel::interop {
namespace {

// Where the plan is at time t_s: whole maneuvers summed up to the one in progress, then the
// part of it flown. The cursor goes forward only (the fixes come in time order).
class PlanCursor {
 public:
  explicit PlanCursor(const FlightPlan& plan) : segments_(segments_of(plan)) {}

  Vec3 position_at(double t_s) {
    while (n_ < segments_.size() && t_s > start_s_ + segments_[n_].duration_s) {
      start_m_ += exact_displacement(segments_[n_]);
      start_s_ += segments_[n_].duration_s;
      ++n_;
    }
    Vec3 p_m = start_m_;
    if (n_ < segments_.size() && t_s > start_s_) p_m += fit::displacement_after(segments_[n_], t_s - start_s_);
    return p_m;
  }

 private:
  std::vector<Segment> segments_;
  std::size_t n_ = 0;  // the maneuver in progress, 0-based
  double start_s_ = 0.0;
  Vec3 start_m_;  // where it starts
};

}  // namespace

FitDeviation measure_deviation(const FlightPlan& plan, const std::vector<LocalFix>& fixes,
                               const FitTolerance& tolerance) {
  FitDeviation d;
  if (fixes.empty()) return d;
  PlanCursor cursor(plan);
  double sum_h2 = 0.0;
  double sum_v2 = 0.0;
  for (const LocalFix& f : fixes) {
    const Vec3 p_m = cursor.position_at(f.t_s);
    const double h = std::hypot(p_m.x - f.position_m.x, p_m.y - f.position_m.y);
    const double v = std::abs(p_m.z - f.position_m.z);
    sum_h2 += h * h;
    sum_v2 += v * v;
    if (h > d.max_horizontal_m) {
      d.max_horizontal_m = h;
      d.worst_horizontal_line = f.line;
    }
    if (v > d.max_vertical_m) {
      d.max_vertical_m = v;
      d.worst_vertical_line = f.line;
    }
    // A hair over the tolerance is rounding between the fit and the table read back.
    d.fixes_outside += h > tolerance.horizontal_m + 1e-6 || v > tolerance.vertical_m + 1e-6;
  }
  d.rms_horizontal_m = std::sqrt(sum_h2 / double(fixes.size()));
  d.rms_vertical_m = std::sqrt(sum_v2 / double(fixes.size()));
  return d;
}

}  // namespace gyropanel::interop
