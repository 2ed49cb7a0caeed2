// The environment of a flight: failures, the field at the origin, validation (real_environment.hpp).
#include "gyropanel/model/real_environment.hpp"

#include <charconv>
#include <cmath>

#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/turbulence.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel {
namespace {

constexpr FailureKind kAllFailures[kFailureKindCount] = {FailureKind::Vacuum, FailureKind::Pitot, FailureKind::Static,
                                                         FailureKind::Electrical};

}  // namespace

const char* failure_name(FailureKind kind) {
  switch (kind) {
    case FailureKind::Vacuum: return "vacuum";
    case FailureKind::Pitot: return "pitot";
    case FailureKind::Static: return "static";
    case FailureKind::Electrical: return "electrical";
  }
  return "?";
}

std::optional<FailureKind> parse_failure_name(std::string_view name) {
  for (FailureKind k : kAllFailures)
    if (name == failure_name(k)) return k;
  return std::nullopt;
}

std::optional<Failure> parse_failure_spec(std::string_view text, std::string* error) {
  const auto fail = [&](std::string why) -> std::optional<Failure> {
    if (error) *error = std::move(why);
    return std::nullopt;
  };
  const std::size_t at = text.find('@');
  if (at == std::string_view::npos) return fail("expected NAME@SECONDS, e.g. vacuum@600");
  const std::string_view name = text.substr(0, at);
  const std::string_view time = text.substr(at + 1);
  const auto kind = parse_failure_name(name);
  if (!kind) {
    std::string why = "unknown failure '";
    why.append(name).append("' (vacuum, pitot, static or electrical)");
    return fail(std::move(why));
  }
  double t = 0.0;
  const auto [end, ec] = std::from_chars(time.data(), time.data() + time.size(), t);
  if (ec != std::errc() || end != time.data() + time.size() || time.empty()) {
    std::string why = "'";
    why.append(time).append("' is not a number of seconds");
    return fail(std::move(why));
  }
  if (!std::isfinite(t) || t < 0.0) return fail("the failure time must be 0 or more seconds");
  return Failure{*kind, t};
}

std::string failure_list_text(FailureMask mask) {
  std::string s;
  for (FailureKind k : kAllFailures) {
    if (!(mask & failure_bit(k))) continue;
    if (!s.empty()) s += ';';
    s += failure_name(k);
  }
  return s;
}

MagneticElements origin_magnetic_field(const FlightEnvironment& env, double year) {
  return wmm2025().at(env.origin_lat_deg, env.origin_lon_deg, env.field_elevation_m, year);
}

double effective_variation_deg(const FlightEnvironment& env, double year) {
  return env.variation_deg ? *env.variation_deg : origin_magnetic_field(env, year).declination_deg;
}
double effective_dip_deg(const FlightEnvironment& env, double year) {
  return env.dip_deg ? *env.dip_deg : origin_magnetic_field(env, year).inclination_deg;
}
double effective_kollsman_hpa(const FlightEnvironment& env) {
  return env.kollsman_hpa ? *env.kollsman_hpa : env.qnh_hpa;
}

FailureMask active_failures(const FlightEnvironment& env, double t_s) {
  FailureMask m = 0;
  for (const Failure& f : env.failures)
    if (f.from_s <= t_s) m |= failure_bit(f.kind);
  return m;
}

const std::array<SettingKeyInfo, kSettingKeyCount>& setting_key_table() {
  using K = SettingKey;
  using S = SettingKind;
  using E = FlightEnvironment;
  constexpr double kAny = 0.0;  // the range of a key that has none
  static const std::array<SettingKeyInfo, kSettingKeyCount> table = {{
      {K::OriginLat, "origin_lat_deg", S::Number, -90.0, 90.0, "latitude", " deg", "origin",
       "latitude of the field the flight starts from, deg, + north", &E::origin_lat_deg},
      {K::OriginLon, "origin_lon_deg", S::Number, -180.0, 180.0, "longitude", " deg", "origin",
       "longitude of that field, deg, + east", &E::origin_lon_deg},
      {K::FieldElevation, "field_elevation_m", S::Number, -500.0, 9000.0, "field elevation", " m", "origin",
       "the field's elevation above mean sea level, m", &E::field_elevation_m},
      {K::StartTime, "start_time_utc", S::Time, kAny, kAny, "start time", "", "start",
       "when the flight starts, UTC, as 2026-05-01T09:30:00Z"},
      {K::Qnh, "qnh_hpa", S::Number, 850.0, 1100.0, "QNH", " hPa", "qnh", "sea-level pressure of the day, hPa",
       &E::qnh_hpa},
      {K::IsaDev, "isa_dev_c", S::Number, -80.0, 60.0, "ISA deviation", " C", "isa-dev",
       "temperature deviation from the ISA, deg C", &E::isa_dev_c},
      // 28.00-31.00 inHg, a real altimeter's setting window.
      {K::Kollsman, "kollsman_hpa", S::OptionalNumber, 948.0, 1050.0, "altimeter setting", " hPa", "kollsman",
       "the altimeter setting at the start, hPa (default: the QNH)", nullptr, &E::kollsman_hpa},
      {K::Variation, "variation_deg", S::OptionalNumber, -180.0, 180.0, "variation", " deg", "variation",
       "magnetic variation, deg, east + (default: from the origin)", nullptr, &E::variation_deg},
      {K::Dip, "dip_deg", S::OptionalNumber, -90.0, 90.0, "dip", " deg", "dip",
       "magnetic dip, deg, + down (default: from the origin)", nullptr, &E::dip_deg},
      {K::Fail, "fail", S::Failures, 0.0, kAny, "failure time", " s", "fail",
       "a failure from a flight time on, NAME@SECONDS (vacuum, pitot, static, electrical)"},
      {K::Track, "track", S::Text, kAny, kAny, "track", "", "track",
       "the recorded track this table was fitted to, a path relative to the table"},
      {K::Aircraft, "aircraft", S::Text, kAny, kAny, "aircraft", "", "aircraft",
       "the aircraft profile: trainer, glider, fast-trainer, or a TOML file relative to the table"},
      {K::Wind, "wind", S::Wind, kAny, kAny, "wind", "", "wind",
       "the wind, FROM_DEG@KT (true direction it blows from, knots), or one line per layer "
       "FROM_DEG@KT@ALT_FT (feet above mean sea level)"},
      {K::Turbulence, "turbulence", S::Text, kAny, kAny, "turbulence", "", "turbulence",
       "gusts: none, light, moderate or severe (the Dryden model of MIL-F-8785C)"},
      {K::TurbulenceSeed, "turbulence_seed", S::Number, 0.0, 9007199254740992.0, "turbulence seed", "",
       "turbulence-seed", "the seed of the gusts, a whole number: the same seed, the same gusts", &E::turbulence_seed},
  }};
  return table;
}

const SettingKeyInfo& setting_key_info(SettingKey key) { return setting_key_table()[std::size_t(key)]; }

const char* environment_field_name(SettingKey field) { return setting_key_info(field).option; }

namespace {

// "<what> <v><unit> is outside <lo> .. <hi><unit>" unless v is finite and in the key's range.
void check_range(const SettingKeyInfo& k, double v, std::vector<EnvironmentProblem>& out) {
  if (std::isfinite(v) && v >= k.lo && v <= k.hi) return;
  out.push_back({k.key, -1, Severity::Error,
                 std::string(k.what) + " " + number_text(v) + k.unit + " is outside " + number_text(k.lo) + " .. " +
                     number_text(k.hi) + k.unit});
}

void check_failures(const FlightEnvironment& env, std::vector<EnvironmentProblem>& out) {
  FailureMask seen = 0;
  for (std::size_t i = 0; i < env.failures.size(); ++i) {
    const Failure& f = env.failures[i];
    if (!std::isfinite(f.from_s) || f.from_s < setting_key_info(SettingKey::Fail).lo)
      out.push_back({SettingKey::Fail, int(i), Severity::Error,
                     std::string(failure_name(f.kind)) + " failure time " + number_text(f.from_s) +
                         " s must be 0 or more seconds"});
    if (seen & failure_bit(f.kind))
      out.push_back({SettingKey::Fail, int(i), Severity::Warning,
                     std::string(failure_name(f.kind)) + " failure given more than once; the earliest counts"});
    seen |= failure_bit(f.kind);
  }
}

}  // namespace

std::vector<EnvironmentProblem> validate_environment(const FlightEnvironment& env) {
  std::vector<EnvironmentProblem> out;
  const SettingKeyInfo& kollsman = setting_key_info(SettingKey::Kollsman);
  for (const SettingKeyInfo& k : setting_key_table()) {
    if (k.kind == SettingKind::Number) check_range(k, env.*k.number, out);
    if (k.kind == SettingKind::OptionalNumber && env.*k.optional) check_range(k, *(env.*k.optional), out);
    if (k.key != SettingKey::Kollsman || env.kollsman_hpa) continue;
    // No altimeter setting given: the altimeter is set to the QNH, which its window must hold.
    if (std::isfinite(env.qnh_hpa) && (env.qnh_hpa < kollsman.lo || env.qnh_hpa > kollsman.hi))
      out.push_back({SettingKey::Qnh, -1, Severity::Warning,
                     "QNH " + number_text(env.qnh_hpa) +
                         " hPa is outside an altimeter's setting window (948 .. 1050 hPa); give the altimeter setting "
                         "(--kollsman, or kollsman_hpa in the file)"});
  }
  check_failures(env, out);
  if (!parse_turbulence_level(env.turbulence))
    out.push_back({SettingKey::Turbulence, -1, Severity::Error,
                   "turbulence '" + env.turbulence + "' is not none, light, moderate or severe"});
  if (std::isfinite(env.turbulence_seed) && env.turbulence_seed != std::floor(env.turbulence_seed))
    out.push_back({SettingKey::TurbulenceSeed, -1, Severity::Error,
                   "turbulence seed " + number_text(env.turbulence_seed) + " is not a whole number"});
  for (WindProblem& p : validate_wind(env.wind))
    out.push_back({SettingKey::Wind, p.index, Severity::Error, std::move(p.message)});
  return out;
}

}  // namespace gyropanel
