// TableDocument::settings and set_settings: the `#!` lines above the header read and
// rewritten as one undoable step, every other line of the file kept byte for byte.
#include <gtest/gtest.h>

#include <string>

#include "gyropanel/document/edit_history.hpp"
#include "gyropanel/document/table_document.hpp"

namespace gyropanel {
namespace {

constexpr const char* kTable =
    "# Flight over Innsbruck\n"
    "#! qnh_hpa = 1002\n"
    "# the day's weather\n"
    "#! fail = vacuum@600\n"
    "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n"
    "0,0,0,0,0\n"
    "1,100,0,0,2.50\n";

TableDocument document_from_text(const std::string& text) { return TableDocument::from_text(text, "t.csv"); }

TEST(TableDocumentSettings, ReadsTheSettingLinesAboveTheHeader) {
  const FlightSettings s = document_from_text(kTable).settings();
  EXPECT_DOUBLE_EQ(s.environment.qnh_hpa, 1002.0);
  ASSERT_EQ(s.environment.failures.size(), 1u);
  EXPECT_EQ(s.environment.failures[0].kind, FailureKind::Vacuum);
  EXPECT_DOUBLE_EQ(s.environment.failures[0].from_s, 600.0);
}

TEST(TableDocumentSettings, NewSettingsGoAfterTheirNeighboursAndEveryOtherLineStaysWhereItWas) {
  TableDocument doc = document_from_text(kTable);
  FlightSettings s = doc.settings();
  s.environment.isa_dev_c = -15.0;
  s.environment.failures.push_back({FailureKind::Pitot, 900.0});
  const Change undo = doc.set_settings(s);
  ASSERT_FALSE(undo.empty());
  EXPECT_EQ(undo.label, "Change flight settings");
  EXPECT_EQ(doc.serialize(),
            "# Flight over Innsbruck\n"
            "#! qnh_hpa = 1002\n"
            "#! isa_dev_c = -15\n"
            "# the day's weather\n"
            "#! fail = vacuum@600\n"
            "#! fail = pitot@900\n"
            "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n"
            "0,0,0,0,0\n"
            "1,100,0,0,2.50\n");
  EXPECT_EQ(doc.settings(), s);
  EXPECT_TRUE(doc.validate().ok);
}

TEST(TableDocumentSettings, WindLayersAreAddedAfterTheLastAndRemovedAlone) {
  const std::string text =
      "#! wind = 270@10@1000\n"
      "# aloft\n"
      "#!  wind =  300@25@5000\n"
      "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n";
  TableDocument doc = document_from_text(text);
  FlightSettings s = doc.settings();
  ASSERT_EQ(s.environment.wind.size(), 2u);
  s.environment.wind.erase(s.environment.wind.begin());
  s.environment.wind.push_back({310, 40, 9000.0});
  ASSERT_FALSE(doc.set_settings(s).empty());
  EXPECT_EQ(doc.serialize(),
            "# aloft\n"
            "#!  wind =  300@25@5000\n"
            "#! wind = 310@40@9000\n"
            "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n");
  EXPECT_EQ(doc.settings(), s);
  EXPECT_TRUE(doc.validate().ok);
}

TEST(TableDocumentSettings, AChangedValueKeepsItsLinesSpacingAndTheUnchangedLinesStayByteForByte) {
  const std::string text =
      "#!  origin_lat_deg=47.26   \n"
      "#!qnh_hpa  =  1002,,,,\n"
      "#! fail = vacuum@600\n"
      "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n";
  TableDocument doc = document_from_text(text);
  FlightSettings s = doc.settings();
  s.environment.qnh_hpa = 995.5;
  doc.set_settings(s);
  EXPECT_EQ(doc.serialize(),
            "#!  origin_lat_deg=47.26   \n"
            "#!qnh_hpa  =  995.5,,,,\n"
            "#! fail = vacuum@600\n"
            "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n");
  EXPECT_EQ(doc.settings(), s);
}

TEST(TableDocumentSettings, AMalformedSettingLineStaysAsWrittenAndIsReportedAtItsColumn) {
  const std::string text =
      "#! qnh_hpa 1002\n"
      "#! gust = 270@15\n"
      "#! isa_dev_c = cold\n"
      "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n";
  TableDocument doc = document_from_text(text);
  FlightSettings s = doc.settings();
  s.environment.isa_dev_c = -5.0;
  s.environment.qnh_hpa = 1020.0;
  ASSERT_FALSE(doc.set_settings(s).empty());
  // A line of its key that does not read comes first (the new one is not "set twice");
  // with none and no key before it in the file, a new line goes above the first setting line.
  EXPECT_EQ(doc.serialize(),
            "#! qnh_hpa = 1020\n"
            "#! qnh_hpa 1002\n"
            "#! gust = 270@15\n"
            "#! isa_dev_c = cold\n"
            "#! isa_dev_c = -5\n"
            "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n");
  const Validation& v = doc.validate();
  EXPECT_FALSE(v.ok);
  ASSERT_EQ(v.diagnostics.size(), 3u);
  EXPECT_EQ(v.diagnostics[0].diagnostic.line, 2);
  EXPECT_EQ(v.diagnostics[0].diagnostic.column, 4);  // the key of a line without '='
  EXPECT_EQ(v.diagnostics[1].diagnostic.line, 3);
  EXPECT_EQ(v.diagnostics[1].diagnostic.column, 4);  // the unknown key
  EXPECT_EQ(v.diagnostics[2].diagnostic.line, 4);
  EXPECT_EQ(v.diagnostics[2].diagnostic.column, 16);  // the value that is no number
}

TEST(TableDocumentSettings, ASpreadsheetsQuotedSettingLineIsReadAndRewrittenInTheSameQuotedForm) {
  const std::string text =
      "\"#! origin_lon_deg = 7,25\",,,\n"
      "\"#! qnh_hpa = 1002\",,,\n"
      "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n";
  TableDocument doc = document_from_text(text);
  FlightSettings s = doc.settings();
  EXPECT_DOUBLE_EQ(s.environment.origin_lon_deg, 7.25);
  EXPECT_DOUBLE_EQ(s.environment.qnh_hpa, 1002.0);
  EXPECT_TRUE(doc.validate().ok);
  s.environment.origin_lon_deg = 7.5;
  doc.set_settings(s);
  EXPECT_EQ(doc.serialize(),
            "\"#! origin_lon_deg = 7,5\",,,\n"
            "\"#! qnh_hpa = 1002\",,,\n"
            "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n");
  EXPECT_EQ(doc.settings(), s);
}

TEST(TableDocumentSettings, WithoutSettingsTheBlockGoesJustAboveTheHeader) {
  TableDocument doc =
      document_from_text("# notes\n\nv_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n");
  FlightSettings s;
  s.environment.qnh_hpa = 995.0;
  doc.set_settings(s);
  EXPECT_EQ(doc.serialize(),
            "# notes\n\n#! qnh_hpa = 995\nv_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n");
}

TEST(TableDocumentSettings, TheSameSettingsChangeNothing) {
  const std::string text = "#!qnh_hpa=1002\nv_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n1,0,0,1\n";
  TableDocument doc = document_from_text(text);
  EXPECT_TRUE(doc.set_settings(doc.settings()).empty());
  EXPECT_EQ(doc.serialize(), text);
}

TEST(TableDocumentSettings, NoSettingsRemovesTheLinesAndUndoRestoresTheExactBytes) {
  TableDocument doc = document_from_text(kTable);
  EditHistory history;
  history.record(doc.set_settings(FlightSettings{}));
  EXPECT_EQ(doc.serialize(),
            "# Flight over Innsbruck\n"
            "# the day's weather\n"
            "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n"
            "0,0,0,0,0\n"
            "1,100,0,0,2.50\n");
  EXPECT_EQ(history.undo_label(), "Change flight settings");
  ASSERT_TRUE(history.undo(doc));
  EXPECT_EQ(doc.serialize(), kTable);
  ASSERT_TRUE(history.redo(doc));
  EXPECT_EQ(doc.settings(), FlightSettings{});
}

TEST(TableDocumentSettings, ACrlfFileStaysCrlf) {
  const std::string text =
      "\xEF\xBB\xBF# top\r\n#! qnh_hpa = "
      "1002\r\nv_hor_kmh,v_vert_kmh,heading_deg,duration_min\r\n0,0,0,0\r\n1,0,0,1\r\n";
  TableDocument doc = document_from_text(text);
  EXPECT_EQ(doc.serialize(), text);
  FlightSettings s = doc.settings();
  s.environment.kollsman_hpa = 1000.0;
  const Change undo = doc.set_settings(s);
  EXPECT_EQ(doc.serialize(),
            "\xEF\xBB\xBF# top\r\n#! qnh_hpa = 1002\r\n#! kollsman_hpa = 1000\r\n"
            "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\r\n0,0,0,0\r\n1,0,0,1\r\n");
  doc.apply(undo);
  EXPECT_EQ(doc.serialize(), text);
}

TEST(TableDocumentSettings, ATableWithNoHeaderGetsTheLinesAtItsEnd) {
  const std::string text = "# only a comment";
  TableDocument doc = document_from_text(text);
  ASSERT_FALSE(doc.has_header());
  FlightSettings s;
  s.environment.qnh_hpa = 1020.0;
  const Change undo = doc.set_settings(s);
  EXPECT_EQ(doc.serialize(), "# only a comment\n#! qnh_hpa = 1020\n");
  EXPECT_DOUBLE_EQ(doc.settings().environment.qnh_hpa, 1020.0);
  doc.apply(undo);
  EXPECT_EQ(doc.serialize(), text);
}

TEST(TableDocumentSettings, AnInvalidValueIsReportedAtItsPlaceInTheFile) {
  TableDocument doc = document_from_text(kTable);
  FlightSettings s = doc.settings();
  s.environment.qnh_hpa = 5000.0;  // out of range
  doc.set_settings(s);
  const Validation& v = doc.validate();
  EXPECT_FALSE(v.ok);
  ASSERT_FALSE(v.diagnostics.empty());
  EXPECT_EQ(v.diagnostics[0].diagnostic.line, 2);
}

}  // namespace
}  // namespace gyropanel
