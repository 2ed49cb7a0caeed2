#pragma once
// The window's fly mode without the window: the point-mass aircraft (model/point_mass.hpp)
// flown from the keys' steps, advanced in fixed model steps against the time the frames say
// has passed, with what was flown kept as 0.1 s samples and as the control schedule that flies
// it again (`gyropanel fly --controls` flies the same path from it, bit for bit).
#include <string>
#include <vector>

#include <optional>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/fly_schedule.hpp"
#include "gyropanel/model/live_instruments.hpp"
#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/model/trajectory.hpp"

namespace gyropanel::session {

// One press (or repeat) of a flight key, FlightGear's defaults (keyboard.xml): aileron -/+0.05
// (left / right arrow, keypad 4 / 6), elevator +0.05 (up arrow, keypad 8: nose down) and
// -0.05 (down arrow, keypad 2), throttle +/-0.01 (PgUp / PgDn, keypad 9 / 3), keypad 5 centres
// the aileron and the elevator.
enum class FlyKey { AileronLeft, AileronRight, ElevatorDown, ElevatorUp, ThrottleUp, ThrottleDown, Centre };

inline constexpr double kAileronKeyStep = 0.05;
inline constexpr double kElevatorKeyStep = 0.05;
inline constexpr double kThrottleKeyStep = 0.01;

// A frame gap longer than this (a dragged window, a stall) is flown as this much.
inline constexpr double kMaxFlyFrameS = 0.25;

class FlySession {
 public:
  // Starts at `start` (in the frame and with the settings of the flight it is in, at its flight
  // time start_offset_s) with the controls centred and `throttle`.
  // With `carried`, the instruments carry on from that state (the replay's at start_offset_s)
  // instead of starting settled with full tanks.
  FlySession(const AircraftProfile& profile, FlightSettings settings, const PointMassState& start,
             double start_offset_s, double throttle,
             const std::optional<instrument_models::InstrumentState>& carried = std::nullopt);

  void press(FlyKey key);
  // Axes (a gamepad): each given in its range, clamped.
  void set_controls(const FlyControls& c);
  const FlyControls& controls() const { return controls_; }

  // Flies the model steps that fit into `frame_s` more seconds (at most kMaxFlyFrameS); the
  // remainder waits for the next frame, so the path does not depend on the frame rate.
  void advance(double frame_s);

  const PointMassState& state() const { return state_; }
  // The real instruments on the flight (stepped every 0.05 s of it), what the panel shows.
  RealReadings readings() const { return instruments_.readings(); }
  double flight_time_s() const { return double(steps_) * kPointMassStepS; }
  // The samples so far, every 0.1 s (and the last state once stopped).
  const FlownPath& flown() const { return flown_; }
  // What the pilot did: a row at 0 and one per change, at the step it took effect; with the
  // flight's end as its last row once stopped.
  const ControlSchedule& schedule() const { return schedule_; }
  // Ends the flight: the last state is a sample and the schedule's last row.
  void stop();
  bool stopped() const { return stopped_; }

  const AircraftProfile& profile() const { return profile_; }
  const FlightSettings& settings() const { return settings_; }
  double start_offset_s() const { return start_offset_s_; }

 private:
  void controls_changed();

  AircraftProfile profile_;
  PointMassAircraft aircraft_;
  FlightSettings settings_;
  double start_offset_s_ = 0.0;
  PointMassState state_;
  LiveInstruments instruments_;
  long long steps_per_instrument_step_ = 5;
  FlyControls controls_;
  FlownPath flown_;
  ControlSchedule schedule_;
  long long steps_ = 0;
  double unspent_s_ = 0.0;
  bool stopped_ = false;
};

// A fly session from a replay at t_s: the trajectory's position, speed, flight path, heading and
// bank then, at the throttle that holds that speed on that path (within 0 .. 1). Given the
// replay's real instruments, it starts at their step at or before t_s and they carry on from
// their state there (the fuel burnt, a tumbled or drifted gyro, the altimeter's setting).
FlySession fly_from_replay(const Trajectory& trajectory, const FlightSettings& settings, double t_s,
                           const RealInstruments* replay_instruments = nullptr);

}  // namespace gyropanel::session
