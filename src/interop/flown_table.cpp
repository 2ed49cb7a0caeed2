// A flown path recorded as a maneuver table (flown_table.hpp).
#include "gyropanel/interop/flown_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gyropanel/interop/flown_fit_adapter.hpp"
#include "gyropanel/interop/local_frame.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/table_writer.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop {
namespace {

std::vector<Fix> fixes_of(const FlownPath& path, const FlightSettings& settings, double start_offset_s) {
  const FlightEnvironment& env = settings.environment;
  const LocalFrame frame(env.origin_lat_deg, env.origin_lon_deg);
  const double start_ms = double(settings.start_or_default_unix_ms()) + start_offset_s * 1000.0;
  std::vector<Fix> fixes;
  fixes.reserve(path.samples.size());
  for (std::size_t i = 0; i < path.samples.size(); ++i) {
    const PointMassState& s = path.samples[i];
    const GeoPoint g = frame.to_geo(s.position_m.x, s.position_m.y);
    fixes.push_back(Fix{std::llround(start_ms + s.t_s * 1000.0), g.lat_deg, g.lon_deg,
                        env.field_elevation_m + s.position_m.z, int(i + 1)});
  }
  return fixes;
}

// The flight's settings, at the place and time of the fit's first fix. A flight that starts at its
// origin keeps the origin as written: the round trip through the local frame would write
// 51.99999999999999 for 52.
FlightSettings kept_settings(const FlightSettings& flown_in, const FlightSettings& fitted, double start_offset_s,
                             bool starts_at_origin) {
  FlightSettings s = flown_in;
  if (!starts_at_origin) {
    s.environment.origin_lat_deg = fitted.environment.origin_lat_deg;
    s.environment.origin_lon_deg = fitted.environment.origin_lon_deg;
  }
  s.environment.field_elevation_m = fitted.environment.field_elevation_m;
  // A start time only when the flight flown had one (the fit's is the default date's, 2000-01-01).
  if (flown_in.start_time_unix_ms) s.start_time_unix_ms = fitted.start_time_unix_ms;
  s.track.clear();
  for (Failure& f : s.environment.failures) f.from_s = std::max(0.0, f.from_s - start_offset_s);
  return s;
}

// The note of the maneuver from row a to row b, in the air (the fit's own notes take a start at
// height 0 for the ground): "climb, right turn 90°, speeding up".
std::string flown_note(const Maneuver& a, const Maneuver& b) {
  const double climb_mps = 0.5 * (a.v_vert_mps + b.v_vert_mps);
  std::string note = climb_mps > 0.5 ? "climb" : climb_mps < -0.5 ? "descent" : "level";
  const double turn_deg = b.heading_deg - a.heading_deg;
  char turn[64];
  std::snprintf(turn, sizeof turn, ", %s turn %.0f°", turn_deg > 0 ? "right" : "left", std::abs(turn_deg));
  note += std::abs(turn_deg) >= 10.0 ? std::string(turn) : std::string(", straight");
  const double dv_kmh = units::mps_to_kmh(b.v_hor_mps - a.v_hor_mps);
  if (std::abs(dv_kmh) >= 20.0) note += dv_kmh > 0 ? ", speeding up" : ", slowing down";
  return note;
}

void note_rows(FlightPlan& plan) {
  for (std::size_t i = 0; i < plan.maneuvers.size(); ++i)
    plan.maneuvers[i].note = i == 0 ? "start of the flight" : flown_note(plan.maneuvers[i - 1], plan.maneuvers[i]);
}

}  // namespace

FlownTable record_flown_table(const FlownPath& path, const FlightSettings& settings, double start_offset_s,
                              const FitTolerance& tolerance, const std::string& table_name,
                              const std::string& comment) {
  FlownTable r;
  TrackFit fit = fit_flown_fixes(fixes_of(path, settings, start_offset_s), tolerance);
  const bool starts_at_origin = !path.samples.empty() && std::abs(path.samples.front().position_m.x) < 1e-6 &&
                                std::abs(path.samples.front().position_m.y) < 1e-6;
  fit.plan.settings = kept_settings(settings, fit.plan.settings, start_offset_s, starts_at_origin);
  note_rows(fit.plan);
  // As the import: durations to 5 decimals of a minute, more only when a fix needs them.
  for (const int decimals : {kDurationDecimals, kDurationDecimals + 2, kExactDurations}) {
    r.table_text = format_table_text(fit.plan, {comment}, decimals);
    TableReadResult back = read_table_text(r.table_text, table_name);
    if (!back.plan) {
      r.diagnostics = std::move(back.diagnostics);
      return r;
    }
    r.plan = std::move(*back.plan);
    r.deviation = measure_deviation(r.plan, fit.fixes, tolerance);
    if (r.deviation.fixes_outside == 0) break;
  }
  r.fixes = std::move(fit.fixes);
  r.ok = true;
  return r;
}

}  // namespace gyropanel::interop
