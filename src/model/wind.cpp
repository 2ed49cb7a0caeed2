// The wind setting, its layers and the closed-form drift along a climb (wind.hpp).
#include "gyropanel/model/wind.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>

#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

constexpr double kMaxSpeedKt = 200.0;
constexpr double kMinAltitudeFt = -2000.0, kMaxAltitudeFt = 60000.0;

bool read_number(std::string_view text, double& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

// The times s in (0, duration) where z0 + v s + a s^2 / 2 = target.
void add_crossings(std::vector<double>& out, double z0, double v, double a, double target, double duration) {
  const double c = z0 - target;
  const auto keep = [&](double s) {
    if (std::isfinite(s) && s > 0.0 && s < duration) out.push_back(s);
  };
  if (a == 0.0) {
    if (v != 0.0) keep(-c / v);
    return;
  }
  const double disc = v * v - 2.0 * a * c;
  if (disc < 0.0) return;
  const double q = -0.5 * (v + std::copysign(std::sqrt(disc), v));  // the stable pair of roots
  if (q != 0.0) {
    keep(q / (0.5 * a));
    keep(c / q);
  } else {
    keep(0.0);
  }
}

}  // namespace

std::optional<WindLayer> parse_wind_spec(std::string_view text, std::string* error) {
  const auto fail = [&](std::string why) -> std::optional<WindLayer> {
    if (error) *error = std::move(why);
    return std::nullopt;
  };
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t at = text.find('@', start);
    parts.push_back(text.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) break;
    start = at + 1;
  }
  if (parts.size() < 2 || parts.size() > 3) return fail("expected FROM_DEG@KT or FROM_DEG@KT@ALT_FT, e.g. 270@10");
  static const char* const kWhat[3] = {"direction (deg)", "speed (kt)", "altitude (ft)"};
  double v[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (!read_number(parts[i], v[i]))
      return fail("'" + std::string(parts[i]) + "' is not a number: the " + kWhat[i] +
                  " of FROM_DEG@KT[@ALT_FT], e.g. 270@10@3000");
  WindLayer layer{v[0], v[1], std::nullopt};
  if (parts.size() == 3) layer.altitude_ft = v[2];
  return layer;
}

std::string wind_spec_text(const WindLayer& layer) {
  std::string s = number_text(layer.from_deg) + "@" + number_text(layer.speed_kt);
  if (layer.altitude_ft) s += "@" + number_text(*layer.altitude_ft);
  return s;
}

std::vector<WindProblem> validate_wind(const std::vector<WindLayer>& layers) {
  std::vector<WindProblem> out;
  const auto outside = [](double v, double lo, double hi) { return !std::isfinite(v) || v < lo || v > hi; };
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const WindLayer& l = layers[i];
    const int at = int(i);
    if (outside(l.from_deg, 0.0, 360.0))
      out.push_back({at, "wind direction " + number_text(l.from_deg) + " deg is outside 0 .. 360 deg"});
    if (outside(l.speed_kt, 0.0, kMaxSpeedKt))
      out.push_back({at, "wind speed " + number_text(l.speed_kt) + " kt is outside 0 .. 200 kt"});
    if (l.altitude_ft && outside(*l.altitude_ft, kMinAltitudeFt, kMaxAltitudeFt))
      out.push_back({at, "wind altitude " + number_text(*l.altitude_ft) + " ft is outside -2000 .. 60000 ft"});
    if (layers.size() > 1 && !l.altitude_ft)
      out.push_back({at,
                     "a wind without an altitude is the wind at every height: give every layer its "
                     "altitude (FROM_DEG@KT@ALT_FT) or give one wind only"});
    for (std::size_t j = 0; j < i; ++j)
      if (l.altitude_ft && layers[j].altitude_ft && *layers[j].altitude_ft == *l.altitude_ft)
        out.push_back({at, "two wind layers at " + number_text(*l.altitude_ft) + " ft"});
  }
  return out;
}

WindVector wind_vector(const WindLayer& layer) {
  const double speed_mps = units::kt_to_mps(layer.speed_kt);
  const double from_rad = units::deg_to_rad(layer.from_deg);
  return WindVector{-speed_mps * std::cos(from_rad), -speed_mps * std::sin(from_rad)};
}

double wind_from_deg(const WindVector& w) {
  if (w.north_mps == 0.0 && w.east_mps == 0.0) return 0.0;
  const double from = units::rad_to_deg(std::atan2(-w.east_mps, -w.north_mps));
  return from < 0.0 ? from + 360.0 : (from >= 360.0 ? from - 360.0 : from);
}

double wind_speed_kt(const WindVector& w) { return units::mps_to_kt(std::hypot(w.north_mps, w.east_mps)); }

WindField::WindField(const std::vector<WindLayer>& layers, double field_elevation_m) {
  if (layers.empty()) return;
  std::vector<std::size_t> order(layers.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  const auto alt = [&](std::size_t i) { return layers[i].altitude_ft.value_or(0.0); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return alt(a) < alt(b); });
  for (std::size_t i : order) {
    z_m_.push_back(units::ft_to_m(alt(i)) - field_elevation_m);
    w_.push_back(wind_vector(layers[i]));
  }
}

WindVector WindField::at(double z_m) const {
  if (w_.empty()) return {};
  if (z_m <= z_m_.front()) return w_.front();
  if (z_m >= z_m_.back()) return w_.back();
  const std::size_t i = std::size_t(std::upper_bound(z_m_.begin(), z_m_.end(), z_m) - z_m_.begin()) - 1;
  const double f = (z_m - z_m_[i]) / (z_m_[i + 1] - z_m_[i]);
  return WindVector{w_[i].north_mps + (w_[i + 1].north_mps - w_[i].north_mps) * f,
                    w_[i].east_mps + (w_[i + 1].east_mps - w_[i].east_mps) * f};
}

WindDrift WindField::drift(double z0_m, double v_vert_mps, double a_vert_mps2, double duration_s) const {
  if (w_.empty() || !(duration_s > 0.0)) return {};
  if (w_.size() == 1) return WindDrift{w_[0].north_mps * duration_s, w_[0].east_mps * duration_s};
  std::vector<double> s{0.0, duration_s};
  for (double z : z_m_) add_crossings(s, z0_m, v_vert_mps, a_vert_mps2, z, duration_s);
  std::sort(s.begin(), s.end());
  const auto z_at = [&](double t) { return z0_m + v_vert_mps * t + 0.5 * a_vert_mps2 * t * t; };
  WindDrift sum;
  for (std::size_t j = 0; j + 1 < s.size(); ++j) {
    const double s1 = s[j], s2 = s[j + 1], ds = s2 - s1;
    if (!(ds > 0.0)) continue;
    const double z_mid = z_at(0.5 * (s1 + s2));
    if (z_mid <= z_m_.front() || z_mid >= z_m_.back()) {  // constant below and above the layers
      const WindVector& w = z_mid <= z_m_.front() ? w_.front() : w_.back();
      sum.north_m += w.north_mps * ds;
      sum.east_m += w.east_mps * ds;
      continue;
    }
    const std::size_t i = std::size_t(std::upper_bound(z_m_.begin(), z_m_.end(), z_mid) - z_m_.begin()) - 1;
    const double dz = z_m_[i + 1] - z_m_[i];
    // The integral of z(s) - z_i over [s1, s2].
    const double above = (z0_m - z_m_[i]) * ds + v_vert_mps * (s2 * s2 - s1 * s1) / 2.0 +
                         a_vert_mps2 * (s2 * s2 * s2 - s1 * s1 * s1) / 6.0;
    sum.north_m += w_[i].north_mps * ds + (w_[i + 1].north_mps - w_[i].north_mps) / dz * above;
    sum.east_m += w_[i].east_mps * ds + (w_[i + 1].east_mps - w_[i].east_mps) / dz * above;
  }
  return sum;
}

std::vector<AirSpan> spans_in_air(double z0_m, double v_vert_mps, double a_vert_mps2, double v_hor_mps,
                                  double a_hor_mps2, double duration_s) {
  std::vector<AirSpan> out;
  if (!(duration_s > 0.0)) return out;
  std::vector<double> s{0.0, duration_s};
  add_crossings(s, z0_m, v_vert_mps, a_vert_mps2, kOnGroundHeightM, duration_s);
  add_crossings(s, v_hor_mps, a_hor_mps2, 0.0, kFlyingSpeedMps, duration_s);
  for (const double level : {-kLevelMps, kLevelMps}) add_crossings(s, v_vert_mps, a_vert_mps2, 0.0, level, duration_s);
  std::sort(s.begin(), s.end());
  for (std::size_t j = 0; j + 1 < s.size(); ++j) {
    const double s1 = s[j], s2 = s[j + 1], mid = 0.5 * (s1 + s2);
    if (!(s2 > s1)) continue;
    if (on_ground(z0_m + v_vert_mps * mid + 0.5 * a_vert_mps2 * mid * mid, v_hor_mps + a_hor_mps2 * mid,
                  v_vert_mps + a_vert_mps2 * mid))
      continue;
    if (!out.empty() && out.back().end_s == s1)
      out.back().end_s = s2;
    else
      out.push_back(AirSpan{s1, s2});
  }
  return out;
}

WindDrift WindField::drift_in_air(double z0_m, double v_vert_mps, double a_vert_mps2, double v_hor_mps,
                                  double a_hor_mps2, double duration_s) const {
  if (w_.empty()) return {};
  WindDrift sum;
  for (const AirSpan& a : spans_in_air(z0_m, v_vert_mps, a_vert_mps2, v_hor_mps, a_hor_mps2, duration_s)) {
    const double s1 = a.start_s;
    const WindDrift d = drift(z0_m + v_vert_mps * s1 + 0.5 * a_vert_mps2 * s1 * s1, v_vert_mps + a_vert_mps2 * s1,
                              a_vert_mps2, a.end_s - s1);
    sum.north_m += d.north_m;
    sum.east_m += d.east_m;
  }
  return sum;
}

}  // namespace gyropanel
