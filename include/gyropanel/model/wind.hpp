#pragma once
// The wind a flight flies in: the `#! wind = FROM_DEG@KT` setting (the same at every height)
// or layers `#! wind = FROM_DEG@KT@ALT_FT` (height above mean sea level), interpolated as
// vectors between layers and constant above the highest and below the lowest. The table's
// rows are the air's; the ground path is the air path plus the wind carried along it.
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gyropanel {

struct WindLayer {
  double from_deg = 0.0;              // true direction the wind blows FROM, [0, 360]
  double speed_kt = 0.0;              // [0, 200]
  std::optional<double> altitude_ft;  // above mean sea level; absent = every height
  bool operator==(const WindLayer&) const = default;
};

// "FROM_DEG@KT" or "FROM_DEG@KT@ALT_FT", the form of `--wind` and of the setting; nothing (and
// *error says why) when it is not one. The ranges are checked by validate_wind.
std::optional<WindLayer> parse_wind_spec(std::string_view text, std::string* error = nullptr);
// The layer as written: "270@10", "270@10@3000".
std::string wind_spec_text(const WindLayer& layer);

// A problem with the wind lines: `index` is the layer's position in the list.
struct WindProblem {
  int index = 0;
  std::string message;
};
// Direction [0, 360] deg, speed [0, 200] kt, altitude [-2000, 60000] ft, every number finite;
// a wind for every height and layers do not mix; two layers at one altitude are an error.
std::vector<WindProblem> validate_wind(const std::vector<WindLayer>& layers);

// The air's velocity over the ground, m/s: x north, y east (a wind from 270 has y > 0).
struct WindVector {
  double north_mps = 0.0, east_mps = 0.0;
  bool operator==(const WindVector&) const = default;
};
WindVector wind_vector(const WindLayer& layer);
// The wind carried over a time: metres north and east.
struct WindDrift {
  double north_m = 0.0, east_m = 0.0;
};
double wind_from_deg(const WindVector& w);  // [0, 360); 0 for a calm
double wind_speed_kt(const WindVector& w);

// On the ground the wheels carry the aircraft, not the air: below its flying speed
// (kFlyingSpeedMps, horizontal airspeed) an aircraft cannot hold its height in the air, so it is
// on the ground when it is within kOnGroundHeightM of the field or, higher, neither climbs nor
// descends (|v_vert| below kLevelMps: it stands or rolls on a field at another height). There it
// moves along its heading at the table's horizontal speed and the wind carries it nowhere. A slow
// row that climbs or descends above that height (a stall, a vertical figure) is in the air.
// kOnGroundHeightM is the height of the fields that count as the field: a landing field a few
// metres above or below the take-off's, and a recorded track's GPS heights, which are that noisy
// (the import's ground, track_smoothing.hpp's kGroundHeightM, is the same 15 m). No aircraft
// flies that low below its stall speed. The flying speed is one figure for every aircraft (the
// kinematics see no profile): 35 kt, the 1 g stall speed at sea level of the slowest bundled
// profile, the glider (the trainer's is 49 kt).
inline constexpr double kOnGroundHeightM = 15.0;
inline constexpr double kFlyingSpeedMps = 35.0 * 1852.0 / 3600.0;
inline constexpr double kLevelMps = 0.1;  // 20 ft/min
inline bool on_ground(double z_m, double v_hor_mps, double v_vert_mps) {
  return v_hor_mps < kFlyingSpeedMps && (z_m < kOnGroundHeightM || std::abs(v_vert_mps) < kLevelMps);
}

// The spans of [0, duration] a maneuver is not on_ground, in order, its height z0 + v_vert s +
// a_vert s^2 / 2, its vertical speed v_vert + a_vert s and its horizontal speed v_hor + a_hor s
// (exact: the bounds are the roots of z(s) = kOnGroundHeightM, v_vert(s) = +-kLevelMps and
// v_hor(s) = kFlyingSpeedMps).
struct AirSpan {
  double start_s = 0.0, end_s = 0.0;
};
std::vector<AirSpan> spans_in_air(double z0_m, double v_vert_mps, double a_vert_mps2, double v_hor_mps,
                                  double a_hor_mps2, double duration_s);

// The layers of one flight, as heights above its field (z of the trajectory), sorted.
class WindField {
 public:
  WindField() = default;  // calm
  WindField(const std::vector<WindLayer>& layers, double field_elevation_m);

  bool calm() const { return w_.empty(); }         // no wind setting at all
  bool uniform() const { return w_.size() == 1; }  // the same at every height
  WindVector at(double z_m) const;                 // z above the field
  // The wind carried along a climb from height z0 over [0, duration] with vertical speed
  // v_vert + a_vert s: the integral of the wind at z(s) = z0 + v_vert s + a_vert s^2 / 2, in
  // closed form (the wind is linear in z between layers, so the integrand is a quadratic in s
  // between the instants z crosses a layer's height).
  WindDrift drift(double z0_m, double v_vert_mps, double a_vert_mps2, double duration_s) const;
  // As drift, but only over the spans_in_air, its horizontal speed being v_hor + a_hor s.
  WindDrift drift_in_air(double z0_m, double v_vert_mps, double a_vert_mps2, double v_hor_mps, double a_hor_mps2,
                         double duration_s) const;

 private:
  std::vector<double> z_m_;  // ascending; one entry for a uniform wind
  std::vector<WindVector> w_;
};

}  // namespace gyropanel
