// TableDocument: byte-identical round trips (bundled flights, sample tables, BOM, CRLF,
// comments, quotes, random text), each edit and what it writes, and validation messages
// placed on their cells.
#include "gyropanel/document/table_document.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "support/test_support.hpp"

namespace gyropanel {
namespace {

namespace fs = std::filesystem;
using test::read_bytes;

std::vector<fs::path> files_in(const std::string& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(test::source_path(folder)))
    if (e.is_regular_file() && e.path().extension() == ".csv") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TableDocument doc_of(const std::string& text) { return TableDocument::from_text(text, "t.csv"); }

// The document really holds the table (it is not kept as one verbatim block): a header
// when the text has records, and one row per record the reader does not skip.
void expect_structure(const TableDocument& doc, const std::string& text) {
  const csv::Document parsed = csv::parse(text);
  std::size_t rows = 0;
  for (std::size_t i = 1; i < parsed.records.size(); ++i)
    rows += !std::all_of(parsed.records[i].fields.begin(), parsed.records[i].fields.end(), [](const csv::Field& f) {
      return !f.quoted && f.text.find_first_not_of(" \t") == std::string::npos;
    });
  EXPECT_EQ(doc.has_header(), !parsed.records.empty()) << testing::PrintToString(text);
  EXPECT_EQ(doc.row_count(), rows) << testing::PrintToString(text);
}

constexpr const char* kSmall =
    "# top comment\n"
    "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n"
    "0,0,0,0,0,Start\n"
    "1,100,0,0,2.50,\"Take-off, then climb\"\n"
    "# before row 2\n"
    "2,120,5,90,1.0,Turn\n"
    "3,120,0,90,1,Level\n";

// ---------------------------------------------------------------- round trip

TEST(TableDocumentRoundTrip, BundledFlightsAndSampleTablesAreByteIdentical) {
  std::vector<fs::path> files = files_in("flights");
  const auto samples = files_in("tests/data/tables");
  const auto corpus = files_in("tests/fuzz/corpus");
  files.insert(files.end(), samples.begin(), samples.end());
  files.insert(files.end(), corpus.begin(), corpus.end());
  ASSERT_GE(files.size(), 30u);
  for (const fs::path& f : files) {
    const std::string text = read_bytes(f);
    const TableDocument doc = TableDocument::from_text(text, f.string());
    EXPECT_EQ(doc.serialize(), text) << f;
    expect_structure(doc, text);
    // Not kept whole as one opaque block: the table is really there to edit.
    const TableReadResult r = read_table_text(text, f.string());
    if (r.plan) {
      EXPECT_TRUE(doc.has_header()) << f;
      EXPECT_EQ(doc.row_count(), r.plan->maneuvers.size()) << f;
    }
  }
}

TEST(TableDocumentRoundTrip, BomCrlfCommentsAndQuotedNotes) {
  const std::string text =
      "\xEF\xBB\xBF# exported from a spreadsheet\r\n"
      "  maneuver , v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\r\n"
      "\r\n"
      "0,0,0,0,0,\"Start, on the \"\"ramp\"\"\"\r\n"
      "  # indented comment\r\n"
      "1,100,0,0,2.50,  \"spaces around\"  \r\n"
      ",,,,,\r\n"
      "2,120,0,0,1,\"two\r\nlines\"\r\n"
      "# trailing comment\r\n";
  const TableDocument doc = doc_of(text);
  EXPECT_EQ(doc.serialize(), text);
  EXPECT_TRUE(doc.has_bom());
  EXPECT_TRUE(doc.uses_crlf());
  ASSERT_EQ(doc.row_count(), 3u);  // the all-empty row is kept as text, like a blank line
  EXPECT_EQ(doc.cell_text(0, 5), "Start, on the \"ramp\"");
  EXPECT_EQ(doc.cell_text(1, 5), "spaces around");
  EXPECT_EQ(doc.cell_text(2, 5), "two\r\nlines");
  EXPECT_EQ(doc.column_name(0), "maneuver");
  EXPECT_EQ(doc.column_kind(0), ColumnKind::Maneuver);
  EXPECT_TRUE(doc.validate().ok);
}

TEST(TableDocumentRoundTrip, OddEndingsAndBrokenSyntax) {
  const std::vector<std::string> texts = {
      "",
      "\xEF\xBB\xBF",
      "# only a comment",
      "a,b",       // no trailing newline
      "a,b\n1,2",  // last row without one
      "a,b\n1,2\n# end without newline",
      "a,b\r1,2\r",              // lone CR
      "a,b\n1,2\r\n3,4\r5,6\n",  // mixed
      "a,b\n1,\"x\n",            // unterminated quote
      "a,\"b\n1,\"x\n2,\"y\n",   // two unterminated quotes: the parser stops
      "a,b,\n1,2,\n",            // trailing commas
      "a,b\n\"q\"x,2\n",         // text after a closing quote
      "a,b\n1,2\"3\n",           // quote inside an unquoted field
      "\"\"\n",
      "a,b\n,\n,\n1,2\n,",
      "  \t \n  a  ,  b  \n\t1,2\t\n",
      "v\xC3\xA9,b\n\xE2\x82\xAC,\"\xF0\x9F\x9B\xA9\"\n",  // multi-byte characters
  };
  for (const std::string& t : texts) {
    const TableDocument doc = doc_of(t);
    EXPECT_EQ(doc.serialize(), t) << testing::PrintToString(t);
    expect_structure(doc, t);
  }
}

// Random CSV-ish text of the characters that matter to the layout: every one must come back.
TEST(TableDocumentRoundTrip, RandomTextComesBackByteForByte) {
  const std::vector<std::string> pieces = {",", "\"", "\"\"", "\n",   "\r\n",     "\r",           " ",  "\t",
                                           "#", "a",  "12",   "2.50", "\xC3\xA9", "\xEF\xBB\xBF", ",,,"};
  std::mt19937 rng(1234);
  for (int i = 0; i < 3000; ++i) {
    std::string text;
    const int n = int(rng() % 40);
    for (int k = 0; k < n; ++k) text += pieces[rng() % pieces.size()];
    const TableDocument doc = doc_of(text);
    ASSERT_EQ(doc.serialize(), text) << testing::PrintToString(text);
    expect_structure(doc, text);
    if (testing::Test::HasFailure()) return;
  }
}

// A quadratic loader would take hours here; ctest's timeout, not a stopwatch, catches that.
TEST(TableDocumentRoundTrip, AVeryLongLineLoads) {
  std::string text = "a";
  for (int i = 0; i < 200000; ++i) text += ",\"1\"";
  text += "\n";
  const TableDocument doc = doc_of(text);
  EXPECT_EQ(doc.column_count(), 200001u);
  EXPECT_EQ(doc.serialize(), text);
}

TEST(TableDocumentRoundTrip, EmptyDocumentHasNoTable) {
  const TableDocument doc = doc_of("");
  EXPECT_FALSE(doc.has_header());
  EXPECT_EQ(doc.row_count(), 0u);
  EXPECT_EQ(doc.serialize(), "");
  const Validation& v = doc.validate();
  EXPECT_FALSE(v.ok);
  ASSERT_EQ(v.diagnostics.size(), 1u);
  EXPECT_EQ(v.diagnostics[0].place, ProblemPlace::File);
  EXPECT_EQ(v.diagnostics[0].diagnostic.message, "file is empty");
}

// ---------------------------------------------------------------- cell edits

TEST(TableDocumentEdit, SetCellRewritesOnlyThatCell) {
  const std::string text = read_bytes(test::flight_path("flight1.csv"));
  TableDocument doc = TableDocument::from_text(text, "flight1.csv");
  const Change undo = doc.set_cell(2, "v_hor_kmh", "125");
  EXPECT_FALSE(undo.empty());
  std::string expected = text;
  expected.replace(expected.find("2,120,27.5"), 10, "2,125,27.5");
  EXPECT_EQ(doc.serialize(), expected);  // "2.50", "-5.20" and the comments untouched
  EXPECT_EQ(doc.cell_text(2, 1), "125");
  doc.apply(undo);
  EXPECT_EQ(doc.serialize(), text);
}

TEST(TableDocumentEdit, SameTextIsNoEditAndKeepsTheBytes) {
  TableDocument doc = doc_of("a,b\n  \"x\"  ,2\n");
  EXPECT_TRUE(doc.set_cell(0, 0, "x").empty());
  EXPECT_EQ(doc.serialize(), "a,b\n  \"x\"  ,2\n");
}

TEST(TableDocumentEdit, QuotedNeighbourStaysQuotedAndNewTextIsEscaped) {
  TableDocument doc = doc_of(kSmall);
  ASSERT_FALSE(doc.set_cell(1, 1, "110").empty());
  EXPECT_NE(doc.serialize().find("1,110,0,0,2.50,\"Take-off, then climb\"\n"), std::string::npos);
  ASSERT_FALSE(doc.set_note(2, "Turn \"left\", then level").empty());
  EXPECT_NE(doc.serialize().find("2,120,5,90,1.0,\"Turn \"\"left\"\", then level\"\n"), std::string::npos);
  const TableReadResult r = read_table_text(doc.serialize(), "t.csv");
  ASSERT_TRUE(r.plan);
  EXPECT_EQ(r.plan->maneuvers[2].note, "Turn \"left\", then level");
}

TEST(TableDocumentEdit, UnitInTheHeaderAndTypedColumns) {
  const TableDocument doc = doc_of(kSmall);
  EXPECT_EQ(column_info(doc.column_kind(1)).unit, "km/h");
  EXPECT_EQ(column_info(doc.column_kind(4)).unit, "min");
  EXPECT_TRUE(column_info(doc.column_kind(3)).numeric);
  EXPECT_FALSE(column_info(doc.column_kind(5)).numeric);
  EXPECT_EQ(column_kind_of(" heading_deg "), ColumnKind::HeadingDeg);
  EXPECT_EQ(column_kind_of("Heading_deg"), ColumnKind::Unknown);
}

TEST(TableDocumentEdit, ShortRowIsPaddedWhenACellIsTyped) {
  TableDocument doc = TableDocument::from_text(read_bytes(test::source_path("tests/data/tables/bad-field-count.csv")),
                                               "bad-field-count.csv");
  ASSERT_EQ(doc.row(1).cells.size(), 4u);
  EXPECT_FALSE(doc.validate().ok);
  ASSERT_FALSE(doc.set_cell(1, 4, "cruise").empty());
  ASSERT_FALSE(doc.fit_row_to_header(2).empty());
  EXPECT_EQ(doc.row(2).cells.size(), 5u);
  EXPECT_TRUE(doc.validate().ok) << format_diagnostic(doc.validate().diagnostics.at(0).diagnostic);
}

// ---------------------------------------------------------------- rows

TEST(TableDocumentRows, InsertCopiesTheRowAboveAndRenumbers) {
  TableDocument doc = doc_of(kSmall);
  const RowId id2 = doc.row_id(2);
  ASSERT_FALSE(doc.insert_row(2).empty());
  ASSERT_EQ(doc.row_count(), 5u);
  EXPECT_EQ(doc.row_index(id2), 3u);
  EXPECT_NE(doc.row_id(2), 0u);
  // maneuver 2, the values of row 1, duration kept (> 0), empty note.
  EXPECT_EQ(doc.serialize(),
            "# top comment\n"
            "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n"
            "0,0,0,0,0,Start\n"
            "1,100,0,0,2.50,\"Take-off, then climb\"\n"
            "2,100,0,0,2.50,\n"
            "# before row 2\n"
            "3,120,5,90,1.0,Turn\n"
            "4,120,0,90,1,Level\n");
  EXPECT_TRUE(doc.validate().ok);
}

TEST(TableDocumentRows, InsertAfterTheInitialStateGetsADuration) {
  TableDocument doc = doc_of(kSmall);
  ASSERT_FALSE(doc.insert_row(1).empty());
  EXPECT_EQ(doc.cell_text(1, 4), "1");
  EXPECT_EQ(doc.cell_text(1, 0), "1");
  EXPECT_EQ(doc.cell_text(2, 0), "2");
  EXPECT_TRUE(doc.validate().ok);
  ASSERT_FALSE(doc.insert_row(doc.row_count()).empty());  // append
  EXPECT_EQ(doc.cell_text(doc.row_count() - 1, 0), "5");
  EXPECT_TRUE(doc.validate().ok);
}

TEST(TableDocumentRows, HandNumberedRowsAreLeftAlone) {
  TableDocument doc = doc_of(
      "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n"
      "0,0,0,0,0\n1,1,0,0,1\n07,1,0,0,1\n3,1,0,0,1\n");
  ASSERT_FALSE(doc.insert_row(1).empty());
  EXPECT_EQ(doc.cell_text(2, 0), "2");
  EXPECT_EQ(doc.cell_text(3, 0), "07");  // not what it should have been: not touched
  EXPECT_EQ(doc.cell_text(4, 0), "4");
}

TEST(TableDocumentRows, DuplicateDeleteAndTheCommentAbove) {
  TableDocument doc = doc_of(kSmall);
  ASSERT_FALSE(doc.duplicate_row(2).empty());
  EXPECT_EQ(doc.cell_text(3, 5), "Turn");
  EXPECT_EQ(doc.cell_text(3, 0), "3");
  EXPECT_EQ(doc.cell_text(4, 0), "4");
  EXPECT_EQ(doc.row(3).leading, "");  // the comment is not duplicated
  ASSERT_FALSE(doc.delete_row(2).empty());
  ASSERT_FALSE(doc.delete_row(2).empty());
  // The comment above the deleted row stays where it was, above the row now there.
  EXPECT_EQ(doc.serialize(),
            "# top comment\n"
            "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n"
            "0,0,0,0,0,Start\n"
            "1,100,0,0,2.50,\"Take-off, then climb\"\n"
            "# before row 2\n"
            "2,120,0,90,1,Level\n");
  ASSERT_FALSE(doc.delete_row(2).empty());  // the last row: its comment goes to the end
  EXPECT_EQ(doc.serialize(),
            "# top comment\n"
            "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n"
            "0,0,0,0,0,Start\n"
            "1,100,0,0,2.50,\"Take-off, then climb\"\n"
            "# before row 2\n");
}

TEST(TableDocumentRows, MoveTakesItsCommentAndRenumbers) {
  TableDocument doc = doc_of(kSmall);
  ASSERT_FALSE(doc.move_row(2, 3).empty());
  EXPECT_EQ(doc.serialize(),
            "# top comment\n"
            "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n"
            "0,0,0,0,0,Start\n"
            "1,100,0,0,2.50,\"Take-off, then climb\"\n"
            "2,120,0,90,1,Level\n"
            "# before row 2\n"
            "3,120,5,90,1.0,Turn\n");
  ASSERT_FALSE(doc.move_row(3, 1).empty());
  EXPECT_EQ(doc.cell_text(1, 5), "Turn");
  EXPECT_EQ(doc.cell_text(1, 0), "1");
  EXPECT_EQ(doc.cell_text(2, 0), "2");
  EXPECT_EQ(doc.cell_text(3, 0), "3");
  EXPECT_TRUE(doc.move_row(1, 1).empty());
  EXPECT_TRUE(doc.move_row(1, 9).empty());
}

TEST(TableDocumentRows, CrlfAndNoFinalLineBreakAreKeptWhenAppending) {
  TableDocument doc = doc_of("v_hor_kmh,v_vert_kmh,heading_deg,duration_min\r\n0,0,0,0\r\n100,0,0,1");
  ASSERT_FALSE(doc.insert_row(2).empty());
  EXPECT_EQ(doc.serialize(), "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\r\n0,0,0,0\r\n100,0,0,1\r\n100,0,0,1");
  ASSERT_FALSE(doc.move_row(2, 0).empty());
  EXPECT_EQ(doc.serialize(), "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\r\n100,0,0,1\r\n0,0,0,0\r\n100,0,0,1");
}

// ---------------------------------------------------------------- columns

TEST(TableDocumentColumns, OptionalColumnsGoToTheirUsualPlace) {
  TableDocument doc = doc_of(kSmall);
  ASSERT_FALSE(doc.add_column(ColumnKind::PitchDeg).empty());
  ASSERT_FALSE(doc.add_column(ColumnKind::RollDeg).empty());
  EXPECT_TRUE(doc.add_column(ColumnKind::RollDeg).empty());  // already there
  EXPECT_EQ(doc.column_name(5), "roll_deg");
  EXPECT_EQ(doc.column_name(6), "pitch_deg");
  EXPECT_EQ(doc.column_name(7), "note");
  EXPECT_NE(doc.serialize().find("maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,roll_deg,pitch_deg,note\n"
                                 "0,0,0,0,0,0,0,Start\n"),
            std::string::npos);
  const auto& v = doc.validate();
  ASSERT_TRUE(v.ok);
  EXPECT_TRUE(doc.last_valid_plan()->has_roll);
  ASSERT_FALSE(doc.remove_column(*doc.find_column("note")).empty());
  ASSERT_FALSE(doc.remove_column(*doc.find_column("roll_deg")).empty());
  EXPECT_NE(doc.serialize().find("duration_min,pitch_deg\n0,0,0,0,0,0\n"), std::string::npos);
  EXPECT_TRUE(doc.validate().ok);
}

TEST(TableDocumentColumns, NoteColumnIsAddedForTheFirstNote) {
  TableDocument doc = TableDocument::from_text(read_bytes(test::flight_path("flight1.csv")), "flight1.csv");
  ASSERT_FALSE(doc.find_column(ColumnKind::Note));
  ASSERT_FALSE(doc.set_note(3, "Descending turn").empty());
  ASSERT_TRUE(doc.find_column(ColumnKind::Note));
  EXPECT_NE(doc.serialize().find("3,100,12.25,-135,3.25,Descending turn\n"), std::string::npos);
  EXPECT_NE(doc.serialize().find("2,120,27.5,-45,2.35,\n"), std::string::npos);
  ASSERT_TRUE(doc.validate().ok);
  EXPECT_EQ(doc.last_valid_plan()->maneuvers[3].note, "Descending turn");
}

TEST(TableDocumentColumns, ManeuverColumnAddedNumbered) {
  TableDocument doc =
      TableDocument::from_text(read_bytes(test::source_path("tests/data/tables/good-no-maneuver-column.csv")), "g.csv");
  ASSERT_FALSE(doc.add_column(ColumnKind::Maneuver).empty());
  EXPECT_EQ(doc.column_name(0), "maneuver");
  for (std::size_t r = 0; r < doc.row_count(); ++r) EXPECT_EQ(doc.cell_text(r, 0), std::to_string(r));
  EXPECT_TRUE(doc.validate().ok);
}

TEST(TableDocumentColumns, RemovingAColumnNeverTurnsARowIntoACommentOrABlankLine) {
  TableDocument doc = doc_of("a,b\n1,#x\n \t,y\n");
  ASSERT_FALSE(doc.remove_column(0).empty());
  EXPECT_TRUE(doc.remove_column(0).empty());  // the last column stays
  const std::string text = doc.serialize();
  EXPECT_EQ(text, "b\n\"#x\"\ny\n");
  const TableDocument again = doc_of(text);
  ASSERT_EQ(again.row_count(), 2u);
  EXPECT_EQ(again.cell_text(0, 0), "#x");

  TableDocument blank = doc_of("a,b\n \t,1\n");
  ASSERT_FALSE(blank.remove_column(1).empty());
  EXPECT_EQ(blank.serialize(), "a\n\" \t\"\n");
}

TEST(TableDocumentColumns, RenameFixesAMisspeltHeader) {
  TableDocument doc =
      TableDocument::from_text(read_bytes(test::source_path("tests/data/tables/bad-unknown-columns.csv")), "u.csv");
  EXPECT_FALSE(doc.validate().ok);
  ASSERT_FALSE(doc.rename_column(3, "heading_deg").empty());
  ASSERT_FALSE(doc.rename_column(4, "duration_min").empty());
  ASSERT_FALSE(doc.rename_column(5, "roll_deg").empty());
  ASSERT_FALSE(doc.remove_column(6).empty());
  EXPECT_TRUE(doc.validate().ok);
}

TEST(TableDocumentNames, MessagesNameTheFileOrTheUnsavedTablesName) {
  TableDocument doc = TableDocument::from_text("v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n100,0,0,-1\n");
  ASSERT_FALSE(doc.validate().ok);
  EXPECT_EQ(doc.validate().diagnostics.front().diagnostic.file, "untitled.csv");
  doc.set_unsaved_name("flights/flight1.csv");
  EXPECT_EQ(doc.display_name(), "flights/flight1.csv");
  EXPECT_EQ(doc.validate().diagnostics.front().diagnostic.file, "flights/flight1.csv");
  doc.set_file_path("/tmp/mine.csv");  // Save As: the file it now has wins
  EXPECT_EQ(doc.validate().diagnostics.front().diagnostic.file, "/tmp/mine.csv");
}

// ---------------------------------------------------------------- template

TEST(TableDocumentTemplate, NewFlightIsValidAndUnsaved) {
  const TableDocument doc = TableDocument::new_from_template();
  EXPECT_EQ(doc.file_path(), "");
  EXPECT_EQ(doc.display_name(), "untitled.csv");
  const Validation& v = doc.validate();
  EXPECT_TRUE(v.ok);
  EXPECT_TRUE(v.diagnostics.empty());
  ASSERT_TRUE(doc.last_valid_plan());
  EXPECT_GE(doc.last_valid_plan()->maneuver_count(), 3);
  EXPECT_TRUE(doc.find_column(ColumnKind::Note));
}

// ---------------------------------------------------------------- validation

TEST(TableDocumentValidate, MessagesAreTheClisAndSitOnTheirCells) {
  const std::string text = read_bytes(test::source_path("tests/data/tables/bad-numbers.csv"));
  const TableDocument doc = TableDocument::from_text(text, "bad-numbers.csv");
  const Validation& v = doc.validate();
  EXPECT_FALSE(v.ok);
  const TableReadResult cli = read_table_text(text, "bad-numbers.csv");
  ASSERT_EQ(v.diagnostics.size(), cli.diagnostics.size());
  for (std::size_t i = 0; i < cli.diagnostics.size(); ++i)
    EXPECT_EQ(format_diagnostic(v.diagnostics[i].diagnostic), format_diagnostic(cli.diagnostics[i]));
  // bad-numbers.csv:3:3: v_hor_kmh ... "12km" is row 1, column 1; 4:23 pitch 95 is row 2, column 5.
  EXPECT_EQ(v.diagnostics[0].place, ProblemPlace::Row);
  EXPECT_EQ(v.diagnostics[0].row, 1u);
  EXPECT_EQ(v.diagnostics[0].row_id, doc.row_id(1));
  EXPECT_EQ(v.diagnostics[0].column, 1u);
  EXPECT_EQ(v.diagnostics[3].column, 4u);  // the empty duration cell
  EXPECT_EQ(v.diagnostics[7].row, 2u);
  EXPECT_EQ(v.diagnostics[7].column, 5u);
  EXPECT_EQ(v.diagnostics[10].row, 3u);
  EXPECT_EQ(v.diagnostics[10].column, 5u);
}

TEST(TableDocumentValidate, HeaderRowAndFileProblems) {
  TableDocument doc = doc_of("maneuver,v_hor_kmh,v_vert_kmh,headng_deg,duration_min\n0,0,0,0,0\n1,100,0,0\n");
  const Validation& v = doc.validate();
  ASSERT_EQ(v.diagnostics.size(), 3u);
  EXPECT_EQ(v.diagnostics[0].place, ProblemPlace::Header);  // unknown column, at its cell
  EXPECT_EQ(v.diagnostics[0].column, 3u);
  EXPECT_EQ(v.diagnostics[1].place, ProblemPlace::Header);  // missing heading_deg: the header
  EXPECT_FALSE(v.diagnostics[1].column);
  EXPECT_EQ(v.diagnostics[2].place, ProblemPlace::Row);  // row has 4 fields
  EXPECT_EQ(v.diagnostics[2].row, 1u);
  EXPECT_FALSE(v.diagnostics[2].column);
  EXPECT_EQ(v.diagnostics[2].diagnostic.message, "row has 4 fields, header has 5");
}

TEST(TableDocumentValidate, PositionsFollowEditsThatMoveLines) {
  TableDocument doc = doc_of(kSmall);
  ASSERT_FALSE(doc.set_note(1, "two\nlines").empty());  // every later line moves down one
  ASSERT_FALSE(doc.set_cell(3, 4, "-1").empty());
  const Validation& v = doc.validate();
  ASSERT_EQ(v.diagnostics.size(), 1u);
  EXPECT_EQ(v.diagnostics[0].diagnostic.line, 8);
  EXPECT_EQ(v.diagnostics[0].row, 3u);
  EXPECT_EQ(v.diagnostics[0].column, 4u);
  EXPECT_EQ(v.diagnostics[0].diagnostic.message, "duration_min must be > 0, got -1");
}

TEST(TableDocumentValidate, TheFlightKeepsTheLastValidTable) {
  TableDocument doc = doc_of(kSmall);
  ASSERT_TRUE(doc.validate().ok);
  const double v1 = doc.last_valid_plan()->maneuvers[1].v_hor_mps;
  ASSERT_FALSE(doc.set_cell(1, 1, "12km").empty());
  EXPECT_FALSE(doc.validate().ok);
  ASSERT_TRUE(doc.last_valid_plan());
  EXPECT_DOUBLE_EQ(doc.last_valid_plan()->maneuvers[1].v_hor_mps, v1);
  ASSERT_FALSE(doc.set_cell(1, 1, "36").empty());
  EXPECT_TRUE(doc.validate().ok);
  EXPECT_DOUBLE_EQ(doc.last_valid_plan()->maneuvers[1].v_hor_mps, 10.0);
}

TEST(TableDocumentValidate, ABrokenFileOpensWithoutAValidPlan) {
  const TableDocument doc = doc_of("v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,x,0,1\n");
  EXPECT_FALSE(doc.validate().ok);
  EXPECT_FALSE(doc.last_valid_plan());
  EXPECT_EQ(doc.cell_text(1, 1), "x");
}

TEST(TableDocumentValidate, AnEmptiedRowIsFlagged) {
  TableDocument doc = doc_of("v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n100,0,0,1\n100,0,0,1\n");
  for (std::size_t c = 0; c < 4; ++c) ASSERT_FALSE(doc.set_cell(1, c, "").empty());
  const Validation& v = doc.validate();
  EXPECT_TRUE(v.ok);  // the reader skips it
  ASSERT_EQ(v.diagnostics.size(), 1u);
  EXPECT_EQ(v.diagnostics[0].diagnostic.severity, Severity::Warning);
  EXPECT_EQ(v.diagnostics[0].row, 1u);
}

// Speed is measured in bench/table_document_bench.cpp; this checks the big table stays right.
TEST(TableDocumentValidate, AThousandRowsValidateAfterEveryEdit) {
  std::string text = "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n0,0,0,0,0,start\n";
  for (int i = 1; i < 1000; ++i) text += std::to_string(i) + ",180,0," + std::to_string(i * 3) + ",0.5,turn\n";
  TableDocument doc = doc_of(text);
  for (int i = 0; i < 20; ++i) {
    ASSERT_FALSE(doc.set_cell(500, 1, std::to_string(170 + i)).empty());
    ASSERT_TRUE(doc.validate().ok);
    EXPECT_NEAR(doc.last_valid_plan()->maneuvers[500].v_hor_mps, (170 + i) / 3.6, 1e-12);
  }
  EXPECT_EQ(doc.last_valid_plan()->maneuvers.size(), 1000u);
}

}  // namespace
}  // namespace gyropanel
