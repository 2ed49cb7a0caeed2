#pragma once
// The track's motion, estimated before the fit (track_fit) chooses its rows: a local quadratic
// in time through the fixes about each one gives its smoothed position, velocity, speed,
// climb rate and course; and the altitude of the ground the track starts from.
#include <vector>

#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/model/vec3.hpp"

namespace gyropanel::interop::fit {

// Half the time a local fit spans (s): of the horizontal motion, which takes at least one fix
// either side, and of the climb, which takes at least three (altitudes are noisier).
inline constexpr double kMotionHalfWindowS = 4.0;
inline constexpr double kClimbHalfWindowS = 8.0;
// Below this height above the field (m) and this speed (m/s) a fix is on the ground: the fit
// keeps the wings level (bank at most kMaxGroundBankDeg) and holds a heading at walking pace.
inline constexpr double kGroundHeightM = 15.0;
inline constexpr double kGroundSpeedMps = 35.0;
// On the ground, below this speed the course is GPS noise: it is held.
inline constexpr double kGroundHoldSpeedMps = 3.0;
// Between two fixes on the ground the aircraft steers with its nosewheel, wings level (the
// table gives those rows roll 0): its turn is limited by the sideways acceleration the
// tyres give a taxiing aircraft, 0.3 g (a taxi turn of 9 m radius at 19 km/h, 30 deg/s; 3 deg/s
// at a take-off roll's 100 km/h), and by the fit's kMaxTurnRateDps.
inline constexpr double kMaxTaxiLateralMps2 = 0.3 * 9.80665;

struct SmoothedVelocity {
  std::vector<double> v_hor_mps, v_vert_mps, course_rad;  // course unwrapped along the track
  std::vector<Vec3> position_m;                           // the local fit's position at each fix
  std::vector<double> v_north_mps, v_east_mps;
  std::vector<char> on_ground;  // set by hold_ground_courses
};

// The motion at each fix; the course is held below kStillSpeedMps (fit_rows.hpp).
SmoothedVelocity smooth_velocity(const std::vector<LocalFix>& fixes);

// Once the fixes' heights are above the field: marks the fixes on the ground and holds the
// course there below kGroundHoldSpeedMps, unwrapping it again.
void hold_ground_courses(const std::vector<LocalFix>& fixes, SmoothedVelocity& motion);

// The ground's altitude: the median while the track starts still (at least 10 s of it, at
// most the first 2 minutes); else the first fix's altitude. `local` are `fixes` in the frame.
double field_elevation_m(const std::vector<Fix>& fixes, const std::vector<LocalFix>& local);

}  // namespace gyropanel::interop::fit
