#pragma once
// What `trace` and `export` share: the flight loaded, checked and simulated with its
// instruments, and the trace's CSV columns (the export's CSV is these plus the position on
// the Earth), one table of them (interop/sample_columns.hpp).
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/interop/export_flight.hpp"
#include "gyropanel/interop/sample_columns.hpp"
#include "gyropanel/model/instrument_readings.hpp"
#include "gyropanel/model/trajectory.hpp"
#include "gyropanel/model/turbulence.hpp"

namespace gyropanel::cli {

struct SimulatedFlight {
  FlightSettings settings;  // the table's, with the command line's options over them
  std::shared_ptr<const Trajectory> trajectory;
  std::unique_ptr<RealInstruments> instruments;  // its own fixed step: readings do not depend on the sampling
  GustSeries gusts;                              // the turbulence's, at the instruments' step; calm without
};

// One line of trace (and of the CSV export) at a flight time: the flight's state, the seed's
// ideal readings (the first columns, in both modes) and the readings in the chosen mode.
struct TraceSample {
  FlightState state;
  RealReadings ideal;
  RealReadings shown;
  interop::GeoSample geo;  // the CSV export's position on the Earth (trace leaves it out)
  Gust gust;               // the turbulence at the sample's instrument step
};
using TraceColumn = interop::Column<TraceSample>;

// The trace's columns, in the order of the command-line contract.
std::span<const TraceColumn> trace_columns();
// What the CSV export adds after them: latitude_deg, longitude_deg, altitude_msl_m.
std::span<const TraceColumn> geo_columns();

// The trace's header and one row of it, without the line break.
std::string trace_header();
std::string trace_row(const TraceSample& sample);

// The sample at t_s (geo left zero). Moves the instruments' cursor: one thread only.
TraceSample trace_sample(const SimulatedFlight& flight, double t_s);

// Reads the flight and the aircraft, puts the options over the table's settings and
// simulates, or prints why not (prefixed "gyropanel COMMAND: ") and sets `exit_status`.
std::optional<SimulatedFlight> simulate_for(const std::string& command, const std::string& flight_path,
                                            const SimulationFlags& sim, const EnvironmentFlags& environment,
                                            int& exit_status);

// More rows than this are refused (a usage error naming the interval).
inline constexpr long long kMaxTraceRows = 10'000'000;

}  // namespace gyropanel::cli
