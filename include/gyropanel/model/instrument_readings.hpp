#pragma once
// The one readings type: what every instrument indicates at a flight time, in the units its
// dial shows, with its windows and flags. Both instrument modes produce it (RealInstruments
// in real mode; ideal_readings, the seed's instruments, in ideal mode); the panel, trace,
// the exports and ACMI take their numbers from it.
#include <array>
#include <limits>
#include <string>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/real_environment.hpp"

namespace gyropanel {

class Trajectory;

struct RealReadings {
  double t_s = 0.0;
  int maneuver = 0;

  double ias_kt = 0.0;            // airspeed dial: calibrated airspeed of the pitot-static system
  double tas_kt = 0.0;            // the aircraft's true airspeed (the dial's TAS window)
  double altimeter_ft = 0.0;      // pressure altimeter against kollsman_hpa
  double kollsman_hpa = 1013.25;  // the altimeter's setting window
  double vsi_ind_fpm = 0.0;
  double compass_ind_deg = 0.0;  // magnetic compass card, [0, 360)
  double heading_ind_deg = 0.0;  // directional gyro, [0, 360)
  double ai_pitch_deg = 0.0;     // attitude indicator, + nose up, [-90, 90]
  double ai_roll_deg = 0.0;      // + right wing down, (-180, 180]
  double turn_ind_dps = 0.0;     // turn needle as a turn rate: 3.0 on the standard-rate mark
  double ball_ind = 0.0;         // -1 left stop ... +1 right stop
  double oat_ind_c = 0.0;        // probe temperature (static + ram rise)
  double rpm_ind = 0.0;
  double fuel_flow_kgph = 0.0;
  double fuel_ind_kg = 0.0;  // total in the tanks
  int tank_count = 0;
  std::array<double, kMaxTanks> tank_fuel_kg{};  // per tank, drawn in proportion

  FailureMask failures = 0;  // active failures (set by the instructor; the panel shows none)
  bool engine_stopped = false;
  double fuel_exhausted_at_s = std::numeric_limits<double>::quiet_NaN();  // once it happened
  bool ai_tumbled = false;
  bool ai_caged = false;
  bool turn_off_flag = false;  // the turn coordinator's OFF flag (no electrical power)

  // For the other views and the tests: the aircraft's actual bank (rolled in at a finite
  // rate), the static pressure at the aircraft, its Mach number, the engine's shaft power and
  // the gyros' spin (0..1).
  double bank_deg = 0.0;
  double static_pressure_hpa = 0.0;
  double mach = 0.0;
  double engine_power_kw = 0.0;
  double ai_spin = 1.0, hi_spin = 1.0, tc_spin = 1.0;

  std::string failure_names() const { return failure_list_text(failures); }
};

// The seed's instruments (instruments.hpp) as readings, field for field: failures are listed
// but change nothing, the engine never stops and the heading indicator shows the compass.
RealReadings ideal_readings(const Trajectory& trajectory, const FlightEnvironment& environment, double t_s);

}  // namespace gyropanel
