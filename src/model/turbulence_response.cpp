// The aircraft's stated responses to the gusts (turbulence_response.hpp).
#include "gyropanel/model/turbulence_response.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/model/trajectory.hpp"

namespace gyropanel {

GustResponseSeries::GustResponseSeries(const GustSeries& gusts) : GustResponseSeries(gusts, nullptr) {}

GustResponseSeries::GustResponseSeries(const GustSeries& gusts, const Trajectory& trajectory)
    : GustResponseSeries(gusts, &trajectory) {}

GustResponseSeries::GustResponseSeries(const GustSeries& gusts, const Trajectory* trajectory)
    : step_s_(gusts.step_s()) {
  if (gusts.calm()) return;
  const double a_h = std::exp(-step_s_ / kGustHeightTauS), a_r = std::exp(-step_s_ / kGustAttitudeTauS);
  const std::vector<Gust>& g = gusts.steps();
  steps_.reserve(g.size());
  GustResponse r;
  for (std::size_t k = 0; k < g.size(); ++k) {
    r.u_mps = g[k].u_mps;
    if (k > 0) {
      const double previous_bank_deg = r.bank_deg;
      r.height_m = a_h * r.height_m + (1.0 - a_h) * (-kGustHeightTauS * g[k].w_mps);
      r.bank_deg = a_r * r.bank_deg + (1.0 - a_r) * kGustBankDegPerMps * g[k].v_mps;
      r.pitch_deg = a_r * r.pitch_deg + (1.0 - a_r) * kGustPitchDegPerMps * g[k].w_mps;
      if (trajectory && trajectory->state_at(double(k) * step_s_).position.z < kGustGroundHeightM)
        r.height_m = r.bank_deg = r.pitch_deg = 0.0;  // the wheels hold it
      r.roll_rate_dps = (r.bank_deg - previous_bank_deg) / step_s_;
    }
    steps_.push_back(r);
  }
}

GustResponse GustResponseSeries::at(double t_s) const {
  if (steps_.empty()) return {};
  const double k = std::floor(std::max(0.0, t_s) / step_s_ + 1e-9);
  return steps_[std::size_t(std::min(k, double(steps_.size() - 1)))];
}

}  // namespace gyropanel
