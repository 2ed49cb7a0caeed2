#pragma once
// The real instruments (real_instruments.hpp's models, in the same order) on a flight that is
// being flown: the point-mass aircraft's state given step by step instead of a table's
// trajectory. What the fly mode's panel reads. One fixed step of params.step_s (0.05 s); the
// flight path's rates (turn rate, accelerations) are the differences of the states given.
#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/instrument_models/engine.hpp"
#include "gyropanel/model/instrument_models/instrument_state.hpp"
#include "gyropanel/model/instrument_models/pitot_static.hpp"
#include "gyropanel/model/instrument_readings.hpp"
#include "gyropanel/model/point_mass.hpp"
#include "gyropanel/model/real_air_data.hpp"
#include "gyropanel/model/real_environment.hpp"

namespace gyropanel {

class LiveInstruments {
 public:
  // The instruments settled on the aircraft at `start` (flight time start_offset_s of a
  // flight in `environment`: its failures keep their flight times).
  LiveInstruments(const AircraftProfile& profile, FlightEnvironment environment, double start_offset_s,
                  const PointMassState& start);

  // The aircraft is at `now`, params.step_s after the state given last: one step of every model.
  void step(const PointMassState& now);
  double step_s() const { return params_.step_s; }
  RealReadings readings() const;

 private:
  instrument_models::FlightInputs inputs_of(const PointMassState& now, const PointMassState& before, double dt_s) const;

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
};

}  // namespace gyropanel
