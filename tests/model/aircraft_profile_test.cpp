// Aircraft profiles: the shipped profiles are valid and suit the seed's flights; every field
// reaches the struct; bad profiles give located, complete diagnostics and never throw.
#include "gyropanel/model/aircraft_profile.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "gyropanel/model/embedded.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/units.hpp"
#include "support/test_support.hpp"

namespace gyropanel {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Every value distinct, so a field wired to the wrong key shows up.
constexpr const char* kValid = R"(name = "Test aircraft"

[airspeed]
max_kt = 180.5

[[airspeed.arc]]
from_kt = 40
to_kt = 80
colour = "white"

[[airspeed.arc]]
from_kt = 50
to_kt = 120
colour = "green"

[[airspeed.arc]]
from_kt = 120
to_kt = 160
colour = "yellow"

[[airspeed.arc]]
from_kt = 160
to_kt = 165
colour = "red"

[altimeter]
max_ft = 25000

[vsi]
max_fpm = 2500

[mach]
max = 0.45

[rpm]
dial_max = 3500
idle = 650
max = 2750
full_speed_kmh = 240

[oat]
min_c = -55
max_c = 45

[pressure]
min_hpa = 300
max_hpa = 1060

[fuel]
burn_idle_kg_per_h = 9
burn_cruise_kg_per_h = 31
cruise_speed_kmh = 210

[[fuel.tank]]
name = "left"
capacity_kg = 80
initial_kg = 70

[[fuel.tank]]
name = "right"
capacity_kg = 81
initial_kg = 71.5
)";

// kValid with the first occurrence of `from` replaced by `to`.
std::string valid_with(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

ProfileReadResult parse(const std::string& text) { return read_aircraft_profile_text(text, "test.toml"); }

// The one diagnostic whose message contains `needle` (fails if none or several).
const Diagnostic* find_diag(const ProfileReadResult& r, const std::string& needle) {
  const Diagnostic* found = nullptr;
  int count = 0;
  for (const auto& d : r.diagnostics)
    if (d.message.find(needle) != std::string::npos) found = &d, ++count;
  EXPECT_EQ(count, 1) << "diagnostics containing \"" << needle << "\"";
  return count == 1 ? found : nullptr;
}

std::string all_messages(const ProfileReadResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics)
    s += std::to_string(d.line) + ":" + std::to_string(d.column) + " " + d.message + "\n";
  return s;
}

// Fuel burn of the profile's model at a true airspeed (header: quadratic in TAS).
double burn_kg_per_h(const AircraftProfile& p, double tas_kmh) {
  const double k = tas_kmh / p.cruise_speed_kmh;
  return p.burn_idle_kg_per_h + (p.burn_cruise_kg_per_h - p.burn_idle_kg_per_h) * k * k;
}

// ---- a valid profile, field by field ----

TEST(AircraftProfileTest, EveryFieldIsRead) {
  const ProfileReadResult r = parse(kValid);
  ASSERT_TRUE(r.ok) << all_messages(r);
  EXPECT_TRUE(r.diagnostics.empty());
  const AircraftProfile& p = r.profile;
  EXPECT_EQ(p.name, "Test aircraft");
  EXPECT_DOUBLE_EQ(p.airspeed_max_kt, 180.5);
  ASSERT_EQ(p.airspeed_arcs.size(), 4u);
  EXPECT_DOUBLE_EQ(p.airspeed_arcs[0].from_kt, 40.0);
  EXPECT_DOUBLE_EQ(p.airspeed_arcs[0].to_kt, 80.0);
  EXPECT_EQ(p.airspeed_arcs[0].colour, SpeedArc::Colour::White);
  EXPECT_EQ(p.airspeed_arcs[1].colour, SpeedArc::Colour::Green);
  EXPECT_EQ(p.airspeed_arcs[2].colour, SpeedArc::Colour::Yellow);
  EXPECT_EQ(p.airspeed_arcs[3].colour, SpeedArc::Colour::Red);
  EXPECT_DOUBLE_EQ(p.airspeed_arcs[3].from_kt, 160.0);
  EXPECT_DOUBLE_EQ(p.airspeed_arcs[3].to_kt, 165.0);
  EXPECT_DOUBLE_EQ(p.altimeter_max_ft, 25000.0);
  EXPECT_DOUBLE_EQ(p.vsi_max_fpm, 2500.0);
  EXPECT_DOUBLE_EQ(p.mach_max, 0.45);
  EXPECT_DOUBLE_EQ(p.rpm_max_dial, 3500.0);
  EXPECT_DOUBLE_EQ(p.rpm_idle, 650.0);
  EXPECT_DOUBLE_EQ(p.rpm_max, 2750.0);
  EXPECT_DOUBLE_EQ(p.rpm_full_speed_kmh, 240.0);
  EXPECT_DOUBLE_EQ(p.oat_min_c, -55.0);
  EXPECT_DOUBLE_EQ(p.oat_max_c, 45.0);
  EXPECT_DOUBLE_EQ(p.pressure_min_hpa, 300.0);
  EXPECT_DOUBLE_EQ(p.pressure_max_hpa, 1060.0);
  EXPECT_DOUBLE_EQ(p.burn_idle_kg_per_h, 9.0);
  EXPECT_DOUBLE_EQ(p.burn_cruise_kg_per_h, 31.0);
  EXPECT_DOUBLE_EQ(p.cruise_speed_kmh, 210.0);
  ASSERT_EQ(p.tanks.size(), 2u);
  EXPECT_EQ(p.tanks[0].name, "left");
  EXPECT_DOUBLE_EQ(p.tanks[0].capacity_kg, 80.0);
  EXPECT_DOUBLE_EQ(p.tanks[0].initial_kg, 70.0);
  EXPECT_EQ(p.tanks[1].name, "right");
  EXPECT_DOUBLE_EQ(p.tanks[1].capacity_kg, 81.0);
  EXPECT_DOUBLE_EQ(p.tanks[1].initial_kg, 71.5);
  EXPECT_DOUBLE_EQ(p.total_initial_fuel_kg(), 141.5);
}

TEST(AircraftProfileTest, ArcsAreOptional) {
  std::string text = kValid;
  const auto from = text.find("[[airspeed.arc]]");
  const auto to = text.find("[altimeter]");
  text.erase(from, to - from);
  const ProfileReadResult r = parse(text);
  ASSERT_TRUE(r.ok) << all_messages(r);
  EXPECT_TRUE(r.profile.airspeed_arcs.empty());
}

TEST(AircraftProfileTest, InlineTablesAreAccepted) {
  std::string text =
      valid_with("cruise_speed_kmh = 210",
                 "cruise_speed_kmh = 210\ntank = [{ name = \"main\", capacity_kg = 100, initial_kg = 50 }]");
  text.erase(text.find("[[fuel.tank]]"));
  const ProfileReadResult r = parse(text);
  ASSERT_TRUE(r.ok) << all_messages(r);
  ASSERT_EQ(r.profile.tanks.size(), 1u);
  EXPECT_EQ(r.profile.tanks[0].name, "main");
}

// ---- the shipped profiles ----

TEST(AircraftProfileTest, DefaultProfileIsValidAndThreeTanked) {
  const auto text = embedded_file("assets/aircraft/default.toml");
  ASSERT_TRUE(text.has_value());
  const ProfileReadResult r = read_aircraft_profile_text(*text, "default.toml");
  ASSERT_TRUE(r.ok) << all_messages(r);
  EXPECT_TRUE(r.diagnostics.empty()) << all_messages(r);

  const AircraftProfile& p = default_aircraft_profile();
  EXPECT_EQ(p.name, r.profile.name);
  ASSERT_EQ(p.tanks.size(), 3u);  // the seed's panel shows three fuel dials
  EXPECT_EQ(p.tanks[0].name, "left");
  EXPECT_EQ(p.tanks[1].name, "centre");
  EXPECT_EQ(p.tanks[2].name, "right");
  for (const auto& t : p.tanks) EXPECT_DOUBLE_EQ(t.initial_kg, t.capacity_kg);  // "the fuel indicator is full"
  EXPECT_EQ(&p, &default_aircraft_profile());                                   // parsed once
}

TEST(AircraftProfileTest, EmbeddedDefaultMatchesTheFile) {
  const ProfileReadResult file = read_aircraft_profile_file(test::source_path("assets/aircraft/default.toml"));
  ASSERT_TRUE(file.ok) << all_messages(file);
  const AircraftProfile& p = default_aircraft_profile();
  EXPECT_EQ(file.profile.name, p.name);
  EXPECT_DOUBLE_EQ(file.profile.airspeed_max_kt, p.airspeed_max_kt);
  EXPECT_DOUBLE_EQ(file.profile.total_initial_fuel_kg(), p.total_initial_fuel_kg());
  EXPECT_EQ(file.profile.airspeed_arcs.size(), p.airspeed_arcs.size());
}

TEST(AircraftProfileTest, DefaultDialsSuitTheSeedFlights) {
  const AircraftProfile& p = default_aircraft_profile();
  // Flight 2 reaches 250 km/h (135 kt) and 27.5 km/h climbs occur (1504 fpm).
  EXPECT_GE(p.airspeed_max_kt, units::mps_to_kt(units::kmh_to_mps(250.0)));
  EXPECT_GE(p.vsi_max_fpm, units::mps_to_fpm(units::kmh_to_mps(50.0)));
  EXPECT_GE(p.altimeter_max_ft, units::m_to_ft(6000.0));
  EXPECT_GE(p.mach_max, 250.0 / 3.6 / 320.0);  // 250 km/h at 6 km
  EXPECT_GE(p.rpm_max_dial, p.rpm_max);
  EXPECT_LE(p.oat_min_c, -24.0);         // ISA at 6 km: -24 C
  EXPECT_LE(p.pressure_min_hpa, 472.0);  // ISA at 6 km: 472 hPa
  EXPECT_GE(p.pressure_max_hpa, 1013.25);
  // The longest seed flight (46 min) flown entirely at the highest burn still leaves fuel.
  EXPECT_GT(p.total_initial_fuel_kg(), burn_kg_per_h(p, 250.0) * 50.0 / 60.0);
  // The green arc covers the seed's usual 100-135 kt.
  bool green_ok = false;
  for (const auto& a : p.airspeed_arcs)
    if (a.colour == SpeedArc::Colour::Green && a.from_kt <= 54.0 && a.to_kt >= 135.0) green_ok = true;
  EXPECT_TRUE(green_ok);
}

TEST(AircraftProfileTest, FastTrainerIsValid) {
  const ProfileReadResult r = read_aircraft_profile_file(test::source_path("assets/aircraft/fast-trainer.toml"));
  ASSERT_TRUE(r.ok) << all_messages(r);
  EXPECT_EQ(r.profile.tanks.size(), 2u);
  EXPECT_GT(r.profile.airspeed_max_kt, default_aircraft_profile().airspeed_max_kt);
}

// ---- bad profiles on disk ----

ProfileReadResult read_bad(const std::string& name) {
  return read_aircraft_profile_file(test::source_path("tests/data/aircraft/" + name));
}

TEST(AircraftProfileTest, SyntaxErrorIsLocated) {
  const ProfileReadResult r = read_bad("syntax-error.toml");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  const Diagnostic& d = r.diagnostics[0];
  EXPECT_THAT(d.file, HasSubstr("syntax-error.toml"));
  EXPECT_EQ(d.line, 4);
  EXPECT_GT(d.column, 0);
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_THAT(d.message, HasSubstr("TOML syntax error"));
}

TEST(AircraftProfileTest, OverfullTankNamesKeyLimitAndValue) {
  const ProfileReadResult r = read_bad("overfull-tank.toml");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_messages(r);
  const Diagnostic& d = r.diagnostics[0];
  EXPECT_EQ(d.message, "fuel.tank[2].initial_kg must be <= capacity_kg (80), got 95");
  EXPECT_EQ(d.line, 48);
  EXPECT_EQ(d.column, 14);  // the value, after "initial_kg = "
  EXPECT_EQ(format_diagnostic(d).find(d.file), 0u);
}

TEST(AircraftProfileTest, EveryProblemIsReported) {
  const ProfileReadResult r = read_bad("many-problems.toml");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.diagnostics.size(), 11u) << all_messages(r);
  struct Expect {
    const char* text;
    int line;
  };
  for (const Expect& e : {
           Expect{"unknown key airspeed.max_kts; did you mean max_kt?", 5},
           Expect{"missing airspeed.max_kt", 4},
           Expect{"airspeed.arc[0].to_kt must be > from_kt (60), got 50", 9},
           Expect{"unknown key airspeed.arc[0].color; did you mean colour?", 10},
           Expect{"missing airspeed.arc[0].colour", 7},
           Expect{"altimeter.max_ft must be > 0, got -1", 13},
           Expect{"vsi.max_fpm must be a number (feet per minute), got \"fast\"", 16},
           Expect{"mach.max must be a finite number, got nan", 19},
           Expect{"rpm.max must be <= dial_max (2500), got 2700", 24},
           Expect{"oat.max_c must be > min_c (50), got -40", 29},
           Expect{"fuel.burn_cruise_kg_per_h must be >= burn_idle_kg_per_h (30), got 8", 37},
       }) {
    SCOPED_TRACE(e.text);
    const Diagnostic* d = find_diag(r, e.text);
    if (d) {
      EXPECT_EQ(d->line, e.line);
    }
  }
  // Listed top to bottom.
  for (std::size_t i = 1; i < r.diagnostics.size(); ++i) EXPECT_LE(r.diagnostics[i - 1].line, r.diagnostics[i].line);
}

TEST(AircraftProfileTest, MissingKeysAreErrorsNotDefaults) {
  const ProfileReadResult r = read_bad("missing-keys.toml");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.diagnostics.size(), 2u) << all_messages(r);
  if (const Diagnostic* d = find_diag(r, "missing table [rpm]")) {
    EXPECT_EQ(d->line, 0);
  }
  if (const Diagnostic* d = find_diag(r, "missing vsi.max_fpm")) {
    EXPECT_EQ(d->line, 10);
  }
}

TEST(AircraftProfileTest, AFifthTankIsAnErrorAtItsLine) {
  const ProfileReadResult r = read_bad("too-many-tanks.toml");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_messages(r);
  EXPECT_EQ(r.diagnostics[0].message, "fuel.tank must list 1 to 4 tanks, got 5");
  EXPECT_EQ(r.diagnostics[0].line, 51);  // the fifth tank
}

TEST(AircraftProfileTest, UnreadableFileIsADiagnostic) {
  const std::string missing = test::source_path("tests/data/aircraft/no-such-profile.toml");
  const ProfileReadResult r = read_aircraft_profile_file(missing);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].file, missing);
  EXPECT_EQ(r.diagnostics[0].line, 0);
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("cannot open"));

  const ProfileReadResult dir = read_aircraft_profile_file(test::source_path("tests/data/aircraft"));
  EXPECT_FALSE(dir.ok);
  ASSERT_EQ(dir.diagnostics.size(), 1u);
}

// ---- targeted mistakes in an otherwise valid profile ----

TEST(AircraftProfileTest, UnknownKeyFarFromAnyListsTheExpectedOnes) {
  const ProfileReadResult r = parse(valid_with("[airspeed]", "wingspan_m = 11\n\n[airspeed]"));
  EXPECT_FALSE(r.ok);
  const Diagnostic* d = find_diag(r, "unknown key wingspan_m");
  ASSERT_NE(d, nullptr);
  EXPECT_THAT(d->message, HasSubstr("expected one of: name, engine, airspeed"));
  EXPECT_EQ(d->line, 3);
  EXPECT_EQ(d->column, 1);
}

TEST(AircraftProfileTest, UnknownTableIsReported) {
  const ProfileReadResult r = parse(std::string(kValid) + "\n[propeller]\nblades = 2\n");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(find_diag(r, "unknown key propeller"), nullptr);
  // `engine` is a key, "none" or absent: a table of that name is said to be wrong as such.
  const ProfileReadResult e = parse(std::string(kValid) + "\n[engine]\nhp = 180\n");
  EXPECT_FALSE(e.ok);
  EXPECT_NE(find_diag(e, "engine must be a string"), nullptr);
}

TEST(AircraftProfileTest, BadColourIsNamed) {
  const ProfileReadResult r = parse(valid_with("colour = \"yellow\"", "colour = \"blue\""));
  EXPECT_FALSE(r.ok);
  const Diagnostic* d = find_diag(r, "airspeed.arc[2].colour must be one of white, green, yellow, red, got \"blue\"");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->line, 19);
}

TEST(AircraftProfileTest, ArcBeyondDialIsAnError) {
  const ProfileReadResult r = parse(valid_with("to_kt = 165", "to_kt = 190"));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(find_diag(r, "airspeed.arc[3].to_kt must be <= airspeed.max_kt (180.5), got 190"), nullptr);
}

TEST(AircraftProfileTest, WrongTypesAreNamed) {
  const ProfileReadResult r = parse(valid_with("max_kt = 180.5", "max_kt = true"));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(find_diag(r, "airspeed.max_kt must be a number (knots), got true"), nullptr);

  const ProfileReadResult s = parse(valid_with("name = \"Test aircraft\"", "name = 7"));
  EXPECT_NE(find_diag(s, "name must be a string, got 7"), nullptr);

  const ProfileReadResult t = parse("mach = 0.45\n" + valid_with("[mach]\nmax = 0.45", ""));
  EXPECT_NE(find_diag(t, "mach must be a table, got 0.45"), nullptr);

  const ProfileReadResult u = parse(valid_with("max_fpm = 2500", "max_fpm = inf"));
  EXPECT_NE(find_diag(u, "vsi.max_fpm must be a finite number, got inf"), nullptr);
}

TEST(AircraftProfileTest, TanksMustBeListedNamedOnceAndHoldNoMoreThanTheirCapacity) {
  std::string no_tanks = kValid;
  no_tanks.erase(no_tanks.find("[[fuel.tank]]"));
  const ProfileReadResult missing = parse(no_tanks);
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(find_diag(missing, "missing fuel.tank"), nullptr);

  std::string empty_list = no_tanks + "tank = []\n";
  const ProfileReadResult empty = parse(empty_list);
  EXPECT_FALSE(empty.ok);
  EXPECT_NE(find_diag(empty, "fuel.tank must list 1 to 4 tanks, got 0"), nullptr);

  const ProfileReadResult dup = parse(valid_with("name = \"right\"", "name = \"left\""));
  EXPECT_FALSE(dup.ok);
  EXPECT_NE(find_diag(dup, "fuel.tank[1].name must be unique, got \"left\" twice"), nullptr);

  const ProfileReadResult negative = parse(valid_with("initial_kg = 70", "initial_kg = -1"));
  EXPECT_NE(find_diag(negative, "fuel.tank[0].initial_kg must be >= 0, got -1"), nullptr);

  const ProfileReadResult zero_cap = parse(valid_with("capacity_kg = 80", "capacity_kg = 0"));
  EXPECT_NE(find_diag(zero_cap, "fuel.tank[0].capacity_kg must be > 0, got 0"), nullptr);
}

TEST(AircraftProfileTest, MaximumRpmMustBeAboveIdle) {
  const ProfileReadResult r = parse(valid_with("idle = 650", "idle = 2800"));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(find_diag(r, "rpm.max must be > idle (2800), got 2750"), nullptr);
}

TEST(AircraftProfileTest, FailedReadHandsOutNoHalfProfile) {
  const ProfileReadResult r = parse(valid_with("max_ft = 25000", "max_ft = 0"));
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.profile.tanks.empty());
  EXPECT_TRUE(r.profile.name.empty());
  for (const auto& d : r.diagnostics) EXPECT_EQ(d.file, "test.toml");
}

// ---- the [instruments] schema: a new key is one line in kInstrumentKeys ----

TEST(AircraftProfileTest, EveryInstrumentParameterIsAKeyWhoseDefaultIsInItsRange) {
  const auto keys = instrument_profile_keys();
  EXPECT_EQ(keys.size() * sizeof(double), sizeof(RealInstrumentParams));  // no field left out
  const RealInstrumentParams defaults;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    SCOPED_TRACE(std::string(keys[i].name));
    EXPECT_TRUE(keys[i].optional);
    EXPECT_TRUE(keys[i].bound.accepts(defaults.*keys[i].into));
    EXPECT_LT(keys[i].bound.lo, keys[i].bound.hi);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_NE(keys[i].name, keys[j].name);
      EXPECT_NE(keys[i].into, keys[j].into);
    }
  }
}

TEST(AircraftProfileTest, EveryInstrumentKeyReadsRangeChecksAtItsLineAndRoundTrips) {
  const std::string profile = std::string(kValid) + "\n[instruments]\n";
  const int table_line = int(std::count(profile.begin(), profile.end(), '\n'));
  for (const ProfileKey<RealInstrumentParams>& k : instrument_profile_keys()) {
    SCOPED_TRACE(std::string(k.name));
    const double inside = 0.25 * k.bound.lo + 0.75 * k.bound.hi;
    const ProfileReadResult r = parse(profile + std::string(k.name) + " = " + number_text(inside) + "\n");
    ASSERT_TRUE(r.ok) << all_messages(r);
    EXPECT_EQ(r.profile.instrument_params.*k.into, inside);
    RealInstrumentParams others = r.profile.instrument_params;
    others.*k.into = RealInstrumentParams{}.*k.into;
    EXPECT_EQ(std::memcmp(&others, &default_aircraft_profile().instrument_params, sizeof others), 0)
        << "the key set another field too";

    const double below = k.bound.lo - (k.bound.hi - k.bound.lo);
    const ProfileReadResult bad = parse(profile + "\n" + std::string(k.name) + " = " + number_text(below) + "\n");
    ASSERT_EQ(bad.diagnostics.size(), 1u) << all_messages(bad);
    EXPECT_EQ(bad.diagnostics[0].line, table_line + 2);
    EXPECT_EQ(bad.diagnostics[0].column, int(k.name.size()) + 4);  // the value, after "name = "
    EXPECT_EQ(bad.diagnostics[0].message, "instruments." + std::string(k.name) + " must be in " +
                                              number_text(k.bound.lo) + " .. " + number_text(k.bound.hi) + ", got " +
                                              number_text(below));
  }
}

TEST(AircraftProfileTest, AMisspeltInstrumentKeyIsNamedWithTheClosestOne) {
  const ProfileReadResult r = parse(std::string(kValid) + "\n[instruments]\ncompass_dampng = 0.4\n");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(find_diag(r, "unknown key instruments.compass_dampng; did you mean compass_damping?"), nullptr);
}

TEST(AircraftProfileTest, GarbageNeverThrows) {
  for (const char* text : {"", "\x01\x02\xff", "[[[", "a = 1\na = 2", "name = \"x\"\n[fuel]\ntank = 5",
                           "airspeed = [1, 2]", "[airspeed]\narc = 3"}) {
    ProfileReadResult r;
    EXPECT_NO_THROW(r = parse(text)) << text;
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.diagnostics.empty());
  }
}

// ---- bundled profiles by name, and a profile without an engine ----

TEST(AircraftProfileTest, BundledProfilesHaveNames) {
  EXPECT_THAT(bundled_aircraft_names(), ::testing::ElementsAre("trainer", "glider", "fast-trainer"));
  EXPECT_EQ(bundled_aircraft_profile("trainer"), &default_aircraft_profile());
  ASSERT_NE(bundled_aircraft_profile("fast-trainer"), nullptr);
  EXPECT_EQ(bundled_aircraft_profile("fast-trainer")->name, "Turboprop trainer");
  EXPECT_EQ(bundled_aircraft_profile("Glider"), nullptr);  // names are exact
  EXPECT_EQ(bundled_aircraft_profile("default"), nullptr);
}

TEST(AircraftProfileTest, TheGliderHasNoEngineAndItsPolar) {
  const ProfileReadResult file = read_aircraft_profile_file(test::source_path("assets/aircraft/glider.toml"));
  ASSERT_TRUE(file.ok) << all_messages(file);
  const AircraftProfile* g = bundled_aircraft_profile("glider");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->name, file.profile.name);
  EXPECT_FALSE(g->has_engine);
  EXPECT_TRUE(g->tanks.empty());
  EXPECT_EQ(g->rpm_idle, 0.0);
  EXPECT_EQ(g->rpm_max, 0.0);
  EXPECT_EQ(g->burn_cruise_kg_per_h, 0.0);
  const RealInstrumentParams& q = g->instrument_params;
  EXPECT_DOUBLE_EQ(q.wing_area_m2, 10.5);
  EXPECT_GE(q.mass_kg, 330.0);
  EXPECT_LE(q.mass_kg, 450.0);
  // The polar: best glide 1 / (2 sqrt(CD0 k)) about 42, at about 100 km/h in sea-level air.
  EXPECT_NEAR(1.0 / (2.0 * std::sqrt(q.cd0 * q.induced_drag_k)), 42.0, 1.0);
  const double cl_best = std::sqrt(q.cd0 / q.induced_drag_k);
  const double v_best_kmh =
      units::mps_to_kmh(std::sqrt(2.0 * q.mass_kg * 9.80665 / (1.225 * q.wing_area_m2 * cl_best)));
  EXPECT_NEAR(v_best_kmh, 100.0, 5.0);
  // VNE (the red arc's start) about 135 kt.
  EXPECT_TRUE(std::any_of(g->airspeed_arcs.begin(), g->airspeed_arcs.end(), [](const SpeedArc& a) {
    return a.colour == SpeedArc::Colour::Red && std::abs(a.from_kt - 135.0) <= 2.0;
  }));
  EXPECT_DOUBLE_EQ(default_aircraft_profile().has_engine, true);
}

// The glider's file with `text` put over its engine line.
std::string glider_text_with(const std::string& engine_part) {
  std::string text(*embedded_file("assets/aircraft/glider.toml"));
  const std::string line = "engine = \"none\"\n";
  const std::size_t at = text.find(line);
  EXPECT_NE(at, std::string::npos);
  return text.replace(at, line.size(), engine_part);
}

TEST(AircraftProfileTest, ANoEngineProfileMayNotHaveRpmOrFuel) {
  const std::string text = glider_text_with("engine = \"none\"\n") +
                           "\n[rpm]\ndial_max = 3000\nidle = 700\nmax = 2700\nfull_speed_kmh = 250\n";
  const ProfileReadResult r = read_aircraft_profile_text(text, "g.toml");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u) << all_messages(r);
  EXPECT_THAT(r.diagnostics[0].message, HasSubstr("[rpm] is for an engine"));
  EXPECT_GT(r.diagnostics[0].line, 0);
}

TEST(AircraftProfileTest, TheEngineKeyIsNoneOrAbsent) {
  const ProfileReadResult bad = read_aircraft_profile_text(glider_text_with("engine = \"nil\"\n"), "g.toml");
  EXPECT_FALSE(bad.ok);
  EXPECT_THAT(all_messages(bad), HasSubstr("engine must be \"none\""));
  // Without the key the glider's file lacks the engine's tables: each is named.
  const ProfileReadResult absent = read_aircraft_profile_text(glider_text_with(""), "g.toml");
  EXPECT_FALSE(absent.ok);
  EXPECT_THAT(all_messages(absent), HasSubstr("missing table [rpm]"));
  EXPECT_THAT(all_messages(absent), HasSubstr("missing table [fuel]"));
  const ProfileReadResult number = read_aircraft_profile_text(glider_text_with("engine = 0\n"), "g.toml");
  EXPECT_THAT(all_messages(number), HasSubstr("engine must be a string"));
}

TEST(AircraftProfileTest, FindAircraftTakesANameOrAFile) {
  EXPECT_TRUE(find_aircraft_profile("glider").read.ok);
  const AircraftLookup file = find_aircraft_profile(test::source_path("assets/aircraft/fast-trainer.toml"));
  ASSERT_TRUE(file.read.ok) << all_messages(file.read);
  EXPECT_EQ(file.read.profile.name, "Turboprop trainer");
  const AircraftLookup relative = find_aircraft_profile("fast-trainer.toml", test::source_path("assets/aircraft"));
  EXPECT_TRUE(relative.read.ok) << all_messages(relative.read);
  const AircraftLookup typo = find_aircraft_profile("gldier");
  EXPECT_TRUE(typo.not_found);
  EXPECT_FALSE(typo.read.ok);
  EXPECT_THAT(all_messages(typo.read), HasSubstr("unknown aircraft 'gldier' (the bundled ones are trainer, glider, "
                                                 "fast-trainer; anything else is a profile file"));
  EXPECT_THAT(all_messages(typo.read), HasSubstr("did you mean glider?"));
  EXPECT_THAT(unknown_aircraft_message("zzzzzzzzzz"), Not(HasSubstr("did you mean")));
  // A path is a file: a missing one is the reader's error, not an unknown name.
  const AircraftLookup missing = find_aircraft_profile("/nonexistent/glider.toml");
  EXPECT_FALSE(missing.not_found);
  EXPECT_THAT(all_messages(missing.read), HasSubstr("cannot open aircraft profile"));
}

}  // namespace
}  // namespace gyropanel
