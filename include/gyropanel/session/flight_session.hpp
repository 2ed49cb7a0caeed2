#pragma once
// A loaded flight ready for replay: plan, profile, trajectory, and the panel's data at any time.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/real_instruments.hpp"
#include "gyropanel/model/trajectory.hpp"

namespace gyropanel::session {

inline constexpr const char* kBuiltinFlight = "flights/flight1.csv";

// What a layer above derives from a trajectory for display (the analysis views' series and
// thinned path), built off the UI thread by the builder it hands in. The session only carries
// it; the layer that built it reads it back (render/analysis_views.hpp's ViewData).
struct TrajectoryViews {
  virtual ~TrajectoryViews() = default;
};
using ViewsBuilder = std::function<std::shared_ptr<const TrajectoryViews>(const Trajectory&)>;

// How a flight's instruments are run: the model, settings given outside the file (put over
// the table's own) and what the pilot did with the knobs.
struct InstrumentSetup {
  InstrumentMode mode = InstrumentMode::Real;
  SettingsOverride settings;
  std::vector<PilotAction> actions;
};

// The instruments of a trajectory: its plan's settings under setup.settings. Costs one pass of
// the instruments' fixed step over the whole flight (about 50 ms for flight 1).
std::shared_ptr<RealInstruments> make_instruments(std::shared_ptr<const Trajectory> trajectory,
                                                  const InstrumentSetup& setup);

// The settings of `setup` that change the path itself (the command line's --wind, which replaces
// the table's wind lines), put into the plan before it is simulated: make_session and every
// re-simulation after an edit do it, so the flight keeps the command line's wind.
void apply_path_settings(FlightPlan& plan, const InstrumentSetup& setup);

struct FlightSession {
  std::string source;  // the path as given, or the built-in name
  std::shared_ptr<const Trajectory> trajectory;
  // The instruments the panel reads; readings_at moves a cursor, so the UI thread alone uses it.
  std::shared_ptr<RealInstruments> instruments;
  std::shared_ptr<const TrajectoryViews> views;  // the analysis views' data, once asked for
  bool preview = false;                          // a coarse trajectory; the full one follows

  const FlightPlan& plan() const { return trajectory->plan(); }
  const AircraftProfile& profile() const { return trajectory->profile(); }
  double duration_s() const { return trajectory->duration_s(); }
  // Start of maneuver n (1 ... N), and the index of the maneuver in progress at t.
  double maneuver_start_s(int n) const { return trajectory->start_time_s(n); }
};

// Builds the trajectory; fails (with a message) when it would need too many samples.
std::optional<FlightSession> make_session(FlightPlan plan, AircraftProfile profile, SimOptions options,
                                          std::string source, std::string* error,
                                          const InstrumentSetup& instruments = {});

// Reads a table from a file, or the built-in flight when path is a bundled name
// (e.g. "flights/flight1.csv") that does not exist as a file. Diagnostics go to *diagnostics.
std::optional<FlightPlan> read_flight(const std::string& path, std::vector<Diagnostic>* diagnostics);

// "SECONDS" or "MM:SS" (or "H:MM:SS"), fractions allowed: 90, 1:30, 01:30.5.
std::optional<double> parse_time(std::string_view text);
// "WxH", each from 16 to 16384.
std::optional<std::pair<int, int>> parse_size(std::string_view text);
// "FROM:TO:STEP" in seconds, STEP > 0, FROM <= TO.
struct FrameRange {
  double from_s, to_s, step_s;
};
std::optional<FrameRange> parse_frames(std::string_view text);

}  // namespace gyropanel::session
