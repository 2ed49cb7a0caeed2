#pragma once
// A flown path (model/fly_schedule.hpp) recorded as a maneuver table: the path's samples as
// fixes on the WGS84 ellipsoid about the flight's origin, fitted with the import's fit at a
// tolerance of its own (there is no GPS noise), written as table text and read back. The
// flight's settings are kept; the origin, field elevation and start time are where and when
// the flown path starts (a table starts at its origin, at height 0).
#include <string>
#include <vector>

#include "gyropanel/interop/track_fit.hpp"
#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/fly_schedule.hpp"

namespace gyropanel::interop {

// 5 m and 3 m: the default of `gyropanel fly` and the window's recording.
inline constexpr FitTolerance kFlownTolerance{5.0, 3.0};

struct FlownTable {
  bool ok = false;                      // false: the table did not read back (diagnostics say why)
  std::vector<Diagnostic> diagnostics;  // the read-back's
  std::string table_text;
  FlightPlan plan;              // the table as it reads back
  std::vector<LocalFix> fixes;  // the flown samples in the table's frame
  FitDeviation deviation;       // of `plan` from `fixes`, flown with the exact scheme
};

// `settings` are those of the flight flown in (its origin, field elevation and start time say
// where the path's x, y, z and t = 0 are); `start_offset_s` is the flight time the path starts
// at (failures before it are dropped, later ones move with it). `table_name` names the table in
// read-back messages; `comment` is its first comment line.
FlownTable record_flown_table(const FlownPath& path, const FlightSettings& settings, double start_offset_s,
                              const FitTolerance& tolerance, const std::string& table_name, const std::string& comment);

}  // namespace gyropanel::interop
