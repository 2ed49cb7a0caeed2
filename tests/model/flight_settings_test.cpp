// Flight settings: the `#!` lines above a table's header, their errors at FILE:LINE:COL, the
// round trip through format_setting_lines, and the UTC times against known dates.
#include "gyropanel/model/flight_settings.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "gyropanel/model/table_reader.hpp"
#include "support/test_support.hpp"

namespace gyropanel {
namespace {

constexpr const char* kTable =
    "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n"
    "0,0,0,0\n"
    "100,0,0,1\n";

TableReadResult read_settings_table(const std::string& text) { return read_table_text(text, "t.csv"); }

std::string only_message(const std::string& text) {
  const TableReadResult r = read_settings_table(text);
  EXPECT_EQ(r.diagnostics.size(), 1u);
  return r.diagnostics.empty() ? "" : format_diagnostic(r.diagnostics.front());
}

TEST(FlightSettings, ATableWithoutSettingsHasTheSeedsWorld) {
  const TableReadResult r = read_settings_table(kTable);
  ASSERT_TRUE(r.plan);
  EXPECT_EQ(r.plan->settings, FlightSettings{});
  EXPECT_FALSE(r.plan->settings.start_time_unix_ms);
  EXPECT_EQ(r.plan->settings.start_or_default_unix_ms(), kDefaultStartTimeUnixMs);
}

TEST(FlightSettings, EverySettingIsReadWithItsUnit) {
  const TableReadResult r = read_settings_table(
      "# A day in Innsbruck\n"
      "#! origin_lat_deg = 47.2603\n"
      "#!origin_lon_deg=11.3439\n"
      "  #! field_elevation_m = 581\n"
      "#! start_time_utc = 2026-05-01T09:30:15Z\n"
      "#! qnh_hpa = 1002.5\n"
      "#! isa_dev_c = -12\n"
      "#! kollsman_hpa = 1013.25\n"
      "#! variation_deg = 4.5\n"
      "#! dip_deg = 64\n"
      "#! fail = vacuum@600\n"
      "#! fail = pitot@90.5\n"
      "#! track = ../tracks/innsbruck.gpx\n"
      "#! aircraft = glider\n" +
      std::string(kTable));
  ASSERT_TRUE(r.plan) << (r.diagnostics.empty() ? "" : format_diagnostic(r.diagnostics[0]));
  EXPECT_TRUE(r.diagnostics.empty());
  const FlightSettings& s = r.plan->settings;
  EXPECT_DOUBLE_EQ(s.environment.origin_lat_deg, 47.2603);
  EXPECT_DOUBLE_EQ(s.environment.origin_lon_deg, 11.3439);
  EXPECT_DOUBLE_EQ(s.environment.field_elevation_m, 581);
  EXPECT_EQ(s.start_time_unix_ms, 1777627815000LL);  // date -u -d 2026-05-01T09:30:15Z +%s
  EXPECT_DOUBLE_EQ(s.environment.qnh_hpa, 1002.5);
  EXPECT_DOUBLE_EQ(s.environment.isa_dev_c, -12);
  EXPECT_EQ(s.environment.kollsman_hpa, 1013.25);
  EXPECT_EQ(s.environment.variation_deg, 4.5);
  EXPECT_EQ(s.environment.dip_deg, 64);
  ASSERT_EQ(s.environment.failures.size(), 2u);
  EXPECT_EQ(s.environment.failures[0], (Failure{FailureKind::Vacuum, 600}));
  EXPECT_EQ(s.environment.failures[1], (Failure{FailureKind::Pitot, 90.5}));
  EXPECT_EQ(s.track, "../tracks/innsbruck.gpx");
  EXPECT_EQ(s.aircraft, "glider");
}

TEST(FlightSettings, TheAircraftIsABundledNameOrAFileNextToTheTable) {
  EXPECT_EQ(only_message("#! aircraft = gldier\n" + std::string(kTable)),
            "t.csv:1:15: error: unknown aircraft 'gldier' (the bundled ones are trainer, glider, fast-trainer; "
            "anything else is a profile file, and there is no such file); did you mean glider?");
  EXPECT_FALSE(read_settings_table("#! aircraft = gldier\n" + std::string(kTable)).plan);
  // A path is taken from the table's folder.
  const std::string table = test::source_path("assets/aircraft/t.csv");
  const TableReadResult r = read_table_text("#! aircraft = fast-trainer.toml\n" + std::string(kTable), table);
  ASSERT_TRUE(r.plan) << (r.diagnostics.empty() ? "" : format_diagnostic(r.diagnostics[0]));
  EXPECT_EQ(r.plan->settings.aircraft, "fast-trainer.toml");
  EXPECT_EQ(only_message("#! aircraft = fast-trainer.toml\n" + std::string(kTable)),  // not next to t.csv
            "t.csv:1:15: error: aircraft: there is no profile file fast-trainer.toml");
}

TEST(FlightSettings, AppliesAsTheManeuversDoNotChange) {
  const TableReadResult plain = read_settings_table(kTable);
  const TableReadResult with = read_settings_table("#! qnh_hpa = 990\n" + std::string(kTable));
  ASSERT_TRUE(plain.plan && with.plan);
  ASSERT_EQ(plain.plan->maneuvers.size(), with.plan->maneuvers.size());
  EXPECT_EQ(with.plan->maneuvers[1].v_hor_mps, plain.plan->maneuvers[1].v_hor_mps);
  EXPECT_EQ(with.plan->maneuvers[1].source_line, plain.plan->maneuvers[1].source_line + 1);
}

TEST(FlightSettings, SpreadsheetPaddingIsAccepted) {
  const TableReadResult r = read_settings_table("#! qnh_hpa = 1002,,,\n" + std::string(kTable));
  ASSERT_TRUE(r.plan);
  EXPECT_DOUBLE_EQ(r.plan->settings.environment.qnh_hpa, 1002);
}

TEST(FlightSettings, ALineASpreadsheetQuotedIsReadWithItsDecimalComma) {
  const TableReadResult r =
      read_settings_table("\"#! origin_lon_deg = 7,25\",,,\n\"#! fail = pitot@90\",,,\n" + std::string(kTable));
  ASSERT_TRUE(r.plan) << (r.diagnostics.empty() ? "" : format_diagnostic(r.diagnostics.front()));
  EXPECT_TRUE(r.diagnostics.empty());
  EXPECT_DOUBLE_EQ(r.plan->settings.environment.origin_lon_deg, 7.25);
  ASSERT_EQ(r.plan->settings.environment.failures.size(), 1u);
  EXPECT_EQ(r.plan->settings.environment.failures[0].kind, FailureKind::Pitot);
}

TEST(FlightSettings, AQuotedLinesErrorsCountTheQuoteInTheirColumn) {
  EXPECT_EQ(only_message("\"#! qnh_hpa = 10o2\",,\n" + std::string(kTable)).substr(0, 24), "t.csv:1:15: error: qnh_h");
  EXPECT_EQ(only_message("  \"#! qnh = 1002\"\n" + std::string(kTable)).substr(0, 40),
            "t.csv:1:7: error: unknown setting 'qnh' ");
}

TEST(FlightSettings, SplittingAQuotedLineGivesTheValueUnquotedAndWhereItIsWritten) {
  const std::string line = "\"#! track = a\"\"b,c.gpx \",,";
  const std::optional<SettingLineParts> parts = split_setting_line(line);
  ASSERT_TRUE(parts);
  EXPECT_TRUE(parts->quoted);
  EXPECT_EQ(parts->key, "track");
  EXPECT_EQ(parts->value, "a\"b,c.gpx");
  EXPECT_EQ(line.substr(parts->value_begin, parts->value_end - parts->value_begin), "a\"\"b,c.gpx");
  EXPECT_EQ(setting_value_as_written(*parts, "x\"y.gpx"), "x\"\"y.gpx");
  EXPECT_FALSE(split_setting_line("\"#! qnh_hpa = 1002\",x"));  // a cell after it: a record
  EXPECT_FALSE(split_setting_line("\"# a note, not a setting\""));
  EXPECT_FALSE(split_setting_line("\"#! qnh_hpa = 1002"));  // not closed on its line
}

TEST(FlightSettings, ErrorsNameTheLineAndTheColumnOfTheKeyOrTheValue) {
  EXPECT_EQ(only_message("#! qnh = 1002\n" + std::string(kTable)),
            "t.csv:1:4: error: unknown setting 'qnh' (the settings are origin_lat_deg, origin_lon_deg, "
            "field_elevation_m, start_time_utc, qnh_hpa, isa_dev_c, kollsman_hpa, variation_deg, dip_deg, fail, "
            "track, aircraft, wind, turbulence, turbulence_seed)");
  EXPECT_EQ(only_message("# x\n#! qnh_hpa = 10o2\n" + std::string(kTable)).substr(0, 24), "t.csv:2:14: error: qnh_h");
  EXPECT_EQ(only_message("#! origin_lat_deg = 91\n" + std::string(kTable)),
            "t.csv:1:21: error: latitude 91 deg is outside -90 .. 90 deg");
  EXPECT_EQ(only_message("#! qnh_hpa 1002\n" + std::string(kTable)),
            "t.csv:1:4: error: a setting line is '#! key = value', e.g. '#! qnh_hpa = 1002'; this one has no '='");
  EXPECT_EQ(only_message("#! dip_deg =\n" + std::string(kTable)), "t.csv:1:13: error: dip_deg has no value");
  EXPECT_EQ(only_message("#! fail = vaccum@60\n" + std::string(kTable)),
            "t.csv:1:11: error: fail: unknown failure 'vaccum' (vacuum, pitot, static or electrical)");
  EXPECT_EQ(only_message("#! start_time_utc = 2026-13-01T00:00:00Z\n" + std::string(kTable)),
            "t.csv:1:21: error: start_time_utc '2026-13-01T00:00:00Z' is not a UTC time like 2026-05-01T09:30:00Z");
  EXPECT_EQ(only_message("#! qnh_hpa = 1000\n#! qnh_hpa = 1001\n" + std::string(kTable)),
            "t.csv:2:4: error: qnh_hpa is set twice (first on line 1)");
}

TEST(FlightSettings, ASettingBelowTheHeaderIsAnErrorSoThereIsOnePlace) {
  EXPECT_EQ(only_message("v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n#! qnh_hpa = 1000\n100,0,0,1\n"),
            "t.csv:3:1: error: settings go above the header line (line 1), with the others; move this line up");
}

TEST(FlightSettings, ErrorsMakeTheTableRefusedAndWarningsDoNot) {
  EXPECT_FALSE(read_settings_table("#! qnh_hpa = 700\n" + std::string(kTable)).plan);
  // QNH outside the altimeter's window with no setting given: a warning, the flight flies.
  const TableReadResult r = read_settings_table("#! qnh_hpa = 1060\n" + std::string(kTable));
  ASSERT_TRUE(r.plan);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Warning);
  EXPECT_EQ(r.diagnostics[0].line, 1);
}

TEST(FlightSettings, FormattedLinesReadBackToTheSameSettings) {
  FlightSettings s;
  s.environment.origin_lat_deg = -33.9461;
  s.environment.origin_lon_deg = 151.1772;
  s.environment.field_elevation_m = 6.4;
  s.environment.qnh_hpa = 1021.7;
  s.environment.isa_dev_c = 0.1;
  s.environment.dip_deg = -64.25;
  s.environment.failures = {{FailureKind::Static, 1200}, {FailureKind::Electrical, 0.05}};
  s.start_time_unix_ms = 1700000000123;
  s.track = "sydney.igc";
  s.aircraft = "fast-trainer";
  const std::string lines = format_setting_lines(s);
  const TableReadResult r = read_settings_table(lines + kTable);
  ASSERT_TRUE(r.plan) << lines;
  EXPECT_EQ(r.plan->settings, s) << lines;
  EXPECT_EQ(format_setting_lines(FlightSettings{}), "");
}

TEST(FlightSettings, UtcTimesMatchKnownDatesAndRefuseImpossibleOnes) {
  EXPECT_EQ(parse_utc_iso("1970-01-01T00:00:00Z"), 0);
  EXPECT_EQ(parse_utc_iso("2000-01-01T00:00:00Z"), kDefaultStartTimeUnixMs);
  EXPECT_EQ(parse_utc_iso("2024-02-29T23:59:59.5Z"), 1709251199500LL);
  EXPECT_EQ(parse_utc_iso("1969-12-31T23:59:59Z"), -1000);
  EXPECT_FALSE(parse_utc_iso("2023-02-29T00:00:00Z"));
  EXPECT_FALSE(parse_utc_iso("2024-01-01T24:00:00Z"));
  EXPECT_FALSE(parse_utc_iso("2024-01-01 00:00:00Z"));
  EXPECT_FALSE(parse_utc_iso("2024-01-01T00:00:00"));
  EXPECT_FALSE(parse_utc_iso("2024-01-01T00:00:00+01:00"));
  EXPECT_FALSE(parse_utc_iso("2024-01-01T00:00:00.Z"));
  EXPECT_EQ(format_utc_iso(1709251199500LL), "2024-02-29T23:59:59.500Z");
  EXPECT_EQ(format_utc_iso(-1000), "1969-12-31T23:59:59Z");
  for (long long ms : {0LL, 951782400000LL, 4102444800000LL, 1777627815250LL, -86400001LL})
    EXPECT_EQ(parse_utc_iso(format_utc_iso(ms)), ms) << ms;
}

}  // namespace
}  // namespace gyropanel
