#pragma once
// Instruments that sense physics (`--instruments real`), and the seed's ideal readings
// (`--instruments ideal`) behind the same interface.
//
// RealInstruments steps the instruments' dynamic states (VSI case, compass card, gyros,
// roll-in, turn needle, ball, engine and fuel, blocked pressures) at one fixed step of its own
// (params.step_s, 0.05 s by default) through the kinematic flight of a Trajectory. It is
// independent of any frame rate or trace interval: readings_at(t) is a pure function of t
// (and of the flight, environment, parameters and pilot actions), bit for bit, whichever way
// t was reached. The full dynamic state is kept every params.checkpoint_interval_s of flight
// time, computed for the whole flight at construction, so a seek anywhere costs at most one
// checkpoint interval of steps (200 steps by default) and continuous play only the new steps.
//
// Models, constants and sources: real_instrument_params.hpp, real_air_data.hpp and one header
// per instrument model in gyropanel/model/instrument_models/ (the order of a step: the
// comments in src/model/real_instruments.cpp).
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/instrument_models/engine.hpp"
#include "gyropanel/model/instrument_models/instrument_state.hpp"
#include "gyropanel/model/instrument_models/pitot_static.hpp"
#include "gyropanel/model/instrument_readings.hpp"
#include "gyropanel/model/instrument_step.hpp"
#include "gyropanel/model/magnetic_field_path.hpp"
#include "gyropanel/model/real_air_data.hpp"
#include "gyropanel/model/real_environment.hpp"
#include "gyropanel/model/real_instrument_params.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/turbulence_response.hpp"

namespace gyropanel {

enum class InstrumentMode { Ideal, Real };

// The real instruments step through the whole flight when they are made (about 1 s per 10
// hours here); a longer flight is shown with the ideal instruments (fell_back_to_ideal()).
inline constexpr double kMaxRealInstrumentsFlightS = 48.0 * 3600.0;
const char* instrument_mode_name(InstrumentMode mode);  // "ideal", "real"
std::optional<InstrumentMode> parse_instrument_mode(std::string_view name);

// What the pilot does with the knobs, at a flight time. Part of the flight's inputs: changing
// them changes the readings from their time on (set_pilot_actions recomputes from there).
struct PilotAction {
  enum class Kind {
    CageAttitude,         // pull the attitude indicator's cage knob: it reads 0/0 while caged
    UncageAttitude,       // release it: the gyro is erect to the aircraft's attitude of now
    SetHeadingIndicator,  // value = the heading to set; NaN = set it to the compass
    SetKollsman,          // value = the altimeter setting, hPa
  };
  double t_s = 0.0;
  Kind kind = Kind::CageAttitude;
  double value = std::numeric_limits<double>::quiet_NaN();
};

class RealInstruments {
 public:
  // The trajectory's profile gives rpm_idle, rpm_max and the tanks. Throws nothing; invalid
  // environments should be refused by validate_environment before.
  RealInstruments(std::shared_ptr<const Trajectory> trajectory, FlightEnvironment environment,
                  RealInstrumentParams params = {}, InstrumentMode mode = InstrumentMode::Real,
                  std::vector<PilotAction> actions = {});

  // The readings at flight time t (clamped to the flight). Continuous play (t increasing)
  // costs only the steps since the last call; any other t at most one checkpoint interval.
  // Not thread-safe (it moves a cursor); evaluate_at is.
  RealReadings readings_at(double t_s);
  // The same readings, always from the checkpoint at or before t; const and thread-safe.
  RealReadings evaluate_at(double t_s) const;

  // The flight's inputs to the instruments at flight time t (clamped to the flight): the
  // trajectory's state, the day's air, the gusts' response, the failures and the field.
  instrument_models::FlightInputs inputs_at(double t_s) const;
  // The instruments' whole state after step k (t = k x params.step_s), real mode: what the
  // fly mode's instruments (live_instruments.hpp) can carry on from.
  instrument_models::InstrumentState state_after_step(long long k) const;

  // When the tanks ran dry (the engine stopped), if they did during the flight (real mode).
  std::optional<double> fuel_exhausted_at_s() const { return exhausted_at_s_; }

  // Replaces the pilot's actions (any order; sorted by time) and recomputes the checkpoints
  // from the first time at which the new list differs from the old one.
  void set_pilot_actions(std::vector<PilotAction> actions);
  const std::vector<PilotAction>& pilot_actions() const { return actions_; }

  InstrumentMode mode() const { return mode_; }
  // Real was asked for but the flight is longer than kMaxRealInstrumentsFlightS.
  bool fell_back_to_ideal() const { return fell_back_to_ideal_; }
  const FlightEnvironment& environment() const { return env_; }
  const RealInstrumentParams& params() const { return params_; }
  const Trajectory& trajectory() const { return *trajectory_; }
  // The magnetic field the instruments use at flight time t (the start's in ideal mode).
  double variation_deg(double t_s = 0.0) const;
  double dip_deg(double t_s = 0.0) const;
  std::size_t checkpoint_count() const { return checkpoints_.size(); }
  // Fixed steps the last readings_at call took (a partial step to t counts as one).
  long long steps_in_last_query() const { return last_query_steps_; }

 private:
  using State = instrument_models::InstrumentState;
  using Inputs = instrument_models::FlightInputs;
  State initial_state() const;
  void step(State& s, double t_from, double t_to, long long& steps) const;
  void apply_actions(State& s, double t_s, double pitch_deg, double magnetic_heading_deg) const;
  void advance(State& s, long long k, long long& steps) const;
  RealReadings output(const State& s, double t_s) const;
  instrument_models::InstrumentConstants constants() const;
  RealReadings query(State& cursor, double t_s, long long& steps) const;
  void build_checkpoints(std::size_t from_index);
  double step_time(long long k) const { return double(k) * params_.step_s; }

  std::shared_ptr<const Trajectory> trajectory_;
  FlightEnvironment env_;
  RealInstrumentParams params_;
  InstrumentMode mode_;
  std::vector<PilotAction> actions_;
  air::DayAtmosphere day_;
  double variation_deg_ = 0.0;  // at the start
  double dip_deg_ = 0.0;
  MagneticFieldAlongPath field_;  // along the flight, in real mode
  GustResponseSeries gusts_;      // in real mode with turbulence, else calm
  instrument_models::EngineConstants engine_;
  instrument_models::PitotStaticPorts ports_;
  long long total_steps_ = 0;
  long long checkpoint_steps_ = 1;
  std::vector<State> checkpoints_;
  std::optional<double> exhausted_at_s_;
  State cursor_;
  long long last_query_steps_ = 0;
  bool fell_back_to_ideal_ = false;
};

}  // namespace gyropanel
