// The aircraft's stated responses to the gusts (turbulence_response.hpp).
#include "gyropanel/model/turbulence_response.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/wind.hpp"

namespace gyropanel {

GustResponseSeries::GustResponseSeries(const GustSeries& gusts) : GustResponseSeries(gusts, nullptr) {}

GustResponseSeries::GustResponseSeries(const GustSeries& gusts, const Trajectory& trajectory)
    : GustResponseSeries(gusts, &trajectory) {}

GustResponse gust_response_step(const GustResponse& previous, const Gust& g, long long k, double step_s,
                                bool on_ground) {
  GustResponse r = previous;
  r.u_mps = g.u_mps;
  if (k == 0) return r;
  const double a_h = std::exp(-step_s / kGustHeightTauS), a_r = std::exp(-step_s / kGustAttitudeTauS);
  const double previous_bank_deg = r.bank_deg;
  r.height_m = a_h * r.height_m + (1.0 - a_h) * (-kGustHeightTauS * g.w_mps);
  r.bank_deg = a_r * r.bank_deg + (1.0 - a_r) * kGustBankDegPerMps * g.v_mps;
  r.pitch_deg = a_r * r.pitch_deg + (1.0 - a_r) * kGustPitchDegPerMps * g.w_mps;
  if (on_ground) r.height_m = r.bank_deg = r.pitch_deg = 0.0;  // the wheels hold it
  r.roll_rate_dps = (r.bank_deg - previous_bank_deg) / step_s;
  return r;
}

GustResponseSeries::GustResponseSeries(const GustSeries& gusts, const Trajectory* trajectory)
    : step_s_(gusts.step_s()) {
  if (gusts.calm()) return;
  const std::vector<Gust>& g = gusts.steps();
  steps_.reserve(g.size());
  GustResponse r;
  for (std::size_t k = 0; k < g.size(); ++k) {
    bool on_ground = false;
    if (k > 0 && trajectory) {
      const FlightState s = trajectory->state_at(double(k) * step_s_);
      on_ground = s.position.z < kGustGroundHeightM || gyropanel::on_ground(s.position.z, s.v_hor_mps, s.v_vert_mps);
    }
    r = gust_response_step(r, g[k], (long long)k, step_s_, on_ground);
    steps_.push_back(r);
  }
}

GustResponse GustResponseSeries::at(double t_s) const {
  if (steps_.empty()) return {};
  const double k = std::floor(std::max(0.0, t_s) / step_s_ + 1e-9);
  return steps_[std::size_t(std::min(k, double(steps_.size() - 1)))];
}

}  // namespace gyropanel
