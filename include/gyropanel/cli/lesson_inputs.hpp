#pragma once
// A lesson where a flight goes: `simulate`, `trace`, `export` and `render` take a lesson (a
// .toml path, docs/lessons.md) and fly its flight with the lesson's settings, failures and
// instrument model. The command line's options go over the lesson's as they go over a
// table's own.
#include <optional>
#include <string>

#include "gyropanel/cli/cli.hpp"
#include "gyropanel/lesson/lesson.hpp"
#include "gyropanel/model/real_instruments.hpp"

namespace gyropanel::cli {

struct FlightInputs {
  LoadedInputs inputs;                   // for a lesson: the table's settings with the lesson's over them
  std::optional<lesson::Lesson> lesson;  // set when the path named a lesson
};

// The flight table at `path`, or the flight of the lesson at `path` (lesson::is_lesson_path),
// and the aircraft profile. Every message is printed (FILE:LINE:COL: error: ...); nothing is
// returned when there was an error.
std::optional<FlightInputs> load_flight_or_lesson(const std::string& path, const std::string& aircraft_path);

// The instrument model to fly: the command line's, except that a lesson's `instruments`
// stands unless the command line asks for ideal (--instruments defaults to real, so real
// cannot be told from no option at all).
InstrumentMode instrument_mode_for(InstrumentMode command_line, const FlightInputs& inputs);

}  // namespace gyropanel::cli
