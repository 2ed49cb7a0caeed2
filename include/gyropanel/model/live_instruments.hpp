#pragma once
// The real instruments on a flight that is being flown: the point-mass aircraft's state given
// step by step instead of a table's trajectory. What the fly mode's panel reads. Each step is
// the replay's own (instrument_step.hpp: the same models in the same order, bit for bit on the
// same inputs); the inputs are made from the states given: the flight path's rates (turn rate,
// accelerations) are the differences of the states, the engine gives the power of the pilot's
// throttle (so the RPM is the propeller's, engine.hpp's propeller_at, the one whose thrust
// the aircraft flies on), and with `#! turbulence` the gusts (turbulence.hpp) and the
// aircraft's answer to them (turbulence_response.hpp) are stepped with the flight.
#include <cstdint>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/instrument_models/engine.hpp"
#include "gyropanel/model/instrument_models/instrument_state.hpp"
#include "gyropanel/model/instrument_models/pitot_static.hpp"
#include "gyropanel/model/instrument_readings.hpp"
#include "gyropanel/model/instrument_step.hpp"
#include "gyropanel/model/point_mass.hpp"
#include "gyropanel/model/real_air_data.hpp"
#include "gyropanel/model/real_environment.hpp"
#include "gyropanel/model/turbulence.hpp"
#include "gyropanel/model/turbulence_response.hpp"

namespace gyropanel {

class LiveInstruments {
 public:
  // The instruments settled on the aircraft at `start` (flight time start_offset_s of a
  // flight in `environment`: its failures keep their flight times).
  LiveInstruments(const AircraftProfile& profile, FlightEnvironment environment, double start_offset_s,
                  const PointMassState& start);
  // The same aircraft, its instruments carrying on from `carried` (the replay's at that instant:
  // the fuel burnt, the gyros' drift and precession, the knobs' settings).
  LiveInstruments(const AircraftProfile& profile, FlightEnvironment environment, double start_offset_s,
                  const PointMassState& start, const instrument_models::InstrumentState& carried);
  // The instruments in `state` at the instant `at` (the replay's, say: they carry on from it).
  LiveInstruments(const AircraftProfile& profile, FlightEnvironment environment,
                  const instrument_models::InstrumentState& state, const instrument_models::FlightInputs& at);

  // The aircraft is at `now`, params.step_s after the state given last: one step of every model.
  void step(const PointMassState& now);
  // One step to the instant `in` given whole (gusts, air and field included): the step the
  // replay's instruments take on the same inputs.
  void step(const instrument_models::FlightInputs& in);
  double step_s() const { return params_.step_s; }
  RealReadings readings() const;
  const instrument_models::InstrumentState& state() const { return state_; }

 private:
  instrument_models::FlightInputs inputs_of(const PointMassState& now, const PointMassState& before, double dt_s) const;
  instrument_models::InstrumentConstants constants() const;
  void step_gusts(const PointMassState& now);

  AircraftProfile profile_;
  RealInstrumentParams params_;
  FlightEnvironment env_;
  double start_offset_s_ = 0.0;
  air::DayAtmosphere day_;
  double variation_deg_ = 0.0, dip_deg_ = 0.0;
  instrument_models::EngineConstants engine_;
  instrument_models::PitotStaticPorts ports_;
  instrument_models::InstrumentState state_;
  PointMassState last_;
  instrument_models::FlightInputs last_inputs_;
  TurbulenceLevel turbulence_ = TurbulenceLevel::None;
  long long gust_k_ = 0;  // the gusts' step (0 at the start)
  Gust gust_;
  GustResponse gust_response_;
};

}  // namespace gyropanel
