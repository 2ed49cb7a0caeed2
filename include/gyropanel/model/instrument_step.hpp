#pragma once
// One step of the real instruments, and their readings, over the flight's inputs of an instant:
// the one step the replay's instruments (real_instruments.hpp, over a table's trajectory) and
// the fly mode's (live_instruments.hpp, over the point-mass aircraft being flown) both take.
// The models run in the order real_instruments.cpp describes; the inputs carry the gusts'
// response (turbulence_response.hpp) and, while the aircraft is flown, the pilot's throttle.
#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/instrument_models/engine.hpp"
#include "gyropanel/model/instrument_models/frames.hpp"
#include "gyropanel/model/instrument_models/instrument_state.hpp"
#include "gyropanel/model/instrument_models/pitot_static.hpp"
#include "gyropanel/model/instrument_readings.hpp"
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel::instrument_models {

// What stays the same through a flight: the constants and the blocked ports.
struct InstrumentConstants {
  const RealInstrumentParams& params;
  const EngineConstants& engine;
  const PitotStaticPorts& ports;
  const AircraftProfile& profile;
  double origin_lat_deg = 0.0;
};

// The bank and pitch the gusts disturb (the given ones, exactly, without turbulence).
double gusted_bank_deg(const FlightInputs& in, double bank_deg);
double gusted_pitch_deg(const FlightInputs& in);
// The pitot sees the true airspeed plus the longitudinal gust.
AirDataInputs air_data(const FlightInputs& in);
FlightPathInputs flight_path(const FlightInputs& in, double bank_deg);
EngineInputs engine_inputs(const FlightInputs& in, const Frames& fr);

// The instruments settled on the aircraft at the first instant `in`; the compass on
// `compass_frames` (the replay's: the aircraft at rest before the flight; a flight taken over
// in the air: its own). The pilot's actions are the caller's.
InstrumentState start_instruments(const InstrumentConstants& c, const FlightInputs& in, const Frames& compass_frames,
                                  bool throttle_open_from_start);
// The step of dt_s from t_from_s, with the inputs of its end (the pilot's actions of the step
// applied before it by the caller).
void step_instruments(InstrumentState& s, const InstrumentConstants& c, const FlightInputs& in, double t_from_s,
                      double dt_s);
// What the instruments read at the instant `in`, in state s.
RealReadings read_instruments(const InstrumentState& s, const InstrumentConstants& c, const FlightInputs& in);

}  // namespace gyropanel::instrument_models
