// A track fitted in a wind (track_wind.hpp).
#include "gyropanel/interop/track_wind.hpp"

#include <algorithm>
#include <cmath>

#include "gyropanel/interop/local_frame.hpp"
#include "gyropanel/interop/track_smoothing.hpp"
#include "gyropanel/interop/wind_estimate.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/segment.hpp"
#include "gyropanel/model/units.hpp"

namespace gyropanel::interop {
namespace {

// The model's ground (on_ground, wind.hpp) is the fit's: the same height above the first fix.
// The fits after the first, each with the airborne times of the table before it.
constexpr int kRefits = 4;

static_assert(kOnGroundHeightM == fit::kGroundHeightM, "the fit's ground and the model's differ");

// The wind as the table writes it: whole degrees, tenths of a knot.
WindLayer layer_of(const WindVector& w) {
  const double from = std::round(wind_from_deg(w));
  return WindLayer{from >= 360.0 ? 0.0 : from, std::round(wind_speed_kt(w) * 10.0) / 10.0, std::nullopt};
}

std::string wind_text(const WindLayer& w) {
  return "wind " + number_text(w.from_deg) + "° at " + number_text(w.speed_kt) + " kt";
}

// Before the fit: the time airborne at each fix, by the model's rule (on_ground) over each fix
// interval, at the higher end's height above the first fix and the interval's climb rate. The
// table's horizontal speed is the ground's while it is on the ground (the wheels carry it) and
// the air's in the air, so an interval is on the ground while the one before was and its ground
// speed is below the flying speed, and in the air while the one before was and its speed
// through the air is not.
std::vector<double> first_air_times_s(const std::vector<LocalFix>& f, const WindVector& w) {
  std::vector<double> tau(f.size(), 0.0);
  bool airborne = false;
  for (std::size_t i = 1; i < f.size(); ++i) {
    const double dt = f[i].t_s - f[i - 1].t_s;
    const double ground_n = (f[i].position_m.x - f[i - 1].position_m.x) / dt;
    const double ground_e = (f[i].position_m.y - f[i - 1].position_m.y) / dt;
    const double high = std::max(f[i].position_m.z, f[i - 1].position_m.z) - f.front().position_m.z;
    const double climb_mps = (f[i].position_m.z - f[i - 1].position_m.z) / dt;
    const double speed_mps =
        airborne ? std::hypot(ground_n - w.north_mps, ground_e - w.east_mps) : std::hypot(ground_n, ground_e);
    airborne = !on_ground(high, speed_mps, climb_mps);
    tau[i] = tau[i - 1] + (airborne ? dt : 0.0);
  }
  return tau;
}

// The track's fixes moved by -w tau (in the local frame about the first fix, where `local`
// has them: local_fixes).
std::vector<Fix> moved_fixes(const std::vector<Fix>& fixes, const std::vector<LocalFix>& local,
                             const std::vector<double>& tau, const WindVector& w) {
  const LocalFrame frame(fixes.front().lat_deg, fixes.front().lon_deg);
  std::vector<Fix> out = fixes;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (tau[i] == 0.0) continue;
    const Vec3& p = local[i].position_m;
    const GeoPoint g = frame.to_geo(p.x - w.north_mps * tau[i], p.y - w.east_mps * tau[i]);
    out[i].lat_deg = g.lat_deg;
    out[i].lon_deg = g.lon_deg;
  }
  return out;
}

// `fit`'s fixes moved from airborne times `from` to `to`.
std::vector<LocalFix> removed(std::vector<LocalFix> f, const std::vector<double>& from, const std::vector<double>& to,
                              const WindVector& w) {
  for (std::size_t i = 0; i < f.size(); ++i) {
    f[i].position_m.x += w.north_mps * (from[i] - to[i]);
    f[i].position_m.y += w.east_mps * (from[i] - to[i]);
  }
  return f;
}

std::vector<double> times_of(const std::vector<LocalFix>& f) {
  std::vector<double> t;
  for (const LocalFix& x : f) t.push_back(x.t_s);
  return t;
}

// The fit with the fixes moved by the airborne times `tau`, measured with the fitted table's own.
TrackFit fit_moved(const std::vector<Fix>& fixes, const std::vector<LocalFix>& local, const FitTolerance& tolerance,
                   const std::vector<double>& tau, const WindVector& w) {
  TrackFit fit = fit_track(moved_fixes(fixes, local, tau, w), tolerance);
  const std::vector<double> own = air_times_s(fit.plan, times_of(fit.fixes));
  fit.fixes = removed(std::move(fit.fixes), tau, own, w);
  fit.deviation = measure_deviation(fit.plan, fit.fixes, tolerance);
  return fit;
}

// The fixes in the local frame about the first, heights above the first.
std::vector<LocalFix> local_fixes(const std::vector<Fix>& fixes) {
  const LocalFrame frame(fixes.front().lat_deg, fixes.front().lon_deg);
  std::vector<LocalFix> local;
  local.reserve(fixes.size());
  for (const Fix& f : fixes) {
    const LocalPoint p = frame.to_local(f.lat_deg, f.lon_deg);
    local.push_back(LocalFix{double(f.time_unix_ms - fixes.front().time_unix_ms) / 1000.0,
                             Vec3{p.x_north_m, p.y_east_m, f.altitude_msl_m - fixes.front().altitude_msl_m}, f.line});
  }
  return local;
}

// `local`: the track's local_fixes (empty with --wind none).
std::optional<WindLayer> chosen_wind(const std::vector<LocalFix>& local, const ImportWindChoice& choice,
                                     ImportedWind& wind) {
  if (choice.kind == ImportWindChoice::Kind::None) {
    wind.how = "no wind (--wind none)";
    return std::nullopt;
  }
  if (choice.kind == ImportWindChoice::Kind::Given) {
    wind.how = wind_text(choice.given) + ", as given";
    return choice.given;
  }
  const CirclingWind c = estimate_wind_from_circling(local);
  if (!c.wind) {
    wind.how = "no wind: fewer than two full circles";
    return std::nullopt;
  }
  const WindLayer layer = layer_of(*c.wind);
  wind.how = wind_text(layer) + ", from " + std::to_string(c.circles) + " circles";
  if (!validate_wind({layer}).empty()) {
    wind.how = "no wind: the circles drift at " + number_text(layer.speed_kt) + " kt, more than a wind can be";
    return std::nullopt;
  }
  return layer;
}

}  // namespace

std::optional<ImportWindChoice> parse_import_wind(std::string_view text, std::string* error) {
  if (text == "auto") return ImportWindChoice{};
  if (text == "none") return ImportWindChoice{ImportWindChoice::Kind::None, {}};
  std::string why;
  const std::optional<WindLayer> w = parse_wind_spec(text, &why);
  if (w && w->altitude_ft) why = "the import's wind is one for every height: FROM_DEG@KT, e.g. 270@10";
  if (w && !w->altitude_ft) {
    const std::vector<WindProblem> problems = validate_wind({*w});
    if (problems.empty()) return ImportWindChoice{ImportWindChoice::Kind::Given, *w};
    why = problems.front().message;
  }
  if (error) *error = "expected auto, none or FROM_DEG@KT: " + why;
  return std::nullopt;
}

std::vector<double> air_times_s(const FlightPlan& plan, const std::vector<double>& times_s) {
  std::vector<double> out;
  out.reserve(times_s.size());
  double start_s = 0.0, air_s = 0.0, z_m = 0.0;
  std::size_t i = 0;
  for (const Segment& s : segments_of(plan)) {
    const double a_vert = (s.v_vert1_mps - s.v_vert0_mps) / s.duration_s;
    const double a_hor = (s.v_hor1_mps - s.v_hor0_mps) / s.duration_s;
    const std::vector<AirSpan> spans = spans_in_air(z_m, s.v_vert0_mps, a_vert, s.v_hor0_mps, a_hor, s.duration_s);
    const auto air_until = [&](double u) {
      double sum = 0.0;
      for (const AirSpan& a : spans) sum += std::max(0.0, std::min(u, a.end_s) - a.start_s);
      return sum;
    };
    for (; i < times_s.size() && times_s[i] <= start_s + s.duration_s; ++i)
      out.push_back(air_s + air_until(std::max(0.0, times_s[i] - start_s)));
    air_s += air_until(s.duration_s);
    start_s += s.duration_s;
    z_m += exact_displacement(s).z;
  }
  for (; i < times_s.size(); ++i) out.push_back(air_s);
  return out;
}

TrackFit fit_track_in_wind(const std::vector<Fix>& fixes, const FitTolerance& tolerance, const ImportWindChoice& choice,
                           ImportedWind& wind) {
  wind = ImportedWind{};
  // The fixes in the local frame once, for the estimate and for every fit in the wind.
  const std::vector<LocalFix> local =
      choice.kind == ImportWindChoice::Kind::None ? std::vector<LocalFix>{} : local_fixes(fixes);
  wind.wind = chosen_wind(local, choice, wind);
  if (!wind.wind || wind.wind->speed_kt == 0.0) return fit_track(fixes, tolerance);
  const WindVector w = wind_vector(*wind.wind);
  TrackFit fit = fit_moved(fixes, local, tolerance, first_air_times_s(local, w), w);
  // Again with the airborne times of the table fitted, while that brings fixes back within the
  // tolerance (each table's lift-off is a little off the one before, by a fraction of a second).
  for (int pass = 0; pass < kRefits && fit.deviation.fixes_outside > 0; ++pass) {
    TrackFit again = fit_moved(fixes, local, tolerance, air_times_s(fit.plan, times_of(fit.fixes)), w);
    if (again.deviation.fixes_outside >= fit.deviation.fixes_outside) break;
    fit = std::move(again);
  }
  // A wind found by auto that flies the table farther from the fixes than calm air does is not
  // the track's, or not one the model can fly it in (a run along the ground downwind just above
  // the flying speed): the import goes without it and says so. A given wind is the user's
  // choice and is kept.
  if (fit.deviation.fixes_outside > 0 && choice.kind == ImportWindChoice::Kind::Auto) {
    TrackFit calm = fit_track(fixes, tolerance);
    if (calm.deviation.fixes_outside < fit.deviation.fixes_outside) {
      wind.how = "no wind: the circles give " + wind_text(*wind.wind) + ", but flown in it " +
                 std::to_string(fit.deviation.fixes_outside) + " fixes are beyond the tolerance (" +
                 std::to_string(calm.deviation.fixes_outside) + " in calm air); --wind " +
                 number_text(wind.wind->from_deg) + "@" + number_text(wind.wind->speed_kt) + " imports it anyway";
      wind.wind.reset();
      return calm;
    }
  }
  fit.plan.settings.environment.wind = {*wind.wind};
  return fit;
}

}  // namespace gyropanel::interop
