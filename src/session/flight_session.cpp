#include "gyropanel/session/flight_session.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "gyropanel/model/embedded.hpp"
#include "gyropanel/model/instruments.hpp"
#include "gyropanel/model/table_reader.hpp"

namespace gyropanel::session {

std::shared_ptr<RealInstruments> make_instruments(std::shared_ptr<const Trajectory> trajectory,
                                                  const InstrumentSetup& setup) {
  FlightEnvironment environment = setup.settings.applied_to(trajectory->plan().settings).environment;
  return std::make_shared<RealInstruments>(trajectory, std::move(environment), trajectory->profile().instrument_params,
                                           setup.mode, setup.actions);
}

void apply_path_settings(FlightPlan& plan, const InstrumentSetup& setup) {
  if (setup.settings.wind) plan.settings.environment.wind = *setup.settings.wind;  // --wind
}

std::optional<FlightSession> make_session(FlightPlan plan, AircraftProfile profile, SimOptions options,
                                          std::string source, std::string* error, const InstrumentSetup& instruments) {
  const long long samples = (long long)plan.maneuver_count() * options.steps_per_maneuver + 1;
  if (samples > kMaxStoredSamples) {
    if (error)
      *error = "--steps " + std::to_string(options.steps_per_maneuver) + " would store " + std::to_string(samples) +
               " samples (at most " + std::to_string(kMaxStoredSamples) + "); use fewer steps";
    return std::nullopt;
  }
  apply_path_settings(plan, instruments);
  FlightSession s;
  s.source = std::move(source);
  s.trajectory = std::make_shared<const Trajectory>(std::move(plan), std::move(profile), options);
  s.instruments = make_instruments(s.trajectory, instruments);
  return s;
}

std::optional<FlightPlan> read_flight(const std::string& path, std::vector<Diagnostic>* diagnostics) {
  std::error_code ec;
  TableReadResult r;
  if (!std::filesystem::exists(path, ec)) {
    if (auto text = embedded_file(path))
      r = read_table_text(*text, path);
    else
      r = read_table_file(path);
  } else {
    r = read_table_file(path);
  }
  if (diagnostics) *diagnostics = r.diagnostics;
  if (r.plan && r.plan->name.empty()) r.plan->name = path;
  return r.plan;
}

namespace {
std::optional<double> parse_number(std::string_view s) {
  if (s.empty()) return std::nullopt;
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}
}  // namespace

std::optional<double> parse_time(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == ':') {
      parts.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  if (parts.empty() || parts.size() > 3) return std::nullopt;
  double total = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto v = parse_number(parts[i]);
    if (!v || *v < 0) return std::nullopt;
    const bool last = i + 1 == parts.size();
    if (!last && *v != std::floor(*v)) return std::nullopt;  // only seconds take a fraction
    if (i > 0 && *v >= 60) return std::nullopt;              // 1:75 is not a time
    total = total * 60.0 + *v;
  }
  return total;
}

std::optional<std::pair<int, int>> parse_size(std::string_view text) {
  const auto x = text.find_first_of("xX");
  if (x == std::string_view::npos) return std::nullopt;
  int w = 0, h = 0;
  const auto a = text.substr(0, x), b = text.substr(x + 1);
  const auto ra = std::from_chars(a.data(), a.data() + a.size(), w);
  const auto rb = std::from_chars(b.data(), b.data() + b.size(), h);
  if (a.empty() || b.empty() || ra.ec != std::errc() || rb.ec != std::errc() || ra.ptr != a.data() + a.size() ||
      rb.ptr != b.data() + b.size())
    return std::nullopt;
  if (w < 16 || h < 16 || w > 16384 || h > 16384) return std::nullopt;
  return std::pair{w, h};
}

std::optional<FrameRange> parse_frames(std::string_view text) {
  const auto c1 = text.find(':');
  if (c1 == std::string_view::npos) return std::nullopt;
  const auto c2 = text.find(':', c1 + 1);
  if (c2 == std::string_view::npos || text.find(':', c2 + 1) != std::string_view::npos) return std::nullopt;
  const auto from = parse_number(text.substr(0, c1));
  const auto to = parse_number(text.substr(c1 + 1, c2 - c1 - 1));
  const auto step = parse_number(text.substr(c2 + 1));
  if (!from || !to || !step || *from < 0 || *to < *from || *step <= 0) return std::nullopt;
  return FrameRange{*from, *to, *step};
}

}  // namespace gyropanel::session
