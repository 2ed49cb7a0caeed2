#pragma once
// The environment of a flight for the `real` instrument mode: where it starts, the weather
// of the day, the magnetic field, the altimeter setting and the failures an instructor sets.
// A default-constructed FlightEnvironment is the seed's world: a field at sea level at the
// default place (z is height above it), a standard day, the altimeter set to 1013.25 hPa, no
// failures.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/magnetic_field.hpp"
#include "gyropanel/model/wind.hpp"

namespace gyropanel {

enum class FailureKind { Vacuum, Pitot, Static, Electrical };
inline constexpr int kFailureKindCount = 4;

// "vacuum", "pitot", "static", "electrical".
const char* failure_name(FailureKind kind);
std::optional<FailureKind> parse_failure_name(std::string_view name);  // exact, lower case

struct Failure {
  FailureKind kind = FailureKind::Vacuum;
  double from_s = 0.0;  // flight time from which it is active (and stays active)
  bool operator==(const Failure&) const = default;
};

// "NAME@SECONDS", the form of `--fail`; nothing (and *error says why) when it is not one.
std::optional<Failure> parse_failure_spec(std::string_view text, std::string* error = nullptr);

// Active failures as a bit set: bit (1 << int(kind)).
using FailureMask = unsigned;
inline constexpr FailureMask failure_bit(FailureKind k) { return FailureMask(1) << int(k); }
// Names of the set bits joined by ';' in the order vacuum, pitot, static, electrical; "" if none.
std::string failure_list_text(FailureMask mask);

inline constexpr double kDefaultOriginLatDeg = 52.0;
inline constexpr double kDefaultOriginLonDeg = 0.0;

struct FlightEnvironment {
  // Origin: where the flight starts; z of the trajectory is height above this field. Without
  // one a flight starts at the default place: 52 N 0 E, in the east of England, at sea level,
  // where the dip is about 67 deg and the compass shows the turning and acceleration errors
  // the textbooks describe.
  double origin_lat_deg = kDefaultOriginLatDeg;  // + north
  double origin_lon_deg = kDefaultOriginLonDeg;  // + east
  double field_elevation_m = 0.0;                // above mean sea level

  double qnh_hpa = 1013.25;             // sea-level pressure of the day
  double isa_dev_c = 0.0;               // temperature deviation from the ISA, every height
  std::optional<double> kollsman_hpa;   // altimeter setting at the start; absent = the QNH
  std::optional<double> variation_deg;  // east +; magnetic = true - variation; absent = model
  std::optional<double> dip_deg;        // + field points down (north); absent = model

  std::vector<Failure> failures;
  std::vector<WindLayer> wind;   // none = calm; one without an altitude, or layers (wind.hpp)
  std::string turbulence;        // "" or none, light, moderate, severe (turbulence.hpp)
  double turbulence_seed = 0.0;  // a whole number, 0 .. 2^53
  bool operator==(const FlightEnvironment&) const = default;
};

// The magnetic field at the origin (at the field's elevation) on a decimal year, from the World
// Magnetic Model 2025 (magnetic_field.hpp); the real instruments take it along the flight
// (magnetic_field_path.hpp).
MagneticElements origin_magnetic_field(const FlightEnvironment& env, double year);

// The values the instruments start with: the explicit one when given, else the model's at the
// origin on that year / the QNH.
double effective_variation_deg(const FlightEnvironment& env, double year);
double effective_dip_deg(const FlightEnvironment& env, double year);
double effective_kollsman_hpa(const FlightEnvironment& env);

// Failures of `env` active at flight time t.
FailureMask active_failures(const FlightEnvironment& env, double t_s);

// The flight's settings, one enum for all of them: the `#!` keys of a table file (in the
// order they are written), the fields validate_environment names and the command line's
// options. setting_key_table() says each one's name, kind and accepted range.
enum class SettingKey {
  OriginLat,
  OriginLon,
  FieldElevation,
  StartTime,
  Qnh,
  IsaDev,
  Kollsman,
  Variation,
  Dip,
  Fail,
  Track,
  Aircraft,
  Wind,
  Turbulence,
  TurbulenceSeed,
};
inline constexpr int kSettingKeyCount = 15;

enum class SettingKind {
  Number,          // a FlightEnvironment double; absent = its default
  OptionalNumber,  // a FlightEnvironment std::optional<double>; absent = derived
  Time,            // a UTC time (FlightSettings::start_time_unix_ms)
  Failures,        // NAME@SECONDS, one line per failure
  Text,            // the rest of the line (track, aircraft; FlightEnvironment::turbulence)
  Wind,            // FROM_DEG@KT[@ALT_FT], one line per layer (FlightEnvironment::wind)
};

struct SettingKeyInfo {
  SettingKey key;
  const char* name;  // the file's key: "origin_lat_deg"
  SettingKind kind;
  double lo, hi;                                // accepted values, inclusive (a failure's time: from lo)
  const char* what;                             // in the messages: "latitude"
  const char* unit;                             // after a value in the messages: " deg"
  const char* option;                           // the command line's option: "origin", "qnh", ...
  const char* help;                             // what it means and its unit, for the editor
  double FlightEnvironment::*number = nullptr;  // Number
  std::optional<double> FlightEnvironment::*optional = nullptr;  // OptionalNumber
};

// In SettingKey's order.
const std::array<SettingKeyInfo, kSettingKeyCount>& setting_key_table();
const SettingKeyInfo& setting_key_info(SettingKey key);

// A problem with one setting. `field` names it so that a caller that knows where each
// setting was written can turn it into FILE:LINE:COL; `index` is the failure's position in
// env.failures for SettingKey::Fail (env.wind for SettingKey::Wind), else -1.
const char* environment_field_name(SettingKey field);  // the option's name: "origin", "qnh", ...

struct EnvironmentProblem {
  SettingKey field = SettingKey::OriginLat;
  int index = -1;
  Severity severity = Severity::Error;
  std::string message;
};

// Accepted ranges (setting_key_table(); errors outside them): latitude [-90, 90], longitude [-180, 180], field
// elevation [-500, 9000] m, QNH [850, 1100] hPa, ISA deviation [-80, 60] C, Kollsman
// [948, 1050] hPa (28.00-31.00 inHg, a real altimeter's setting window), variation
// [-180, 180], dip [-90, 90], failure time finite and >= 0; every number finite. Warnings:
// a QNH outside the Kollsman window when no setting is given (the altimeter cannot be set
// to it), the same failure given twice (the earlier one counts).
std::vector<EnvironmentProblem> validate_environment(const FlightEnvironment& env);

}  // namespace gyropanel
