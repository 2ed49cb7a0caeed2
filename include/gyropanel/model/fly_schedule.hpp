#pragma once
// A flight flown from a control schedule: the CSV `t_s,aileron,elevator,throttle` that
// `gyropanel fly --controls` reads (each row held until the next, the flight ending at the last
// row's time), flown by the point-mass aircraft and sampled every 0.1 s (docs/flying.md).
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/point_mass.hpp"

namespace gyropanel {

struct ControlRow {
  double t_s = 0.0;
  FlyControls controls;
  int line = 0;
};

struct ControlSchedule {
  std::vector<ControlRow> rows;  // the first at t = 0, times strictly increasing, two or more
};

// The longest flight a schedule may ask for (6 hours).
inline constexpr double kMaxFlySeconds = 6.0 * 3600.0;

struct ControlReadResult {
  bool ok = false;
  ControlSchedule schedule;
  std::vector<Diagnostic> diagnostics;  // FILE:LINE:COL: error: ...
};
ControlReadResult read_control_schedule_text(std::string_view text, const std::string& file_name);
ControlReadResult read_control_schedule_file(const std::string& path);

// The flown path's sampling interval.
inline constexpr double kFlownSampleS = 0.1;

struct FlownPath {
  std::vector<PointMassState> samples;  // at 0, 0.1, 0.2 ... s, and at the flight's end
  int stalled_samples = 0;
};

// Flies `schedule` from `start`: a row's controls take effect at the model step nearest its
// time. The samples' t_s count from the start (0).
FlownPath fly_schedule(const PointMassAircraft& aircraft, const PointMassState& start, const ControlSchedule& schedule,
                       double field_elevation_m);

}  // namespace gyropanel
