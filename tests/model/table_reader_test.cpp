// The maneuver-table reader: the bundled flights, each kind of good and bad input with its
// exact message and position, the below-departure warning, and the sample/corpus files.
#include "gyropanel/model/table_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gyropanel/model/units.hpp"
#include "support/test_support.hpp"

namespace gyropanel {
namespace {

namespace fs = std::filesystem;
using test::flight_path;
using test::read_bytes;
using test::source_path;

constexpr const char* kHeader = "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n";

TableReadResult read(const std::string& text) { return read_table_text(text, "t.csv"); }

std::vector<std::string> formatted(const TableReadResult& r) {
  std::vector<std::string> out;
  for (const auto& d : r.diagnostics) out.push_back(format_diagnostic(d));
  return out;
}

// The only diagnostic of `text`, which must be an error.
Diagnostic only_error(const std::string& text) {
  const TableReadResult r = read(text);
  EXPECT_FALSE(r.plan.has_value());
  EXPECT_EQ(r.diagnostics.size(), 1u) << ::testing::PrintToString(formatted(r));
  if (r.diagnostics.empty()) return {};
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Error);
  return r.diagnostics[0];
}

// ---------------------------------------------------------------- good tables

TEST(TableReaderFlights, Flight1MatchesTheTableInSiUnits) {
  const TableReadResult r = read_table_file(flight_path("flight1.csv"));
  ASSERT_TRUE(r.plan.has_value()) << ::testing::PrintToString(formatted(r));
  EXPECT_TRUE(r.diagnostics.empty());
  const FlightPlan& p = *r.plan;
  EXPECT_EQ(p.name, flight_path("flight1.csv"));
  ASSERT_EQ(p.maneuvers.size(), 8u);
  EXPECT_EQ(p.maneuver_count(), 7);
  EXPECT_FALSE(p.has_roll);
  EXPECT_FALSE(p.has_pitch);

  const Maneuver& m0 = p.maneuvers[0];
  EXPECT_DOUBLE_EQ(m0.heading_deg, -5.0);
  EXPECT_DOUBLE_EQ(m0.duration_s, 0.0);
  EXPECT_EQ(m0.source_line, 4);

  const Maneuver& m7 = p.maneuvers[7];
  EXPECT_DOUBLE_EQ(m7.v_hor_mps, 95.45 / 3.6);
  EXPECT_NEAR(m7.v_hor_mps, 26.5139, 1e-4);
  EXPECT_DOUBLE_EQ(m7.v_vert_mps, 8.75 / 3.6);
  EXPECT_DOUBLE_EQ(m7.heading_deg, -270.0);
  EXPECT_DOUBLE_EQ(m7.duration_s, 18.75 * 60.0);
  EXPECT_FALSE(m7.roll_deg.has_value());
  EXPECT_FALSE(m7.pitch_deg.has_value());
  EXPECT_EQ(m7.source_line, 11);

  EXPECT_DOUBLE_EQ(p.maneuvers[5].v_vert_mps, units::kmh_to_mps(-5.20));
  EXPECT_DOUBLE_EQ(p.maneuvers[5].heading_deg, -360.0);  // not wrapped
  EXPECT_NEAR(p.total_duration_s(), (2.50 + 2.35 + 3.25 + 7.50 + 6.55 + 5.25 + 18.75) * 60, 1e-9);
}

TEST(TableReaderFlights, AllBundledFlightsParseWithoutDiagnostics) {
  const std::pair<const char*, int> flights[] = {
      {"flight1.csv", 7}, {"flight2.csv", 7}, {"flight3.csv", 7}, {"standard-rate-360.csv", 7}, {"climb-3000m.csv", 5}};
  for (const auto& [name, count] : flights) {
    const TableReadResult r = read_table_file(flight_path(name));
    ASSERT_TRUE(r.plan.has_value()) << name << ": " << ::testing::PrintToString(formatted(r));
    EXPECT_TRUE(r.diagnostics.empty()) << name << ": " << ::testing::PrintToString(formatted(r));
    EXPECT_EQ(r.plan->maneuver_count(), count) << name;
  }
}

TEST(TableReaderFlights, NotesAreRead) {
  const TableReadResult r = read_table_file(flight_path("standard-rate-360.csv"));
  ASSERT_TRUE(r.plan.has_value());
  EXPECT_EQ(r.plan->maneuvers[0].note, "Lined up on the runway");
  EXPECT_EQ(r.plan->maneuvers[6].note, "Standard-rate turn right through 360 degrees");
  EXPECT_DOUBLE_EQ(r.plan->maneuvers[6].heading_deg, 360.0);
  EXPECT_DOUBLE_EQ(r.plan->maneuvers[6].duration_s, 120.0);
}

TEST(TableReaderGood, ReadsAByteOrderMarkCrlfAndQuotedNotes) {
  const std::string text =
      "\xEF\xBB\xBFv_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\r\n"
      "0,0,0,0,\"Start, on the \"\"ramp\"\"\"\r\n"
      "100,0,0,1,cruise\n"
      "\r\n"
      "120,5,45,2.5,\"two\r\nlines\"\r\n"
      "130,0,45,1,\"\"\r\n";
  const TableReadResult r = read(text);
  ASSERT_TRUE(r.plan.has_value()) << ::testing::PrintToString(formatted(r));
  EXPECT_TRUE(r.diagnostics.empty());
  const auto& ms = r.plan->maneuvers;
  ASSERT_EQ(ms.size(), 4u);
  EXPECT_EQ(ms[0].note, "Start, on the \"ramp\"");
  EXPECT_EQ(ms[1].note, "cruise");
  EXPECT_EQ(ms[2].note, "two\r\nlines");
  EXPECT_EQ(ms[3].note, "");
  EXPECT_EQ(ms[2].source_line, 5);
  EXPECT_EQ(ms[3].source_line, 7);
  EXPECT_DOUBLE_EQ(ms[2].duration_s, 150.0);
}

TEST(TableReaderGood, ReadsTheSettingLinesASpreadsheetQuotedAboveTheHeader) {
  const TableReadResult r = read_table_file(source_path("tests/data/tables/good-quoted-settings.csv"));
  ASSERT_TRUE(r.plan.has_value());
  EXPECT_TRUE(r.diagnostics.empty());
  EXPECT_DOUBLE_EQ(r.plan->settings.environment.origin_lat_deg, 47.2603);
  EXPECT_DOUBLE_EQ(r.plan->settings.environment.origin_lon_deg, 11.3439);
  ASSERT_EQ(r.plan->settings.environment.failures.size(), 1u);
  EXPECT_EQ(r.plan->maneuvers.size(), 2u);
  EXPECT_EQ(r.plan->maneuvers[1].note, "Climb, then level");
}

TEST(TableReaderGood, ReadsTheSampleFileWithBomAndCrlf) {
  const TableReadResult r = read_table_file(source_path("tests/data/tables/good-bom-crlf.csv"));
  ASSERT_TRUE(r.plan.has_value()) << ::testing::PrintToString(formatted(r));
  EXPECT_EQ(r.plan->maneuvers[0].note, "Start, on the \"ramp\"");
  EXPECT_EQ(r.plan->maneuvers[2].note, "two\r\nlines");
}

TEST(TableReaderGood, ReadsColumnsInAnyOrderWithRollPitchAndSpaces) {
  const TableReadResult r = read_table_file(source_path("tests/data/tables/good-all-columns.csv"));
  ASSERT_TRUE(r.plan.has_value()) << ::testing::PrintToString(formatted(r));
  const FlightPlan& p = *r.plan;
  EXPECT_TRUE(p.has_roll);
  EXPECT_TRUE(p.has_pitch);
  ASSERT_EQ(p.maneuvers.size(), 4u);
  const Maneuver& m2 = p.maneuvers[2];
  EXPECT_EQ(m2.note, "Climbing turn to the \"west\"");
  EXPECT_DOUBLE_EQ(m2.duration_s, 120.0);
  EXPECT_DOUBLE_EQ(m2.heading_deg, -90.0);
  EXPECT_DOUBLE_EQ(m2.v_hor_mps, 50.0);
  EXPECT_DOUBLE_EQ(m2.v_vert_mps, 12.0 / 3.6);
  ASSERT_TRUE(m2.roll_deg.has_value());
  EXPECT_DOUBLE_EQ(*m2.roll_deg, -25.0);
  ASSERT_TRUE(m2.pitch_deg.has_value());
  EXPECT_DOUBLE_EQ(*m2.pitch_deg, 5.0);
  EXPECT_EQ(m2.source_line, 8);
  EXPECT_EQ(p.maneuvers[1].note, "Take-off roll");  // unquoted notes are trimmed
}

TEST(TableReaderGood, ManeuverColumnIsOptional) {
  const TableReadResult r = read(std::string(kHeader) + "0,0,0,0\n100,0,10,1\n");
  ASSERT_TRUE(r.plan.has_value());
  EXPECT_EQ(r.plan->maneuver_count(), 1);
  EXPECT_EQ(r.plan->name, "t.csv");
}

TEST(TableReaderGood, NumberSpellingsThatAreAccepted) {
  const TableReadResult r = read(std::string(kHeader) + " 0 ,-0,\t+5 ,0\n.5,5.,1e2,1.5E-1\n");
  ASSERT_TRUE(r.plan.has_value()) << ::testing::PrintToString(formatted(r));
  const auto& ms = r.plan->maneuvers;
  EXPECT_DOUBLE_EQ(ms[0].heading_deg, 5.0);
  EXPECT_DOUBLE_EQ(ms[1].v_hor_mps, 0.5 / 3.6);
  EXPECT_DOUBLE_EQ(ms[1].v_vert_mps, 5.0 / 3.6);
  EXPECT_DOUBLE_EQ(ms[1].heading_deg, 100.0);
  EXPECT_DOUBLE_EQ(ms[1].duration_s, 9.0);
}

TEST(TableReaderGood, SpreadsheetEmptyRowsAreSkipped) {
  const TableReadResult r = read(std::string(kHeader) + "0,0,0,0\n,,,\n100,0,0,1\n , ,,\n");
  ASSERT_TRUE(r.plan.has_value()) << ::testing::PrintToString(formatted(r));
  EXPECT_EQ(r.plan->maneuver_count(), 1);
}

// ---------------------------------------------------------------- numbers

struct BadCell {
  const char* cell;
  const char* message;
};

TEST(TableReaderNumbers, EachKindOfBadNumberNamesColumnAndText) {
  const BadCell cases[] = {
      {"12km", "v_vert_kmh must be a number, got \"12km\""},
      {"", "v_vert_kmh must be a number, got an empty cell"},
      {"  ", "v_vert_kmh must be a number, got an empty cell"},
      {"nan", "v_vert_kmh must be a finite number, got \"nan\""},
      {"-inf", "v_vert_kmh must be a finite number, got \"-inf\""},
      {"infinity", "v_vert_kmh must be a finite number, got \"infinity\""},
      {"1e999", "v_vert_kmh must be a finite number, got \"1e999\" (too large)"},
      {"-1e999", "v_vert_kmh must be a finite number, got \"-1e999\" (too large)"},
      {"1e-999", "v_vert_kmh must be a number, got \"1e-999\" (too close to zero; write 0)"},
      {"0x1p3", "v_vert_kmh must be a decimal number, got \"0x1p3\" (hexadecimal is not accepted)"},
      {"-0X10", "v_vert_kmh must be a decimal number, got \"-0X10\" (hexadecimal is not accepted)"},
      {"1,5", nullptr},  // two cells: a field-count error, tested elsewhere
      {"1e", "v_vert_kmh must be a number, got \"1e\""},
      {"+-1", "v_vert_kmh must be a number, got \"+-1\""},
      {"++1", "v_vert_kmh must be a number, got \"++1\""},
      {"+", "v_vert_kmh must be a number, got \"+\""},
      {"1 2", "v_vert_kmh must be a number, got \"1 2\""},
      {"\"3\"x", nullptr},
  };
  for (const auto& c : cases) {
    if (!c.message) continue;
    const std::string text = std::string(kHeader) + "0,0,0,0\n100," + c.cell + ",0,1\n";
    const Diagnostic d = only_error(text);
    EXPECT_EQ(d.message, c.message) << "cell: " << c.cell;
    EXPECT_EQ(d.line, 3) << c.cell;
    EXPECT_EQ(d.column, 5) << c.cell;
  }
}

TEST(TableReaderNumbers, QuotedNumbersAreNumbers) {
  const TableReadResult r = read(std::string(kHeader) + "0,0,0,0\n\"100\",0,0,\" 1 \"\n");
  ASSERT_TRUE(r.plan.has_value()) << ::testing::PrintToString(formatted(r));
  EXPECT_DOUBLE_EQ(r.plan->maneuvers[1].duration_s, 60.0);
}

TEST(TableReaderNumbers, ValuesThatOverflowWhenConvertedAreErrors) {
  const Diagnostic d = only_error(std::string(kHeader) + "0,0,0,0\n100,0,0,1e307\n");
  EXPECT_EQ(d.message, "duration_min is too large, got 1e307");
  EXPECT_EQ(d.column, 9);
}

TEST(TableReaderNumbers, JunkIsQuotedSafelyInMessages) {
  const Diagnostic d = only_error(std::string(kHeader) + "0,0,0,0\n100,0,0,\"a\tb\x01\n\"\n");
  EXPECT_EQ(d.message, "duration_min must be a number, got \"a\\tb\\x01\\n\"");
  const std::string long_junk(200, 'x');
  const Diagnostic e = only_error(std::string(kHeader) + "0,0,0,0\n100,0," + long_junk + ",1\n");
  EXPECT_EQ(e.message, "heading_deg must be a number, got \"" + std::string(40, 'x') + "...\"");
}

// ---------------------------------------------------------------- ranges and rows

TEST(TableReaderRows, ANegativeHorizontalSpeedIsAnError) {
  const Diagnostic d = only_error(std::string(kHeader) + "0,0,0,0\n-3,0,0,1\n");
  EXPECT_EQ(d.message, "v_hor_kmh must be >= 0, got -3");
  EXPECT_EQ(d.line, 3);
  EXPECT_EQ(d.column, 1);
}

TEST(TableReaderRows, TheFirstRowLastsZeroAndEveryLaterRowMoreThanZero) {
  const Diagnostic first = only_error(std::string(kHeader) + "0,0,0,2.5\n100,0,0,1\n");
  EXPECT_EQ(first.message, "the first row is the initial state and must have duration_min 0, got 2.5");
  EXPECT_EQ(first.line, 2);
  EXPECT_EQ(first.column, 7);
  const Diagnostic negative = only_error(std::string(kHeader) + "0,0,0,0\n100,0,0,-2\n");
  EXPECT_EQ(negative.message, "duration_min must be > 0, got -2");
  EXPECT_EQ(negative.column, 9);
  const Diagnostic zero = only_error(std::string(kHeader) + "0,0,0,0\n100,0,0,0\n");
  EXPECT_EQ(zero.message, "duration_min must be > 0, got 0");
}

TEST(TableReaderRows, PitchMustBeWithinNinetyDegrees) {
  const std::string header = "v_hor_kmh,v_vert_kmh,heading_deg,duration_min,pitch_deg,roll_deg\n";
  const Diagnostic d = only_error(header + "0,0,0,0,0,0\n100,0,0,1,90.5,-400\n");
  EXPECT_EQ(d.message, "pitch_deg must be between -90 and 90, got 90.5");  // roll is free
  EXPECT_EQ(d.column, 11);
  EXPECT_TRUE(read(header + "0,0,0,0,-90,0\n100,0,0,1,90,720\n").plan.has_value());
}

TEST(TableReaderRows, FieldCountMustMatchTheHeader) {
  const TableReadResult r = read(std::string(kHeader) + "0,0,0,0\n100,0,0\n100,0,0,1,7\n100,0,0,-1\n");
  EXPECT_EQ(formatted(r), (std::vector<std::string>{
                              "t.csv:3: error: row has 3 fields, header has 4",
                              "t.csv:4:11: error: row has 5 fields, header has 4",
                              "t.csv:5:9: error: duration_min must be > 0, got -1",
                          }));
}

TEST(TableReaderRows, OneFieldRowIsSingular) {
  const TableReadResult r = read(std::string(kHeader) + "0,0,0,0\n100\n100,0,0,1\n");
  EXPECT_EQ(formatted(r), (std::vector<std::string>{"t.csv:3: error: row has 1 field, header has 4"}));
}

TEST(TableReaderRows, ManeuverNumbersMustCountUp) {
  const std::string header = "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n";
  const TableReadResult r = read(header +
                                 "0,0,0,0,0\n"
                                 "1,100,0,0,1\n"
                                 "2,100,0,0,1\n"
                                 "4,100,0,0,1\n"  // a gap: one error...
                                 "5,100,0,0,1\n"  // ...not one per later row
                                 "5,100,0,0,1\n"  // a repeat
                                 "2.5,100,0,0,1\n"
                                 ",100,0,0,1\n");
  EXPECT_EQ(formatted(r), (std::vector<std::string>{
                              "t.csv:5:1: error: maneuver must be 3 (rows are numbered in order), got 4",
                              "t.csv:7:1: error: maneuver must be 6 (rows are numbered in order), got 5",
                              "t.csv:8:1: error: maneuver must be 6 (rows are numbered in order), got 2.5",
                              "t.csv:9:1: error: maneuver must be 7 (rows are numbered in order), got an empty cell",
                          }));
  const Diagnostic first = only_error(header + "1,0,0,0,0\n2,100,0,0,1\n");
  EXPECT_EQ(first.message, "maneuver must be 0 (rows are numbered in order), got 1");
}

TEST(TableReaderRows, AHeaderWithoutRowsIsAnError) {
  const Diagnostic d = only_error(std::string("# a comment\n") + kHeader + "\n,,,\n");
  EXPECT_EQ(d.message, "the table has a header but no rows");
  EXPECT_EQ(d.line, 2);
  EXPECT_EQ(d.column, 0);
}

TEST(TableReaderRows, InitialStateAloneIsNotAFlight) {
  const Diagnostic d = only_error(std::string(kHeader) + "0,0,0,0\n");
  EXPECT_EQ(d.message, "the table has only the initial state (row 0); add at least one maneuver row after it");
  EXPECT_EQ(d.line, 2);
}

// ---------------------------------------------------------------- header

TEST(TableReaderHeader, UnknownColumnsGetSuggestions) {
  const BadCell cases[] = {
      {"headng_deg", "unknown column \"headng_deg\"; did you mean \"heading_deg\"?"},
      {"heading_dge", "unknown column \"heading_dge\"; did you mean \"heading_deg\"? (in degrees)"},
      {"v_hro_kmh", "unknown column \"v_hro_kmh\"; did you mean \"v_hor_kmh\"?"},
      {"Heading_Deg",
       "unknown column \"Heading_Deg\"; did you mean \"heading_deg\"? (column names are "
       "case-sensitive)"},
      {"heading", "unknown column \"heading\"; did you mean \"heading_deg\"? (in degrees)"},
      {"heading_rad", "unknown column \"heading_rad\"; did you mean \"heading_deg\"? (in degrees)"},
      {"nte", "unknown column \"nte\"; did you mean \"note\"?"},
      {"manoeuvre", "unknown column \"manoeuvre\"; did you mean \"maneuver\"?"},
      {"altitude_m",
       "unknown column \"altitude_m\"; the known columns are maneuver, v_hor_kmh, v_vert_kmh, "
       "heading_deg, duration_min, roll_deg, pitch_deg, note"},
      {"xy",
       "unknown column \"xy\"; the known columns are maneuver, v_hor_kmh, v_vert_kmh, "
       "heading_deg, duration_min, roll_deg, pitch_deg, note"},
  };
  for (const auto& c : cases) {
    const std::string text =
        std::string("v_hor_kmh,v_vert_kmh,heading_deg,duration_min,") + c.cell + "\n0,0,0,0,0\n100,0,0,1,0\n";
    const Diagnostic d = only_error(text);
    EXPECT_EQ(d.message, c.message);
    EXPECT_EQ(d.line, 1);
    EXPECT_EQ(d.column, 47);
  }
}

TEST(TableReaderHeader, MisspelledRequiredColumnIsAlsoMissing) {
  const TableReadResult r = read("v_hor_kmh,v_vert_kmh,headng_deg,duration_min\n0,0,0,0\n1,0,0,1\n");
  EXPECT_EQ(formatted(r), (std::vector<std::string>{
                              "t.csv:1:22: error: unknown column \"headng_deg\"; did you mean \"heading_deg\"?",
                              "t.csv:1: error: missing required column \"heading_deg\"",
                          }));
}

TEST(TableReaderHeader, ADuplicateColumnNamesWhereTheFirstOneIs) {
  const Diagnostic d = only_error("v_hor_kmh,v_vert_kmh,note,heading_deg,duration_min, note \n0,0,,0,0,\n1,0,,0,1,\n");
  EXPECT_EQ(d.message, "duplicate column \"note\" (first at column 3)");
  EXPECT_EQ(d.column, 52);
}

TEST(TableReaderHeader, EveryMissingRequiredColumnIsNamed) {
  const TableReadResult r = read("note\nstart\nend\n");
  EXPECT_EQ(formatted(r), (std::vector<std::string>{
                              "t.csv:1: error: missing required column \"v_hor_kmh\"",
                              "t.csv:1: error: missing required column \"v_vert_kmh\"",
                              "t.csv:1: error: missing required column \"heading_deg\"",
                              "t.csv:1: error: missing required column \"duration_min\"",
                          }));
}

TEST(TableReaderHeader, AColumnWithoutANameIsAnError) {
  const Diagnostic d = only_error("v_hor_kmh,v_vert_kmh,heading_deg,duration_min,\n0,0,0,0,\n1,0,0,1,\n");
  EXPECT_EQ(d.message, "column 5 of the header has no name");
  EXPECT_EQ(d.column, 47);
}

TEST(TableReaderHeader, ARowOfNumbersInsteadOfAHeaderIsAnError) {
  const Diagnostic d = only_error("0,0,0,-5,0\n1,100,0,-5,2.50\n");
  EXPECT_EQ(d.message,
            "the first row must be the header naming the columns (e.g. "
            "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min), got a row of numbers");
  EXPECT_EQ(d.line, 1);
  EXPECT_EQ(d.column, 1);
}

// ---------------------------------------------------------------- whole-file problems

TEST(TableReaderFile, EmptyAndCommentOnlyFilesAreErrors) {
  EXPECT_EQ(only_error("").message, "file is empty");
  EXPECT_EQ(only_error("\xEF\xBB\xBF").message, "file is empty");
  const Diagnostic d = only_error("# nothing here\n\n   \n");
  EXPECT_EQ(d.message, "file has no table, only comments and blank lines");
  EXPECT_EQ(d.line, 0);
}

TEST(TableReaderFile, Utf16AndUtf32FilesAreRefusedWholesale) {
  using namespace std::string_literals;
  EXPECT_EQ(only_error("\xFF\xFEv\0_\0"s).message, "file looks like UTF-16 (byte-order mark FF FE); save it as UTF-8");
  EXPECT_EQ(only_error("\xFE\xFF\0v\0_"s).message, "file looks like UTF-16 (byte-order mark FE FF); save it as UTF-8");
  EXPECT_EQ(only_error("v\0_\0h\0"s).message, "file looks like UTF-16 (every other byte is NUL); save it as UTF-8");
  EXPECT_EQ(only_error("\xFF\xFE\0\0v\0\0\0"s).message,
            "file looks like UTF-32 (byte-order mark FF FE 00 00); save it as UTF-8");
}

TEST(TableReaderFile, BinaryFileNamesTheLineOfTheNul) {
  using namespace std::string_literals;
  const Diagnostic d = only_error("a,b\r\n1,2\nxy\0z\n"s);
  EXPECT_EQ(d.message, "file is binary (NUL byte at line 3)");
  EXPECT_EQ(d.line, 3);
  EXPECT_EQ(d.column, 3);
}

TEST(TableReaderFile, NotTextIsWhatStopsTheReaderAndNothingElse) {
  using namespace std::string_literals;
  const std::optional<Diagnostic> utf16 = find_not_text("\xFF\xFEv\0_\0"s, "u.csv");
  ASSERT_TRUE(utf16);
  EXPECT_EQ(format_diagnostic(*utf16),
            "u.csv: error: file looks like UTF-16 (byte-order mark FF FE); save it as UTF-8");
  const std::optional<Diagnostic> binary = find_not_text("a,b\r\n1,2\nxy\0z\n"s, "b.bin");
  ASSERT_TRUE(binary);
  EXPECT_EQ(format_diagnostic(*binary), "b.bin:3:3: error: file is binary (NUL byte at line 3)");
  // Text, even when its table is wrong: the editor opens it and marks the problems.
  EXPECT_FALSE(find_not_text("", "e.csv"));
  EXPECT_FALSE(find_not_text("\xEF\xBB\xBFv_hor_kmh\n", "bom.csv"));
  EXPECT_FALSE(find_not_text("note\ncaf\xE9\n", "latin1.csv"));  // invalid UTF-8 is still text
  EXPECT_FALSE(find_not_text("not,a,table\n1\n", "t.csv"));
}

TEST(TableReaderFile, InvalidUtf8IsReportedOnceWithItsPosition) {
  const TableReadResult r = read(std::string("v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n") +
                                 "0,0,0,0,caf\xC3\xA9 \xE9t\xE9\n100,0,0,1,\xC0\xAF\n");
  ASSERT_EQ(r.diagnostics.size(), 1u) << ::testing::PrintToString(formatted(r));
  EXPECT_EQ(format_diagnostic(r.diagnostics[0]),
            "t.csv:2:14: error: invalid UTF-8 (byte E9); save the file as UTF-8 (it may be "
            "Latin-1 or Windows-1252)");
  EXPECT_FALSE(r.plan.has_value());
  EXPECT_EQ(only_error(std::string(kHeader) + "0,0,0,0\n1,0,0,1\n# \xED\xA0\x80\n").message,
            "invalid UTF-8 (byte ED); save the file as UTF-8 (it may be Latin-1 or Windows-1252)");
  EXPECT_TRUE(read(std::string(kHeader) + "0,0,0,0\n1,0,0,1\n# \xF0\x9F\x9B\xA9 ok\n").plan);
}

TEST(TableReaderFile, SyntaxProblemsComeWithTheReadersFindings) {
  const TableReadResult r =
      read("v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n0,0,0,0,\"a\"b\n1,0,0,-1,\"open\n");
  EXPECT_EQ(formatted(r), (std::vector<std::string>{
                              "t.csv:2:12: error: text after the closing quote of a quoted field (a quote inside "
                              "a quoted field is written as \"\")",
                              "t.csv:3:10: error: unterminated quoted field (quote opened at line 3 col 10)",
                              "t.csv:3:7: error: duration_min must be > 0, got -1",
                          }));
}

TEST(TableReaderFile, ManyErrorsAtOnceInFileOrder) {
  const TableReadResult r =
      read_table_text(read_bytes(source_path("tests/data/tables/bad-many-problems.csv")), "bad-many-problems.csv");
  EXPECT_FALSE(r.plan.has_value());
  EXPECT_EQ(
      formatted(r),
      (std::vector<std::string>{
          "bad-many-problems.csv:2:56: error: unknown column \"pich_deg\"; did you mean \"pitch_deg\"?",
          "bad-many-problems.csv:3:9: error: the first row is the initial state and must have duration_min 0, got 1",
          "bad-many-problems.csv:4:3: error: v_hor_kmh must be >= 0, got -5",
          "bad-many-problems.csv:5:9: error: heading_deg must be a number, got \"north\"",
          "bad-many-problems.csv:5:15: error: duration_min must be > 0, got 0",
          "bad-many-problems.csv:6:1: error: maneuver must be 3 (rows are numbered in order), got 4",
      }));
}

TEST(TableReaderFile, DiagnosticsAreCappedWithACountOfAll) {
  std::string text = std::string(kHeader) + "0,0,0,0\n";
  for (int i = 0; i < 300; ++i) text += "x,0,0,1\n";
  text += "\"a\"b,0,0,1\n";  // one syntax problem at the very end
  const TableReadResult r = read(text);
  ASSERT_EQ(r.diagnostics.size(), std::size_t(kMaxDiagnostics) + 1);
  EXPECT_EQ(r.diagnostics[0].line, 3);
  EXPECT_EQ(r.diagnostics[kMaxDiagnostics - 1].line, kMaxDiagnostics + 2);
  EXPECT_EQ(format_diagnostic(r.diagnostics.back()), "t.csv: error: too many errors; showing the first 100 of 302");
}

TEST(TableReaderFile, ReadsAHundredThousandRows) {
  std::string text = "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n0,0,0,0,0,start\n";
  constexpr int kRows = 100'000;
  for (int i = 1; i <= kRows; ++i)
    text += std::to_string(i) + ",100,0," + std::to_string(i % 360) + ",0.5,\"row, " + std::to_string(i) + "\"\n";
  const TableReadResult r = read(text);
  ASSERT_TRUE(r.plan.has_value());
  EXPECT_EQ(r.plan->maneuver_count(), kRows);
  EXPECT_EQ(r.plan->maneuvers.back().note, "row, 100000");
  EXPECT_EQ(r.plan->maneuvers.back().source_line, kRows + 2);
}

TEST(TableReaderFile, AnUnreadableFileIsADiagnosticNotAThrow) {
  const TableReadResult missing = read_table_file("/nonexistent/dir/x.csv");
  EXPECT_FALSE(missing.plan.has_value());
  ASSERT_EQ(missing.diagnostics.size(), 1u);
  EXPECT_EQ(format_diagnostic(missing.diagnostics[0]),
            "/nonexistent/dir/x.csv: error: cannot read file: No such file or directory");
  const TableReadResult dir = read_table_file(source_path("flights"));
  ASSERT_EQ(dir.diagnostics.size(), 1u);
  EXPECT_EQ(dir.diagnostics[0].message, "cannot read file: Is a directory");
}

// ---------------------------------------------------------------- the altitude warning

TEST(TableReaderAltitude, LowestPointInsideAManeuverIsFound) {
  // z: 0 -> -83.3 m over maneuver 1; in maneuver 2 the climb rate crosses zero after 30 s,
  // at -125 m, and the ends of maneuver 2 are both at -83.3 m.
  const TableReadResult r = read(std::string(kHeader) + "0,0,0,0\n100,-10,0,1\n100,10,0,1\n100,0,0,1\n");
  ASSERT_TRUE(r.plan.has_value());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  const Diagnostic& d = r.diagnostics[0];
  EXPECT_EQ(d.severity, Severity::Warning);
  EXPECT_EQ(d.line, 4);
  EXPECT_EQ(format_diagnostic(d),
            "t.csv:4: warning: flight descends below the departure level: altitude -125 m at "
            "t = 1:30 (maneuver 2)");
  EXPECT_FALSE(has_errors(r.diagnostics));
}

TEST(TableReaderAltitude, ADescentAfterAClimbWarnsAtItsLowestPoint) {
  // +1000 m in 10 min at 6 km/h, level on average while the rate reverses over 2 min,
  // then -2000 m in 20 min: the lowest point is the end of maneuver 3.
  const TableReadResult r = read(std::string(kHeader) + "0,6,0,0\n100,6,0,10\n100,-6,0,2\n100,-6,0,20\n");
  ASSERT_EQ(r.diagnostics.size(), 1u) << ::testing::PrintToString(formatted(r));
  EXPECT_EQ(r.diagnostics[0].message,
            "flight descends below the departure level: altitude -1000 m at t = 32:00 (maneuver 3)");
  EXPECT_EQ(r.diagnostics[0].line, 5);
}

TEST(TableReaderAltitude, LandingExactlyAtDepartureLevelIsFine) {
  const TableReadResult r = read(std::string(kHeader) + "0,0,0,0\n100,6,0,1\n100,-6,0,2\n100,0,0,1\n");
  ASSERT_TRUE(r.plan.has_value());
  EXPECT_TRUE(r.diagnostics.empty()) << ::testing::PrintToString(formatted(r));
}

TEST(TableReaderAltitude, SmallDepthsKeepADecimal) {
  // 0 -> -0.1 m/s over 60 s reaches -3 m; then -0.1 -> +0.1 m/s bottoms out 30 s later
  // 1.5 m lower, at -4.5 m.
  const TableReadResult r = read(std::string(kHeader) + "0,0,0,0\n100,-0.36,0,1\n100,0.36,0,1\n");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].message,
            "flight descends below the departure level: altitude -4.5 m at t = 1:30 (maneuver 2)");
}

TEST(TableReaderAltitude, AFittedTracksNoiseAboutTheFieldIsNotADescent) {
  // Fitted to a recorded track (`#! track`): a dip as deep as the fixes' noise about the
  // field (-4.5 m, as above; the import's vertical tolerance is 12 m) is not reported.
  const std::string rows = "0,0,0,0\n100,-0.36,0,1\n100,0.36,0,1\n";
  const TableReadResult fitted = read("#! track = cessna.gpx\n" + std::string(kHeader) + rows);
  ASSERT_TRUE(fitted.plan.has_value());
  EXPECT_TRUE(fitted.diagnostics.empty()) << ::testing::PrintToString(formatted(fitted));
  // Deeper than the tolerance, it is: -125 m.
  const TableReadResult deep =
      read("#! track = cessna.gpx\n" + std::string(kHeader) + "0,0,0,0\n100,-10,0,1\n100,10,0,1\n100,0,0,1\n");
  ASSERT_EQ(deep.diagnostics.size(), 1u);
  EXPECT_EQ(deep.diagnostics[0].message,
            "flight descends below the departure level: altitude -125 m at t = 1:30 (maneuver 2)");
  EXPECT_EQ(kRecordedDescentWarningBelowM, 12.0);
}

// ---------------------------------------------------------------- formatting

TEST(TableReaderDiagnostics, DropsZeroLineAndColumn) {
  EXPECT_EQ(format_diagnostic({"f.csv", 3, 7, Severity::Error, "bad"}), "f.csv:3:7: error: bad");
  EXPECT_EQ(format_diagnostic({"f.csv", 3, 0, Severity::Warning, "low"}), "f.csv:3: warning: low");
  EXPECT_EQ(format_diagnostic({"f.csv", 0, 0, Severity::Error, "empty"}), "f.csv: error: empty");
  EXPECT_EQ(format_diagnostic({"f.csv", 0, 5, Severity::Error, "x"}), "f.csv: error: x");
  EXPECT_EQ(format_diagnostic({"", 0, 0, Severity::Error, "x"}), "error: x");
}

TEST(TableReaderDiagnostics, HasErrorsIgnoresWarnings) {
  EXPECT_FALSE(has_errors({}));
  EXPECT_FALSE(has_errors({{"f", 1, 0, Severity::Warning, "w"}}));
  EXPECT_TRUE(has_errors({{"f", 1, 0, Severity::Warning, "w"}, {"f", 2, 0, Severity::Error, "e"}}));
}

// ---------------------------------------------------------------- sample files and corpus

// Invariants for any input: a plan iff no errors, bounded and ordered diagnostics.
void check_invariants(const TableReadResult& r, const std::string& name) {
  EXPECT_EQ(r.plan.has_value(), !has_errors(r.diagnostics)) << name;
  EXPECT_LE(r.diagnostics.size(), std::size_t(kMaxDiagnostics) + 1) << name;
  for (std::size_t i = 1; i < r.diagnostics.size(); ++i) {
    const bool cap_note = i + 1 == r.diagnostics.size() && r.diagnostics[i].line == 0;
    if (!cap_note) {
      EXPECT_LE(r.diagnostics[i - 1].line, r.diagnostics[i].line) << name;
    }
  }
  if (r.plan) {
    EXPECT_GE(r.plan->maneuvers.size(), 2u) << name;
    EXPECT_EQ(r.plan->maneuvers[0].duration_s, 0.0) << name;
    for (std::size_t i = 1; i < r.plan->maneuvers.size(); ++i) EXPECT_GT(r.plan->maneuvers[i].duration_s, 0.0) << name;
  }
}

std::vector<fs::path> files_in(const std::string& relative_dir, const std::string& extension) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(source_path(relative_dir)))
    if (e.is_regular_file() && (extension.empty() || e.path().extension() == extension)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// tests/data/tables/NAME.csv: good-* parse silently; bad-* and warn-* print exactly the
// lines of NAME.expected.
TEST(TableReaderSamples, EverySampleTableGivesItsExpectedDiagnostics) {
  const auto tables = files_in("tests/data/tables", ".csv");
  ASSERT_GE(tables.size(), 20u);
  for (const fs::path& path : tables) {
    const std::string name = path.filename().string();
    const TableReadResult r = read_table_text(read_bytes(path), name);
    check_invariants(r, name);
    if (name.starts_with("good-")) {
      EXPECT_TRUE(r.plan.has_value()) << name;
      EXPECT_TRUE(r.diagnostics.empty()) << name << ": " << ::testing::PrintToString(formatted(r));
      continue;
    }
    fs::path expected_path = path;
    expected_path.replace_extension(".expected");
    ASSERT_TRUE(fs::exists(expected_path)) << expected_path;
    std::vector<std::string> expected;
    std::istringstream lines(read_bytes(expected_path));
    for (std::string line; std::getline(lines, line);) expected.push_back(line);
    EXPECT_EQ(formatted(r), expected) << name;
    EXPECT_EQ(r.plan.has_value(), name.starts_with("warn-")) << name;
  }
}

TEST(TableReaderSamples, FuzzCorpusKeepsTheInvariants) {
  const auto corpus = files_in("tests/fuzz/corpus", "");
  ASSERT_FALSE(corpus.empty());
  for (const fs::path& path : corpus) {
    const std::string name = path.filename().string();
    check_invariants(read_table_text(read_bytes(path), name), name);
  }
}

}  // namespace
}  // namespace gyropanel
