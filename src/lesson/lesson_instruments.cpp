// The lesson's instrument names, units and default tolerances, one row a reading.
#include "gyropanel/lesson/lesson_instruments.hpp"

#include <array>

namespace gyropanel::lesson {
namespace {

struct DialRow {
  Dial dial;
  const char* name;
  const char* phrase;
};
constexpr std::array<DialRow, 12> kDials{{
    {Dial::Airspeed, "airspeed", "the airspeed indicator"},
    {Dial::Altimeter, "altimeter", "the altimeter"},
    {Dial::Vsi, "vsi", "the vertical speed indicator"},
    {Dial::Compass, "compass", "the magnetic compass"},
    {Dial::HeadingIndicator, "heading-indicator", "the heading indicator"},
    {Dial::Attitude, "attitude", "the attitude indicator"},
    {Dial::TurnSlip, "turn-slip", "the turn coordinator"},
    {Dial::Rpm, "rpm", "the tachometer"},
    {Dial::Fuel, "fuel", "the fuel gauges"},
    {Dial::Temperature, "temperature", "the outside air temperature gauge"},
    {Dial::Mach, "mach", "the Mach meter"},
    {Dial::Pressure, "pressure", "the pressure bar"},
}};

// A reading: its unit, the tolerance it gets by default, and its value in the readings.
struct ReadingRow {
  LessonInstrument instrument;
  const char* unit;
  double default_tolerance;
  double (*value)(const RealReadings&);
  const char* what;          // the reading, for the question text ("" = the dial's one reading)
  const char* trace_column;  // the trace column that gives the same value
};
const std::array<ReadingRow, 13> kReadings{{
    {{Dial::Airspeed, Part::Main}, "kt", 10.0, [](const RealReadings& r) { return r.ias_kt; }, "", "ias_kt"},
    {{Dial::Altimeter, Part::Main},
     "ft",
     100.0,
     [](const RealReadings& r) { return r.altimeter_ft; },
     "",
     "altimeter_ft"},
    {{Dial::Vsi, Part::Main}, "fpm", 100.0, [](const RealReadings& r) { return r.vsi_ind_fpm; }, "", "vsi_ind_fpm"},
    {{Dial::Compass, Part::Main},
     "deg",
     10.0,
     [](const RealReadings& r) { return r.compass_ind_deg; },
     "",
     "compass_ind_deg"},
    {{Dial::HeadingIndicator, Part::Main},
     "deg",
     10.0,
     [](const RealReadings& r) { return r.heading_ind_deg; },
     "",
     "heading_ind_deg"},
    {{Dial::Attitude, Part::Bank},
     "deg",
     5.0,
     [](const RealReadings& r) { return r.ai_roll_deg; },
     "bank",
     "ai_roll_deg"},
    {{Dial::Attitude, Part::Pitch},
     "deg",
     5.0,
     [](const RealReadings& r) { return r.ai_pitch_deg; },
     "pitch",
     "ai_pitch_deg"},
    {{Dial::TurnSlip, Part::TurnRate},
     "deg/s",
     0.5,
     [](const RealReadings& r) { return r.turn_ind_dps; },
     "turn rate",
     "turn_ind_dps"},
    {{Dial::TurnSlip, Part::Ball}, "ball", 0.25, [](const RealReadings& r) { return r.ball_ind; }, "ball", "ball_ind"},
    {{Dial::Rpm, Part::Main}, "rpm", 100.0, [](const RealReadings& r) { return r.rpm_ind; }, "", "rpm_ind"},
    {{Dial::Fuel, Part::Main}, "kg", 5.0, [](const RealReadings& r) { return r.fuel_ind_kg; }, "", "fuel_ind_kg"},
    {{Dial::Temperature, Part::Main}, "degC", 2.0, [](const RealReadings& r) { return r.oat_ind_c; }, "", "oat_ind_c"},
    {{Dial::Mach, Part::Main}, "mach", 0.02, [](const RealReadings& r) { return r.mach; }, "", "mach"},
}};

const ReadingRow* reading_row(LessonInstrument instrument) {
  for (const ReadingRow& row : kReadings)
    if (row.instrument == instrument) return &row;
  return nullptr;
}

}  // namespace

const char* dial_name(Dial dial) {
  for (const DialRow& row : kDials)
    if (row.dial == dial) return row.name;
  return "?";
}

std::optional<Dial> parse_dial(std::string_view name) {
  for (const DialRow& row : kDials)
    if (name == row.name) return row.dial;
  return std::nullopt;
}

std::vector<std::string> dial_names() {
  std::vector<std::string> names;
  for (const DialRow& row : kDials) names.emplace_back(row.name);
  return names;
}

const char* part_name(Part part) {
  switch (part) {
    case Part::Main: return "";
    case Part::Bank: return "bank";
    case Part::Pitch: return "pitch";
    case Part::TurnRate: return "turn";
    case Part::Ball: return "ball";
  }
  return "";
}

std::vector<std::string> part_names(Dial dial) {
  if (dial == Dial::Attitude) return {"bank", "pitch"};
  if (dial == Dial::TurnSlip) return {"turn", "ball"};
  return {};
}

std::optional<LessonInstrument> instrument_with_part(Dial dial, std::string_view part) {
  const std::vector<std::string> parts = part_names(dial);
  if (parts.empty())
    return part.empty() ? std::optional<LessonInstrument>(LessonInstrument{dial, Part::Main}) : std::nullopt;
  const std::string_view wanted = part.empty() ? std::string_view(parts.front()) : part;
  for (Part p : {Part::Bank, Part::Pitch, Part::TurnRate, Part::Ball})
    if (wanted == part_name(p) && reading_row({dial, p})) return LessonInstrument{dial, p};
  return std::nullopt;
}

bool is_readable(LessonInstrument instrument) { return reading_row(instrument) != nullptr; }

std::string instrument_phrase(LessonInstrument instrument) {
  std::string phrase = "?";
  for (const DialRow& row : kDials)
    if (row.dial == instrument.dial) phrase = row.phrase;
  const ReadingRow* row = reading_row(instrument);
  if (row && *row->what) phrase += std::string("'s ") + row->what;
  return phrase;
}

const char* unit_of(LessonInstrument instrument) {
  const ReadingRow* row = reading_row(instrument);
  return row ? row->unit : "";
}

bool is_heading(LessonInstrument instrument) {
  return instrument.dial == Dial::Compass || instrument.dial == Dial::HeadingIndicator;
}

double default_tolerance(LessonInstrument instrument) {
  const ReadingRow* row = reading_row(instrument);
  return row ? row->default_tolerance : 0.0;
}

const char* trace_column(LessonInstrument instrument) {
  const ReadingRow* row = reading_row(instrument);
  return row ? row->trace_column : "";
}

double indicated_value(LessonInstrument instrument, const RealReadings& readings) {
  const ReadingRow* row = reading_row(instrument);
  return row ? row->value(readings) : 0.0;
}

}  // namespace gyropanel::lesson
