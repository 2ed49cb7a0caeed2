#include "gyropanel/views/axis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gyropanel::views {
namespace {

constexpr double kTiny = 1e-300;  // log axes: stand-in for values <= 0

// Multiples of step inside [lo, hi], computed as k * step (no accumulated drift).
std::vector<double> multiples(double lo, double hi, double step) {
  std::vector<double> out;
  if (!(step > 0.0)) return out;
  const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
  if (!(k1 - k0 < 10000.0)) return out;  // a step far too small for the range: refuse
  // A step below the values' rounding: k + 1 would equal k and the loop never end.
  if (!(std::max(std::fabs(k0), std::fabs(k1)) < 1e15)) return out;
  for (double k = k0; k <= k1; k += 1.0) {
    double v = k * step;
    if (std::fabs(v) < step * 1e-9) v = 0.0;
    out.push_back(v);
  }
  return out;
}

// Values this close are one value on any axis: their difference is rounding, and ticks that
// fine would need more digits than a double has.
bool within_rounding(double lo, double hi) { return hi - lo <= 1e-12 * std::max(std::fabs(lo), std::fabs(hi)); }

}  // namespace

AxisMap::AxisMap(double v0, double v1, double p0, double p1, AxisScale scale)
    : v0_(v0), v1_(v1), p0_(p0), p1_(p1), scale_(scale) {
  u0_ = forward(v0);
  u1_ = forward(v1);
}

double AxisMap::forward(double v) const { return scale_ == AxisScale::Log10 ? std::log10(std::max(v, kTiny)) : v; }
double AxisMap::inverse(double u) const { return scale_ == AxisScale::Log10 ? std::pow(10.0, u) : u; }

double AxisMap::to_px(double value) const {
  const double du = u1_ - u0_;
  if (du == 0.0 || !std::isfinite(du)) return 0.5 * (p0_ + p1_);
  return p0_ + (forward(value) - u0_) / du * (p1_ - p0_);
}

double AxisMap::to_value(double px) const {
  const double dp = p1_ - p0_;
  if (dp == 0.0) return v0_;
  return inverse(u0_ + (px - p0_) / dp * (u1_ - u0_));
}

double AxisMap::px_per_unit() const {
  const double dv = v1_ - v0_;
  return dv == 0.0 ? 0.0 : (p1_ - p0_) / dv;
}

double nice_step(double span, int target) {
  if (!(span > 0.0) || !std::isfinite(span)) return 0.0;
  target = std::clamp(target, 1, 50);
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / mag;
  // The 1-2-5 mantissa nearest (geometrically) to the raw step.
  const double nice = m < 1.4142 ? 1.0 : m < 3.1623 ? 2.0 : m < 7.0711 ? 5.0 : 10.0;
  return nice * mag;
}

std::string tick_label(double value, double step) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : value < 0 ? "-inf" : "nan";
  if (std::fabs(value) < std::fabs(step) * 1e-9) value = 0.0;
  const double mag = std::fabs(value);
  step = std::fabs(step);
  char buf[64];
  if (step == 0.0) step = mag > 0.0 ? mag : 1.0;
  const bool fixed = step >= 1e-4 && mag < 1e9;
  if (fixed) {
    const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 12), value);
    std::string s(buf);
    if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
    return s;
  }
  if (value == 0.0) return "0";
  // Exponent form with the mantissa digits the step needs: 2.5e9, -1.25e-7.
  const int exp10 = int(std::floor(std::log10(mag)));
  const int digits = std::clamp(exp10 - int(std::floor(std::log10(step) + 1e-9)), 0, 15);
  std::snprintf(buf, sizeof buf, "%.*e", digits, value);
  std::string s(buf);
  const auto e = s.find('e');
  std::string mant = s.substr(0, e);
  const int ex = std::atoi(s.c_str() + e + 1);
  if (mant.find('.') != std::string::npos) {  // 2.50 -> 2.5, 1.0 -> 1
    while (mant.back() == '0') mant.pop_back();
    if (mant.back() == '.') mant.pop_back();
  }
  return mant + "e" + std::to_string(ex);
}

TickSet linear_ticks(double lo, double hi, int target) {
  TickSet ts;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return ts;
  if (hi < lo) std::swap(lo, hi);
  if (within_rounding(lo, hi)) {
    lo = hi = lo + (hi - lo) / 2.0;
    // One tick at the value, labelled to about 4 significant digits.
    ts.step = lo == 0.0 ? 1.0 : nice_step(std::fabs(lo) * 0.01, 1);
    ts.major.push_back({lo, tick_label(lo, ts.step)});
    return ts;
  }
  ts.step = nice_step(hi - lo, target);
  std::vector<double> values = multiples(lo, hi, ts.step);
  // A coarse target can leave a single multiple in the range; an axis needs two labels.
  for (int i = 0; i < 3 && values.size() < 2; ++i) {
    const double m = ts.step / std::pow(10.0, std::floor(std::log10(ts.step) + 1e-9));
    ts.step *= m < 1.5 ? 0.5 : m < 3.0 ? 0.5 : 0.4;  // 1 -> 0.5, 2 -> 1, 5 -> 2
    values = multiples(lo, hi, ts.step);
  }
  for (double v : values) ts.major.push_back({v, tick_label(v, ts.step)});
  // Minor ticks: fifths of a 1 or 5 step, quarters of a 2 step (so they fall on 0.5s).
  const double mant = ts.step / std::pow(10.0, std::floor(std::log10(ts.step) + 1e-9));
  const double minor = ts.step / (std::fabs(mant - 2.0) < 0.01 ? 4.0 : 5.0);
  for (double v : multiples(lo, hi, minor)) {
    const double k = v / ts.step;
    if (std::fabs(k - std::round(k)) > 1e-6) ts.minor.push_back(v);
  }
  return ts;
}

TickSet log_ticks(double lo, double hi) {
  TickSet ts;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return ts;
  if (hi < lo) std::swap(lo, hi);
  if (!(lo > 0.0)) return ts;
  const int k0 = int(std::ceil(std::log10(lo) - 1e-9));
  const int k1 = int(std::floor(std::log10(hi) + 1e-9));
  const int decades = k1 - k0 + 1;
  const int every = std::max(1, int(std::ceil(decades / 8.0)));  // at most about 8 labels
  auto in_range = [&](double v) { return v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12); };
  std::vector<double> promoted;
  if (decades < 2) {
    // Under two decades inside the range: label the 2s and 5s too, so there are labels.
    for (int k = k0 - 1; k <= k1 + 1; ++k)
      for (double m : {2.0, 5.0})
        if (double v = m * std::pow(10.0, k); in_range(v)) promoted.push_back(v);
  }
  for (int k = k0 - 1; k <= k1 + 1; ++k) {
    const double decade = std::pow(10.0, k);
    if (in_range(decade)) {
      if ((k - k0) % every == 0)
        ts.major.push_back({decade, tick_label(decade, decade)});
      else
        ts.minor.push_back(decade);
    }
    if (decades > 10) continue;  // minor ticks of a very wide range are only clutter
    for (int m = 2; m <= 9; ++m) {
      const double v = m * decade;
      if (!in_range(v)) continue;
      if (std::find(promoted.begin(), promoted.end(), v) != promoted.end())
        ts.major.push_back({v, tick_label(v, decade)});
      else
        ts.minor.push_back(v);
    }
  }
  std::sort(ts.major.begin(), ts.major.end(), [](const Tick& a, const Tick& b) { return a.value < b.value; });
  return ts;
}

TickSet axis_ticks(const AxisMap& map, int target) {
  const double lo = std::min(map.v0(), map.v1()), hi = std::max(map.v0(), map.v1());
  return map.scale() == AxisScale::Log10 ? log_ticks(lo, hi) : linear_ticks(lo, hi, target);
}

Range padded_range(double lo, double hi, double fraction, AxisScale scale) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return scale == AxisScale::Log10 ? Range{1, 10} : Range{0, 1};
  if (hi < lo) std::swap(lo, hi);
  if (scale == AxisScale::Log10) {
    lo = std::max(lo, kTiny);
    hi = std::max(hi, lo);
    const double f = hi == lo ? 2.0 : std::pow(hi / lo, fraction);
    return {lo / f, hi * f};
  }
  if (within_rounding(lo, hi)) {  // one value (its copies differ by rounding at most)
    const double mid = lo + (hi - lo) / 2.0;
    const double d = mid == 0.0 ? 1.0 : std::fabs(mid) * 0.1;
    return {mid - d, mid + d};
  }
  const double d = (hi - lo) * fraction;
  return {lo - d, hi + d};
}

Range nice_range(double lo, double hi, int target) {
  Range r = padded_range(lo, hi, 0.0);
  const double step = nice_step(r.span(), target);
  if (!(step > 0.0)) return r;
  return {std::floor(r.lo / step + 1e-9) * step, std::ceil(r.hi / step - 1e-9) * step};
}

}  // namespace gyropanel::views
