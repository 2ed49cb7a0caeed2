// Reads and validates aircraft profiles (assets/aircraft/*.toml, schema in
// docs/aircraft-profile.md). Every key is required except the airspeed arcs and the
// [instruments] table, so that a forgotten line never silently draws a wrong dial; every
// problem found is reported. Each table's keys are listed once (the k...Keys below): the
// reader, the unknown-key check and the "missing table" message all walk that list.
#include "gyropanel/model/aircraft_profile.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>

#include <toml++/toml.h>

#include "gyropanel/model/edit_distance.hpp"
#include "gyropanel/model/embedded.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/toml_guard.hpp"

namespace gyropanel {

bool KeyBound::accepts(double v) const {
  switch (kind) {
    case Kind::Any: return true;
    case Kind::Positive: return v > 0.0;
    case Kind::NonNegative: return v >= 0.0;
    case Kind::Within: return v >= lo && v <= hi;
  }
  return true;
}

std::string KeyBound::text() const {
  switch (kind) {
    case Kind::Any: return "";
    case Kind::Positive: return "> 0";
    case Kind::NonNegative: return ">= 0";
    case Kind::Within: return "in " + number_text(lo) + " .. " + number_text(hi);
  }
  return "";
}

namespace {

constexpr KeyBound kAny{};
constexpr KeyBound kPositive{KeyBound::Kind::Positive};
constexpr KeyBound kNonNegative{KeyBound::Kind::NonNegative};
constexpr KeyBound within(double lo, double hi) { return {KeyBound::Kind::Within, lo, hi}; }

template <class Into>
constexpr ProfileKey<Into> number_key(std::string_view name, std::string_view what, KeyBound bound,
                                      double Into::*into) {
  return {name, KeyKind::Number, what, bound, into, false};
}
template <class Into>
constexpr ProfileKey<Into> text_key(std::string_view name) {
  return {name, KeyKind::Text, "a string", kAny, nullptr, false};
}
template <class Into>
constexpr ProfileKey<Into> optional_text_key(std::string_view name) {
  return {name, KeyKind::Text, "a string", kAny, nullptr, true};
}
template <class Into>
constexpr ProfileKey<Into> table_key(std::string_view name, bool optional = false) {
  return {name, KeyKind::Table, "a table", kAny, nullptr, optional};
}
template <class Into>
constexpr ProfileKey<Into> tables_key(std::string_view name, std::string_view what, bool optional) {
  return {name, KeyKind::Tables, what, kAny, nullptr, optional};
}
// An optional [instruments] key: named as its RealInstrumentParams field.
constexpr ProfileKey<RealInstrumentParams> param_key(std::string_view name, std::string_view what, double lo, double hi,
                                                     double RealInstrumentParams::*into) {
  return {name, KeyKind::Number, what, within(lo, hi), into, true};
}

using P = AircraftProfile;
using Q = RealInstrumentParams;

// ---- the schema, one list per table ----

const ProfileKey<P> kRootKeys[] = {
    text_key<P>("name"),
    optional_text_key<P>("engine"),  // "none": no [rpm], no [fuel] (read_engine)
    table_key<P>("airspeed"),
    table_key<P>("altimeter"),
    table_key<P>("vsi"),
    table_key<P>("mach"),
    table_key<P>("rpm"),  // required unless engine = "none"
    table_key<P>("oat"),
    table_key<P>("pressure"),
    table_key<P>("fuel"),  // required unless engine = "none"
    table_key<P>("instruments", true),
};
const ProfileKey<P> kAirspeedKeys[] = {
    number_key("max_kt", "knots", kPositive, &P::airspeed_max_kt),
    tables_key<P>("arc", "[[airspeed.arc]] tables", true),  // the one optional part of a profile
};
const ProfileKey<SpeedArc> kArcKeys[] = {
    number_key("from_kt", "knots", kNonNegative, &SpeedArc::from_kt),
    number_key("to_kt", "knots", kAny, &SpeedArc::to_kt),  // > from_kt, <= max_kt: read_arcs
    text_key<SpeedArc>("colour"),
};
const ProfileKey<P> kAltimeterKeys[] = {number_key("max_ft", "feet", kPositive, &P::altimeter_max_ft)};
const ProfileKey<P> kVsiKeys[] = {number_key("max_fpm", "feet per minute", kPositive, &P::vsi_max_fpm)};
const ProfileKey<P> kMachKeys[] = {number_key("max", "Mach number", kPositive, &P::mach_max)};
const ProfileKey<P> kRpmKeys[] = {
    number_key("dial_max", "revolutions per minute", kPositive, &P::rpm_max_dial),
    number_key("idle", "revolutions per minute", kNonNegative, &P::rpm_idle),
    number_key("max", "revolutions per minute", kAny, &P::rpm_max),  // > idle, <= dial_max: read_rpm
    number_key("full_speed_kmh", "km/h", kPositive, &P::rpm_full_speed_kmh),
};
const ProfileKey<P> kOatKeys[] = {
    number_key("min_c", "degrees Celsius", kAny, &P::oat_min_c),
    number_key("max_c", "degrees Celsius", kAny, &P::oat_max_c),  // > min_c
};
const ProfileKey<P> kPressureKeys[] = {
    number_key("min_hpa", "hectopascals", kNonNegative, &P::pressure_min_hpa),
    number_key("max_hpa", "hectopascals", kAny, &P::pressure_max_hpa),  // > min_hpa
};
const ProfileKey<P> kFuelKeys[] = {
    number_key("burn_idle_kg_per_h", "kg/h", kNonNegative, &P::burn_idle_kg_per_h),
    number_key("burn_cruise_kg_per_h", "kg/h", kAny, &P::burn_cruise_kg_per_h),  // >= burn_idle_kg_per_h
    number_key("cruise_speed_kmh", "km/h", kPositive, &P::cruise_speed_kmh),
    tables_key<P>("tank", "1 to 4 [[fuel.tank]] tables", false),
};
const ProfileKey<FuelTank> kTankKeys[] = {
    text_key<FuelTank>("name"),  // unique: read_tanks
    number_key("capacity_kg", "kilograms", kPositive, &FuelTank::capacity_kg),
    number_key("initial_kg", "kilograms", kNonNegative, &FuelTank::initial_kg),  // <= capacity_kg
};

// Every RealInstrumentParams field, in the struct's order. The ranges keep each model sane
// (a positive time constant, a fraction in 0 .. 1, a step small against the lags) rather
// than plausible for one aircraft.
const ProfileKey<Q> kInstrumentKeys[] = {
    param_key("step_s", "seconds", 0.005, 0.1, &Q::step_s),
    param_key("checkpoint_interval_s", "seconds", 1, 600, &Q::checkpoint_interval_s),
    param_key("mass_kg", "kilograms", 100, 600000, &Q::mass_kg),
    param_key("wing_area_m2", "square metres", 1, 1000, &Q::wing_area_m2),
    param_key("cd0", "zero-lift drag coefficient", 0.005, 0.2, &Q::cd0),
    param_key("induced_drag_k", "1 / (pi e AR)", 0.005, 0.5, &Q::induced_drag_k),
    param_key("cl_max", "lift coefficient", 0.5, 4, &Q::cl_max),
    param_key("rolling_friction", "rolling friction coefficient", 0, 0.5, &Q::rolling_friction),
    param_key("load_factor_max", "g", 1.5, 15, &Q::load_factor_max),
    param_key("load_factor_min", "g", -10, 0, &Q::load_factor_min),
    param_key("max_power_kw", "kilowatts at sea level", 1, 100000, &Q::max_power_kw),
    param_key("static_rpm_full_power", "revolutions per minute", 100, 10000, &Q::static_rpm_full_power),
    param_key("full_power_rpm_max_speed_kt", "knots", 10, 600, &Q::full_power_rpm_max_speed_kt),
    param_key("prop_efficiency", "thrust power / shaft power", 0.2, 0.95, &Q::prop_efficiency),
    param_key("static_thrust_n", "newtons at sea level", 10, 1000000, &Q::static_thrust_n),
    param_key("bsfc_kg_per_kwh", "kg per kWh", 0.05, 1.0, &Q::bsfc_kg_per_kwh),
    param_key("rpm_lag_s", "seconds", 0.05, 10, &Q::rpm_lag_s),
    param_key("roll_rate_dps", "degrees per second", 1, 180, &Q::roll_rate_dps),
    param_key("turn_lag_s", "seconds", 0.1, 10, &Q::turn_lag_s),
    param_key("turn_roll_rate_gain", "needle deg/s per deg/s of roll rate", 0, 1, &Q::turn_roll_rate_gain),
    param_key("turn_needle_stop_dps", "degrees per second", 1, 30, &Q::turn_needle_stop_dps),
    param_key("ball_lag_s", "seconds", 0.05, 10, &Q::ball_lag_s),
    param_key("ball_full_scale_ratio", "lateral / normal specific force", 0.01, 1, &Q::ball_full_scale_ratio),
    param_key("gyro_spin_up_per_s", "spin per second at full power", 0.01, 10, &Q::gyro_spin_up_per_s),
    param_key("gyro_spin_down_per_s", "spin per second without power", 0.0001, 1, &Q::gyro_spin_down_per_s),
    param_key("vacuum_full_suction_rpm", "revolutions per minute", 1, 10000, &Q::vacuum_full_suction_rpm),
    param_key("ai_bank_limit_deg", "degrees", 30, 180, &Q::ai_bank_limit_deg),
    param_key("ai_pitch_limit_deg", "degrees", 20, 90, &Q::ai_pitch_limit_deg),
    param_key("ai_erection_rate_dpm", "degrees per minute", 0.1, 60, &Q::ai_erection_rate_dpm),
    param_key("ai_erection_tau_s", "seconds", 1, 600, &Q::ai_erection_tau_s),
    param_key("ai_tumbled_erection_rate_dpm", "degrees per minute", 0.1, 120, &Q::ai_tumbled_erection_rate_dpm),
    param_key("ai_tumble_roll_kick_deg", "degrees", 0, 180, &Q::ai_tumble_roll_kick_deg),
    param_key("ai_tumble_pitch_kick_deg", "degrees", 0, 90, &Q::ai_tumble_pitch_kick_deg),
    param_key("ai_underspin_roll_deg", "degrees", 0, 180, &Q::ai_underspin_roll_deg),
    param_key("ai_underspin_pitch_deg", "degrees", 0, 90, &Q::ai_underspin_pitch_deg),
    param_key("ai_underspin_spin", "gyro spin, 0 .. 1", 0.05, 1, &Q::ai_underspin_spin),
    param_key("hi_mechanical_drift_dph", "degrees per hour, + clockwise", -60, 60, &Q::hi_mechanical_drift_dph),
    param_key("hi_stick_spin", "gyro spin, 0 .. 1", 0, 1, &Q::hi_stick_spin),
    param_key("hi_underspin_wander_dpm", "degrees per minute", 0, 60, &Q::hi_underspin_wander_dpm),
    param_key("vsi_lag_s", "seconds", 0.5, 30, &Q::vsi_lag_s),
    param_key("compass_period_s", "seconds", 1, 60, &Q::compass_period_s),
    param_key("compass_damping", "damping ratio", 0.05, 2, &Q::compass_damping),
    param_key("oat_recovery_factor", "ram rise recovered, 0 .. 1", 0, 1, &Q::oat_recovery_factor),
};
// Every field has its key: RealInstrumentParams holds doubles only.
static_assert(std::size(kInstrumentKeys) * sizeof(double) == sizeof(RealInstrumentParams));

// ---- reading ----

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

// How a value is quoted back to the user in "got ..." messages.
std::string describe(const toml::node& n) {
  if (n.is_number()) return number_text(n.value<double>().value_or(0.0));
  if (const auto* s = n.as_string()) return "\"" + s->get() + "\"";
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  return type_name(n);
}

// Every list below is a std::span of a fixed or a dynamic extent.
template <class Into, std::size_t N>
using Keys = std::span<const ProfileKey<Into>, N>;

template <class Into, std::size_t N>
std::string join_names(Keys<Into, N> keys, bool mark_optional) {
  std::string out;
  for (const ProfileKey<Into>& k : keys) {
    if (!out.empty()) out += ", ";
    out += k.name;
    if (mark_optional && k.optional) out += " (optional)";
  }
  return out;
}

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

struct Number {  // a validated finite number and where it came from
  double v = 0.0;
  const toml::node* node = nullptr;
  std::string path;
};

// What a table's keys read as: the numbers and strings that read, by key name.
struct Values {
  const toml::table* table = nullptr;  // null when the table is missing or not a table
  std::map<std::string_view, Number> numbers;
  std::map<std::string_view, std::string> texts;

  const Number* number(std::string_view key) const {
    const auto it = numbers.find(key);
    return it == numbers.end() ? nullptr : &it->second;
  }
  const std::string* text(std::string_view key) const {
    const auto it = texts.find(key);
    return it == texts.end() ? nullptr : &it->second;
  }
};

class ProfileParser {
 public:
  explicit ProfileParser(const std::string& file) : file_(file) {}

  std::vector<Diagnostic>& diagnostics() { return diags_; }

  void error_at(const toml::source_region& where, std::string message) {
    diags_.push_back({file_, int(where.begin.line), int(where.begin.column), Severity::Error, std::move(message)});
  }
  void error_at(const toml::node* where, std::string message) {
    if (where) return error_at(where->source(), std::move(message));
    diags_.push_back({file_, 0, 0, Severity::Error, std::move(message)});
  }

  // Unknown keys are errors: a misspelt key would otherwise be ignored silently.
  template <class Into, std::size_t N>
  void check_keys(const toml::table& t, const std::string& path, Keys<Into, N> allowed) {
    for (auto&& [key, node] : t) {
      const std::string_view k = key.str();
      const auto known = [&](const ProfileKey<Into>& a) { return a.name == k; };
      if (std::any_of(allowed.begin(), allowed.end(), known)) continue;
      std::string_view best;
      std::size_t best_d = std::string_view::npos;
      for (const ProfileKey<Into>& a : allowed) {
        const std::size_t d = edit_distance(k, a.name, LetterCase::Ignored);
        if (d >= best_d) continue;
        best_d = d;
        best = a.name;
      }
      std::string msg = "unknown key " + child_path(path, k);
      if (best_d <= std::max<std::size_t>(2, best.size() / 3))
        msg += "; did you mean " + std::string(best) + "?";
      else
        msg += " (expected one of: " + join_names(allowed, false) + ")";
      error_at(key.source(), std::move(msg));
    }
  }

  // A required node; reports it missing at the enclosing table (line 0 for the root).
  const toml::node* require(const toml::table& t, std::string_view key, const std::string& path,
                            std::string_view what) {
    const toml::node* n = t.get(key);
    if (!n) error_at(path.empty() ? nullptr : &t, "missing " + child_path(path, key) + " (" + std::string(what) + ")");
    return n;
  }

  // The sub-table `key` of the root; a missing one is reported with the keys it needs.
  template <class Into, std::size_t N>
  const toml::table* table(const toml::table& t, std::string_view key, Keys<Into, N> keys) {
    const toml::node* n = t.get(key);
    if (!n) {
      error_at(nullptr, "missing table [" + std::string(key) + "] with keys " + join_names(keys, true));
      return nullptr;
    }
    const toml::table* sub = n->as_table();
    if (!sub) error_at(n, std::string(key) + " must be a table, got " + describe(*n));
    return sub;
  }

  std::optional<Number> number(const toml::table& t, std::string_view key, const std::string& path,
                               std::string_view what) {
    const std::string full = child_path(path, key);
    const toml::node* n = require(t, key, path, std::string("a number, ") + std::string(what));
    if (!n) return std::nullopt;
    if (!n->is_number()) {
      error_at(n, full + " must be a number (" + std::string(what) + "), got " + describe(*n));
      return std::nullopt;
    }
    const double v = n->value<double>().value_or(0.0);
    if (!std::isfinite(v)) {
      error_at(n, full + " must be a finite number, got " + describe(*n));
      return std::nullopt;
    }
    return Number{v, n, full};
  }

  std::optional<std::string> string(const toml::table& t, std::string_view key, const std::string& path) {
    const std::string full = child_path(path, key);
    const toml::node* n = require(t, key, path, "a string");
    if (!n) return std::nullopt;
    const auto* s = n->as_string();
    if (!s) {
      error_at(n, full + " must be a string, got " + describe(*n));
      return std::nullopt;
    }
    if (s->get().empty()) {
      error_at(n, full + " must not be empty");
      return std::nullopt;
    }
    return s->get();
  }

  // "<path> must be <requirement>, got <value>" unless ok.
  void must(const Number& n, bool ok, const std::string& requirement) {
    if (!ok) error_at(n.node, n.path + " must be " + requirement + ", got " + number_text(n.v));
  }
  // "<path> must be <relation> <other key> (<its value>)" unless ok: a rule between two keys.
  void must(const Number& n, bool ok, std::string_view relation, std::string_view other, double other_v) {
    must(n, ok, std::string(relation) + " " + std::string(other) + " (" + number_text(other_v) + ")");
  }

  // Checks `t`'s keys against `keys`, then reads each number (range-checked at its value,
  // stored into `out`) and each string, in the list's order. Tables and arrays of tables are
  // only named here: their own readers take them.
  template <class Into, std::size_t N>
  Values read_keys(const toml::table& t, const std::string& path, Keys<Into, N> keys, Into& out) {
    check_keys(t, path, keys);
    Values values;
    values.table = &t;
    for (const ProfileKey<Into>& k : keys) {
      if (k.optional && !t.get(k.name)) continue;
      if (k.kind == KeyKind::Number) {
        std::optional<Number> n = number(t, k.name, path, k.what);
        if (!n) continue;
        must(*n, k.bound.accepts(n->v), k.bound.text());
        out.*k.into = n->v;  // the profile is only handed out when there are no errors
        values.numbers.emplace(k.name, std::move(*n));
      } else if (k.kind == KeyKind::Text) {
        if (std::optional<std::string> s = string(t, k.name, path)) values.texts.emplace(k.name, std::move(*s));
      }
    }
    return values;
  }

  // The root's sub-table `key` read by its key list; Values::table is null when it is not there.
  template <class Into, std::size_t N>
  Values read_table(const toml::table& root, std::string_view key, Keys<Into, N> keys, Into& out) {
    const toml::table* t = table(root, key, keys);
    if (!t) return {};
    return read_keys(*t, std::string(key), keys, out);
  }

 private:
  std::string file_;
  std::vector<Diagnostic> diags_;
};

std::optional<SpeedArc::Colour> parse_colour(std::string_view s) {
  if (s == "white") return SpeedArc::Colour::White;
  if (s == "green") return SpeedArc::Colour::Green;
  if (s == "yellow") return SpeedArc::Colour::Yellow;
  if (s == "red") return SpeedArc::Colour::Red;
  return std::nullopt;
}

// An array of tables under `key` ([[airspeed.arc]], [[fuel.tank]]); null (reported) when it
// is something else.
const toml::array* table_array(ProfileParser& p, const toml::node& n, const std::string& path) {
  const toml::array* list = n.as_array();
  if (!list || (!list->empty() && !list->is_array_of_tables())) {
    p.error_at(&n, path + " must be an array of tables ([[" + path + "]]), got " + describe(n));
    return nullptr;
  }
  return list;
}

void read_arcs(ProfileParser& p, const toml::node& arcs, const Number* max_kt, AircraftProfile& out) {
  const toml::array* list = table_array(p, arcs, "airspeed.arc");
  if (!list) return;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table& a = *list->get(i)->as_table();
    const std::string path = "airspeed.arc[" + std::to_string(i) + "]";
    SpeedArc arc;
    const Values v = p.read_keys(a, path, std::span(kArcKeys), arc);
    const Number* from = v.number("from_kt");
    const Number* to = v.number("to_kt");
    if (from && to) p.must(*to, to->v > from->v, ">", "from_kt", from->v);
    if (to && max_kt && max_kt->v > 0.0) p.must(*to, to->v <= max_kt->v, "<=", "airspeed.max_kt", max_kt->v);
    if (const std::string* name = v.text("colour")) {
      if (const auto c = parse_colour(*name))
        arc.colour = *c;
      else
        p.error_at(a.get("colour"), path + ".colour must be one of white, green, yellow, red, got \"" + *name + "\"");
    }
    out.airspeed_arcs.push_back(arc);
  }
}

void read_airspeed(ProfileParser& p, const toml::table& root, AircraftProfile& out) {
  const Values v = p.read_table(root, "airspeed", std::span(kAirspeedKeys), out);
  if (!v.table) return;
  if (const toml::node* arcs = v.table->get("arc")) read_arcs(p, *arcs, v.number("max_kt"), out);
}

// A table of a lower and an upper value, the upper above the lower ([oat], [pressure]).
void read_range(ProfileParser& p, const toml::table& root, std::string_view table,
                std::span<const ProfileKey<AircraftProfile>> keys, AircraftProfile& out) {
  const Values v = p.read_table(root, table, keys, out);
  const Number* lo = v.number(keys[0].name);
  const Number* hi = v.number(keys[1].name);
  if (lo && hi) p.must(*hi, hi->v > lo->v, ">", keys[0].name, lo->v);
}

void read_rpm(ProfileParser& p, const toml::table& root, AircraftProfile& out) {
  const Values v = p.read_table(root, "rpm", std::span(kRpmKeys), out);
  const Number* idle = v.number("idle");
  const Number* max = v.number("max");
  const Number* dial = v.number("dial_max");
  if (idle && max) p.must(*max, max->v > idle->v, ">", "idle", idle->v);
  if (max && dial) p.must(*max, max->v <= dial->v, "<=", "dial_max", dial->v);
}

void read_tanks(ProfileParser& p, const toml::table& fuel, AircraftProfile& out) {
  const toml::node* n = p.require(fuel, "tank", "fuel", "1 to 4 [[fuel.tank]] tables");
  if (!n) return;
  const toml::array* list = table_array(p, *n, "fuel.tank");
  if (!list) return;
  if (list->empty() || list->size() > std::size_t(kMaxTanks)) {
    const toml::node* where = list->empty() ? n : list->get(kMaxTanks);
    p.error_at(where,
               "fuel.tank must list 1 to " + std::to_string(kMaxTanks) + " tanks, got " + std::to_string(list->size()));
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table& t = *list->get(i)->as_table();
    const std::string path = "fuel.tank[" + std::to_string(i) + "]";
    FuelTank tank;
    const Values v = p.read_keys(t, path, std::span(kTankKeys), tank);
    if (const std::string* name = v.text("name")) {
      const bool duplicate =
          std::any_of(out.tanks.begin(), out.tanks.end(), [&](const FuelTank& o) { return o.name == *name; });
      if (duplicate) p.error_at(t.get("name"), path + ".name must be unique, got \"" + *name + "\" twice");
      tank.name = *name;
    }
    const Number* cap = v.number("capacity_kg");
    const Number* init = v.number("initial_kg");
    if (init && cap && cap->v > 0.0) p.must(*init, init->v <= cap->v, "<=", "capacity_kg", cap->v);
    out.tanks.push_back(std::move(tank));
  }
}

void read_fuel(ProfileParser& p, const toml::table& root, AircraftProfile& out) {
  const Values v = p.read_table(root, "fuel", std::span(kFuelKeys), out);
  if (!v.table) return;
  const Number* idle = v.number("burn_idle_kg_per_h");
  const Number* cruise = v.number("burn_cruise_kg_per_h");
  if (idle && cruise) p.must(*cruise, cruise->v >= idle->v, ">=", "burn_idle_kg_per_h", idle->v);
  read_tanks(p, *v.table, out);
}

// The optional [instruments] table: each key overrides one RealInstrumentParams default.
void read_instruments(ProfileParser& p, const toml::table& root, AircraftProfile& out) {
  const toml::node* n = root.get("instruments");
  if (!n) return;
  const std::span keys(kInstrumentKeys);
  if (const toml::table* t = n->as_table())
    p.read_keys(*t, "instruments", keys, out.instrument_params);
  else
    p.table(root, "instruments", keys);  // reports "must be a table"
}

// The engine: [rpm] and [fuel] as the schema says, or none at all for `engine = "none"` (a
// glider), when those tables must be absent and the profile turns no RPM and burns nothing.
void read_engine(ProfileParser& p, const toml::table& root, const std::string* engine, AircraftProfile& out) {
  if (engine && *engine != "none")
    p.error_at(root.get("engine"),
               "engine must be \"none\" (leave it out for an aircraft with an engine), got \"" + *engine + "\"");
  if (!engine || *engine != "none") {
    read_rpm(p, root, out);
    read_fuel(p, root, out);
    return;
  }
  for (const std::string_view table : {"rpm", "fuel"})
    if (const toml::node* n = root.get(table))
      p.error_at(n,
                 "[" + std::string(table) + "] is for an engine, and this profile says engine = \"none\"; remove one");
  out.has_engine = false;
  out.rpm_idle = out.rpm_max = 0.0;
  out.burn_idle_kg_per_h = out.burn_cruise_kg_per_h = 0.0;
  out.tanks.clear();
}

void read_profile(ProfileParser& p, const toml::table& root, AircraftProfile& out) {
  const Values v = p.read_keys(root, "", std::span(kRootKeys), out);
  if (const std::string* name = v.text("name")) out.name = *name;
  read_airspeed(p, root, out);
  p.read_table(root, "altimeter", std::span(kAltimeterKeys), out);
  p.read_table(root, "vsi", std::span(kVsiKeys), out);
  p.read_table(root, "mach", std::span(kMachKeys), out);
  read_range(p, root, "oat", kOatKeys, out);
  read_range(p, root, "pressure", kPressureKeys, out);
  read_engine(p, root, v.text("engine"), out);
  read_instruments(p, root, out);
}

}  // namespace

std::span<const ProfileKey<RealInstrumentParams>> instrument_profile_keys() { return kInstrumentKeys; }

ProfileReadResult read_aircraft_profile_text(std::string_view text, const std::string& file_name) {
  ProfileReadResult result;
  if (std::optional<Diagnostic> d = find_non_ascii_outside_toml_strings(text, file_name)) {
    result.diagnostics.push_back(std::move(*d));  // never handed to toml++ (toml_guard.hpp)
    return result;
  }
  ProfileParser parser(file_name);
  try {
#if TOML_EXCEPTIONS
    const toml::table root = toml::parse(text, file_name);
    read_profile(parser, root, result.profile);
  } catch (const toml::parse_error& e) {
    parser.error_at(e.source(), "TOML syntax error: " + std::string(e.description()));
#else
    toml::parse_result parsed = toml::parse(text, file_name);
    if (!parsed)
      parser.error_at(parsed.error().source(), "TOML syntax error: " + std::string(parsed.error().description()));
    else
      read_profile(parser, parsed.table(), result.profile);
#endif
  } catch (const std::exception& e) {  // e.g. bad_alloc: still a diagnostic, never a throw
    parser.error_at(nullptr, std::string("cannot read the profile: ") + e.what());
  }
  result.diagnostics = std::move(parser.diagnostics());
  // Top to bottom, as an editor lists them; whole-file problems (line 0) first.
  std::stable_sort(result.diagnostics.begin(), result.diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  result.ok = !has_errors(result.diagnostics);
  if (!result.ok) result.profile = AircraftProfile{};  // never half a profile
  return result;
}

ProfileReadResult read_aircraft_profile_file(const std::string& path) {
  const auto fail = [&](std::string message) {
    ProfileReadResult r;
    r.diagnostics.push_back({path, 0, 0, Severity::Error, std::move(message)});
    return r;
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return fail("cannot read aircraft profile: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(std::string("cannot open aircraft profile: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return fail(std::string("cannot read aircraft profile: ") + std::strerror(errno));
  return read_aircraft_profile_text(text.str(), path);
}

namespace {

struct Bundled {
  std::string_view name;
  std::string_view file;  // the embedded file (the top CMakeLists.txt embeds it)
};
constexpr Bundled kBundled[] = {
    {kDefaultAircraftName, "assets/aircraft/default.toml"},
    {"glider", "assets/aircraft/glider.toml"},
    {"fast-trainer", "assets/aircraft/fast-trainer.toml"},
};

AircraftProfile read_embedded_profile(std::string_view file) {
  const auto text = embedded_file(file);
  if (!text) {
    std::fprintf(stderr, "gyropanel: internal error: %s is not compiled in\n", std::string(file).c_str());
    std::abort();
  }
  ProfileReadResult r = read_aircraft_profile_text(*text, std::string(file));
  if (!r.ok) {
    std::fprintf(stderr, "gyropanel: internal error: the built-in aircraft profile %s is invalid:\n",
                 std::string(file).c_str());
    for (const auto& d : r.diagnostics) std::fprintf(stderr, "  %s\n", format_diagnostic(d).c_str());
    std::abort();
  }
  return r.profile;
}

}  // namespace

const AircraftProfile& default_aircraft_profile() { return *bundled_aircraft_profile(kDefaultAircraftName); }

std::vector<std::string_view> bundled_aircraft_names() {
  std::vector<std::string_view> names;
  for (const Bundled& b : kBundled) names.push_back(b.name);
  return names;
}

const AircraftProfile* bundled_aircraft_profile(std::string_view name) {
  static const std::vector<AircraftProfile> profiles = [] {
    std::vector<AircraftProfile> v;
    for (const Bundled& b : kBundled) v.push_back(read_embedded_profile(b.file));
    return v;
  }();
  for (std::size_t i = 0; i < std::size(kBundled); ++i)
    if (kBundled[i].name == name) return &profiles[i];
  return nullptr;
}

bool looks_like_aircraft_name(std::string_view text) { return text.find_first_of("/\\.") == std::string_view::npos; }

std::string unknown_aircraft_message(std::string_view name) {
  std::string names, best;
  std::size_t best_d = std::string_view::npos;
  for (const Bundled& b : kBundled) {
    names += (names.empty() ? "" : ", ") + std::string(b.name);
    const std::size_t d = edit_distance(name, b.name, LetterCase::Ignored);
    if (d < best_d) best_d = d, best = std::string(b.name);
  }
  std::string msg = "unknown aircraft '" + std::string(name) + "' (the bundled ones are " + names +
                    "; anything else is a profile file, and there is no such file)";
  if (best_d <= std::max<std::size_t>(2, best.size() / 3)) msg += "; did you mean " + best + "?";
  return msg;
}

AircraftLookup find_aircraft_profile(std::string_view name_or_path, const std::string& relative_to) {
  AircraftLookup found;
  if (const AircraftProfile* bundled = bundled_aircraft_profile(name_or_path)) {
    found.read.ok = true;
    found.read.profile = *bundled;
    return found;
  }
  std::filesystem::path path{std::string(name_or_path)};
  if (path.is_relative() && !relative_to.empty()) path = std::filesystem::path(relative_to) / path;
  std::error_code ec;
  if (looks_like_aircraft_name(name_or_path) && !std::filesystem::exists(path, ec)) {
    found.not_found = true;
    found.read.diagnostics.push_back({path.string(), 0, 0, Severity::Error, unknown_aircraft_message(name_or_path)});
    return found;
  }
  found.read = read_aircraft_profile_file(path.string());
  return found;
}

}  // namespace gyropanel
