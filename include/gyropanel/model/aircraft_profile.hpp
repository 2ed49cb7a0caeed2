#pragma once
// An aircraft profile (assets/aircraft/*.toml): gauge ranges, the RPM model and the fuel model.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/real_instrument_params.hpp"

namespace gyropanel {

// A profile lists 1 to kMaxTanks fuel tanks (the panel has a dial for each).
inline constexpr int kMaxTanks = 4;

struct SpeedArc {  // a coloured arc on the airspeed indicator
  double from_kt = 0.0;
  double to_kt = 0.0;
  enum class Colour { White, Green, Yellow, Red } colour = Colour::Green;
};

struct FuelTank {
  std::string name;
  double capacity_kg = 0.0;
  double initial_kg = 0.0;  // <= capacity_kg
};

struct AircraftProfile {
  std::string name;
  // False for a profile with `engine = "none"` (a glider): no [rpm] and no [fuel] tables,
  // RPM 0, no fuel flow, no tanks (rpm_idle = rpm_max = 0, burn 0, tanks empty).
  bool has_engine = true;

  // Gauge ranges (full-scale values of the dials).
  double airspeed_max_kt = 200.0;
  std::vector<SpeedArc> airspeed_arcs;
  double altimeter_max_ft = 20000.0;  // the ten-thousands pointer wraps above this anyway
  double vsi_max_fpm = 2000.0;
  double mach_max = 0.5;
  double rpm_max_dial = 3000.0;
  double oat_min_c = -60.0, oat_max_c = 40.0;
  double pressure_min_hpa = 200.0, pressure_max_hpa = 1050.0;

  // RPM follows true airspeed (the seed's section 5): idle at rest, rising linearly to
  // rpm_max at rpm_full_speed_kmh, and held there above it.
  double rpm_idle = 700.0;
  double rpm_max = 2700.0;
  double rpm_full_speed_kmh = 250.0;

  // Fuel burn grows with the square of true airspeed (the seed's section 6(e)):
  // burn = idle + (cruise - idle) * (TAS / cruise_speed)^2, drawn from all tanks in
  // proportion to the fuel each held at the start, so they run dry together.
  double burn_idle_kg_per_h = 8.0;
  double burn_cruise_kg_per_h = 30.0;
  double cruise_speed_kmh = 200.0;
  std::vector<FuelTank> tanks;

  // The airframe, engine and instrument constants of `--instruments real` (the optional
  // [instruments] table; every key optional, defaults a Cessna-172-class trainer).
  RealInstrumentParams instrument_params;

  double total_initial_fuel_kg() const {
    double f = 0.0;
    for (const auto& t : tanks) f += t.initial_kg;
    return f;
  }
};

// The profile that ships as assets/aircraft/default.toml, compiled in so that the program
// works from any directory: the bundled profile named "trainer".
const AircraftProfile& default_aircraft_profile();

struct ProfileReadResult {
  bool ok = false;
  AircraftProfile profile;
  std::vector<Diagnostic> diagnostics;
};

// The bundled profiles, compiled in, by name: "trainer" (assets/aircraft/default.toml, the
// default), "glider" (assets/aircraft/glider.toml) and "fast-trainer"
// (assets/aircraft/fast-trainer.toml), in that order.
inline constexpr std::string_view kDefaultAircraftName = "trainer";
std::vector<std::string_view> bundled_aircraft_names();
// The bundled profile called `name`; nothing for any other text.
const AircraftProfile* bundled_aircraft_profile(std::string_view name);
// A text that names no path ("glider", "gldier": no '/', '\\' or '.'), so that, when it is no
// bundled name and no file, it is reported as an unknown name rather than a missing file.
bool looks_like_aircraft_name(std::string_view text);
// "unknown aircraft 'gldier' (the bundled ones are trainer, glider, fast-trainer; anything else
// is a profile file); did you mean glider?": for a name that is no bundled profile and no file.
std::string unknown_aircraft_message(std::string_view name);

// `--aircraft NAME|FILE` and `#! aircraft = NAME|PATH`: a bundled name is that profile; any
// other text is a profile file, `relative_to` the folder a relative path is taken from ("" =
// the working directory). A missing file that looks like a name (looks_like_aircraft_name)
// gets unknown_aircraft_message and `not_found`; any other missing file the reader's
// "cannot open" error.
struct AircraftLookup {
  ProfileReadResult read;
  bool not_found = false;  // neither a bundled name nor an existing file
};
AircraftLookup find_aircraft_profile(std::string_view name_or_path, const std::string& relative_to = "");

// ---- the schema: each table's keys are written once, and the reader, the unknown-key check
// and the "missing table" message all follow that list ----

// What a number key accepts besides being finite.
struct KeyBound {
  enum class Kind { Any, Positive, NonNegative, Within } kind = Kind::Any;
  double lo = 0.0, hi = 0.0;  // Within: inclusive
  bool accepts(double v) const;
  std::string text() const;  // the end of "... must be ...": "> 0", ">= 0", "in 1 .. 180"
};

enum class KeyKind { Number, Text, Table, Tables };

// One key of a table whose values go into an `Into` (the profile, a tank, an arc, the
// instrument constants). Text, table and array keys have no field: their table's reader
// takes them by name (a tank's name must be unique, an arc's colour is one of four).
template <class Into>
struct ProfileKey {
  std::string_view name;
  KeyKind kind = KeyKind::Number;
  std::string_view what;  // the unit or the meaning, in the messages ("knots", "a string")
  KeyBound bound;
  double Into::*into = nullptr;  // a Number's field
  bool optional = false;
};

// The optional [instruments] table: one optional key per RealInstrumentParams field, named as
// the field, each with its accepted range (docs/instruments.md lists them).
std::span<const ProfileKey<RealInstrumentParams>> instrument_profile_keys();

ProfileReadResult read_aircraft_profile_text(std::string_view text, const std::string& file_name);
ProfileReadResult read_aircraft_profile_file(const std::string& path);

}  // namespace gyropanel
