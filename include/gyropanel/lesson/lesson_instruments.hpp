#pragma once
// The instruments a lesson names (render --instrument's names), what each one's reading is
// in the one readings type, its unit and the tolerance a question on it gets by default.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/instrument_readings.hpp"

namespace gyropanel::lesson {

enum class Dial {
  Airspeed,
  Altimeter,
  Vsi,
  Compass,
  HeadingIndicator,
  Attitude,
  TurnSlip,
  Rpm,
  Fuel,
  Temperature,
  Mach,
  Pressure,
};

// A dial and, for the attitude indicator and the turn-and-slip, which of its readings.
enum class Part { Main, Bank, Pitch, TurnRate, Ball };

struct LessonInstrument {
  Dial dial = Dial::Airspeed;
  Part part = Part::Main;
  bool operator==(const LessonInstrument&) const = default;
};

const char* dial_name(Dial dial);  // "airspeed", "heading-indicator", ...
std::optional<Dial> parse_dial(std::string_view name);
std::vector<std::string> dial_names();
// The readings a dial has beyond its main one ("bank", "pitch"; "turn", "ball"); empty: one.
std::vector<std::string> part_names(Dial dial);
// The dial's reading named `part` ("" = its first one); nullopt if it has no such reading.
std::optional<LessonInstrument> instrument_with_part(Dial dial, std::string_view part);
const char* part_name(Part part);  // "", "bank", "pitch", "turn", "ball"

// Whether a question can ask for its value (the pressure bar is a cover-only instrument).
bool is_readable(LessonInstrument instrument);
// "the altimeter", "the attitude indicator's bank" (for the default question texts).
std::string instrument_phrase(LessonInstrument instrument);
const char* unit_of(LessonInstrument instrument);  // "kt", "ft", "fpm", "deg", "deg/s", ...
bool is_heading(LessonInstrument instrument);      // compared on the circle
// The tolerance a question gets when it gives none (the practical test standards' where they
// have one: 100 ft, 10 kt, 5 deg of bank, 10 deg of heading).
double default_tolerance(LessonInstrument instrument);
// The trace column that gives the reading ("altimeter_ft", "ai_roll_deg", ...).
const char* trace_column(LessonInstrument instrument);
// The instrument's indicated value in the readings, as trace gives it.
double indicated_value(LessonInstrument instrument, const RealReadings& readings);

}  // namespace gyropanel::lesson
