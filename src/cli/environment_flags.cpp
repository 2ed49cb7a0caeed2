// The flight's environment on the command line: --instruments, --origin, --qnh, --isa-dev,
// --kollsman, --variation, --dip, --fail, --wind and --turbulence, shared by the commands that read instruments.
#include <charconv>
#include <cstdio>

#include "gyropanel/cli/commands.hpp"

namespace gyropanel::cli {
namespace {

bool parse_number(std::string_view text, double& out) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(out);
}

}  // namespace

void EnvironmentFlags::add_to(CommandBuilder& command) {
  command
      .option("--instruments", instruments,
              "ideal (the seed's instrument model) or real (pitot-static, "
              "magnetic and gyroscopic models with their errors)")
      .one_of({"ideal", "real"})
      .show_default();
  command.option(
      "--origin", origin,
      "LAT,LON,ELEV_M: where the flight starts (degrees, metres above sea "
      "level); z is height above that field. Default: the flight's settings, else 52,0,0 (the east of England)");
  command.option("--qnh", qnh_hpa,
                 "Sea-level pressure of the day, hPa (default: the flight's qnh_hpa "
                 "setting, else 1013.25)");
  command.option("--isa-dev", isa_dev_c,
                 "Temperature deviation from the ISA, deg C (default: the flight's "
                 "isa_dev_c setting, else 0)");
  command.option("--kollsman", kollsman, "The altimeter setting, hPa (default: the QNH)");
  command.option("--variation", variation,
                 "Magnetic variation, deg, east + (magnetic = true - variation); "
                 "default: from the origin (World Magnetic Model 2025)");
  command.option("--dip", dip, "Magnetic dip, deg, negative in the southern hemisphere; default: from the origin");
  command.option("--fail", failures,
                 "NAME@SECONDS: vacuum, pitot, static or electrical fails from that flight "
                 "time on (repeatable; added to the flight's own fail settings)");
  command.option("--wind", wind,
                 "FROM_DEG@KT: the wind (true direction it blows from, knots), or a layer "
                 "FROM_DEG@KT@ALT_FT (feet above mean sea level; repeatable, interpolated between "
                 "layers); replaces the flight's own wind settings");
  command.option("--turbulence", turbulence,
                 "none, light, moderate or severe: Dryden gusts (MIL-F-8785C); default: the flight's "
                 "turbulence setting, else none");
  command.option("--turbulence-seed", turbulence_seed,
                 "The gusts' seed, a whole number (default: the flight's turbulence_seed, else 0)");
}

std::optional<SettingsOverride> EnvironmentFlags::override_given(std::string& error) const {
  SettingsOverride o;
  if (!origin.empty()) {
    double v[3];
    std::string_view rest = origin;
    for (int i = 0; i < 3; ++i) {
      const std::size_t comma = rest.find(',');
      const std::string_view part = rest.substr(0, comma);
      if ((i < 2) == (comma == std::string_view::npos) || !parse_number(part, v[i])) {
        error = "--origin '" + origin + "' is not LAT,LON,ELEV_M (e.g. 47.26,11.35,581)";
        return std::nullopt;
      }
      rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
    o.origin_lat_deg = v[0];
    o.origin_lon_deg = v[1];
    o.field_elevation_m = v[2];
  }
  o.qnh_hpa = qnh_hpa;
  o.isa_dev_c = isa_dev_c;
  o.kollsman_hpa = kollsman;
  o.variation_deg = variation;
  o.dip_deg = dip;
  if (!failures.empty()) o.failures.emplace();
  for (const std::string& spec : failures) {
    std::string why;
    const std::optional<Failure> f = parse_failure_spec(spec, &why);
    if (!f) {
      error = "--fail '" + spec + "': " + why;
      return std::nullopt;
    }
    o.failures->push_back(*f);
  }
  if (!turbulence.empty()) o.turbulence = turbulence;
  o.turbulence_seed = turbulence_seed;
  if (!wind.empty()) o.wind.emplace();
  for (const std::string& spec : wind) {
    std::string why;
    const std::optional<WindLayer> w = parse_wind_spec(spec, &why);
    if (!w) {
      error = "--wind '" + spec + "': " + why;
      return std::nullopt;
    }
    o.wind->push_back(*w);
  }
  // The options alone must make a valid day over the seed's world; a file's settings are
  // checked again with them where the file is read.
  for (const EnvironmentProblem& p : validate_environment(o.applied_to(FlightSettings{}).environment))
    if (p.severity == Severity::Error) {
      error = p.message;
      return std::nullopt;
    }
  return o;
}

std::optional<FlightSettings> EnvironmentFlags::settings_for(const FlightSettings& from_file,
                                                             std::string& error) const {
  const std::optional<SettingsOverride> o = override_given(error);
  if (!o) return std::nullopt;
  FlightSettings settings = o->applied_to(from_file);
  for (const EnvironmentProblem& p : validate_environment(settings.environment))
    if (p.severity == Severity::Error) {
      error = p.message;
      return std::nullopt;
    }
  return settings;
}

InstrumentMode EnvironmentFlags::mode() const {
  return parse_instrument_mode(instruments).value_or(InstrumentMode::Real);
}

}  // namespace gyropanel::cli
