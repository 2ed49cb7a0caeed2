// The import shared by `gyropanel import` and a track dropped on the window, and the export
// format a file name asks for.
#include "gyropanel/interop/track_import.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>

#include "gyropanel/interop/export_build.hpp"
#include "gyropanel/interop/fit_cancel.hpp"
#include "gyropanel/model/csv.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel::interop {
namespace {

TEST(TrackImport, FitsTheCessnaTrackAndNamesTheTrackInTheTable) {
  std::string track = GYROPANEL_SOURCE_DIR;  // appended: GCC 12 warns wrongly about a concatenation here
  track.append("/tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx");
  const TrackImport r = import_track(track, TrackFormat::Gpx, {}, "/abs/cessna.gpx", "cessna.csv", "a test");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.fixes_read, 442u);
  EXPECT_EQ(r.fixes_kept, 442u);
  EXPECT_EQ(r.plan.maneuver_count(), 16);
  EXPECT_EQ(r.plan.settings.track, "/abs/cessna.gpx");
  EXPECT_EQ(r.table_text.rfind("# Imported by a test from gpx_Cessna", 0), 0u);
  EXPECT_LE(r.deviation.max_horizontal_m, 25.0);
  EXPECT_EQ(dropped_text(r.dropped), "none dropped");
}

// The table as written: durations to 5 decimals of a minute, and the fixes' noise about the
// field (the fitted path dips 0.4 m below it at 2:00) not reported as a descent.
TEST(TrackImport, TheCessnaTableIsTidyAndReadsBackWithoutAWarning) {
  std::string track = GYROPANEL_SOURCE_DIR;
  track.append("/tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx");
  const TrackImport r = import_track(track, TrackFormat::Gpx, {}, "/abs/cessna.gpx", "cessna.csv", "a test");
  ASSERT_TRUE(r.ok());
  const TableReadResult back = read_table_text(r.table_text, "cessna.csv");
  ASSERT_TRUE(back.plan);
  EXPECT_TRUE(back.diagnostics.empty()) << format_diagnostic(back.diagnostics.front());
  const csv::Document doc = csv::parse(r.table_text);
  ASSERT_EQ(doc.records.size(), 18u);  // the header, the start and 16 maneuvers
  for (std::size_t k = 1; k < doc.records.size(); ++k) {
    const std::string& duration = doc.records[k].fields[4].text;
    const std::size_t dot = duration.find('.');
    EXPECT_TRUE(dot == std::string::npos || duration.size() - dot - 1 <= 5) << duration;
  }
  EXPECT_LE(r.deviation.max_horizontal_m, 25.0);  // measured on the table read back from its text
  EXPECT_LE(r.deviation.max_vertical_m, 12.0);
  // The reader's allowance is the import's default vertical tolerance.
  EXPECT_EQ(FitTolerance{}.vertical_m, kRecordedDescentWarningBelowM);
}

TEST(TrackImport, SaysWhyABadOrAOneFixTrackGivesNoTable) {
  test::TempDir dir("track-import");
  const std::string bad = (dir.path() / "bad.gpx").string();
  std::ofstream(bad) << "<gpx><trk><trkseg>\n<trkpt lat=\"40\" lon=\"x\"></trkpt>\n";
  const TrackImport r = import_track(bad, TrackFormat::Gpx, {}, bad, "bad.csv", "a test");
  EXPECT_EQ(r.failure, TrackImport::Failure::ReadErrors);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics.front().line, 2);
  EXPECT_TRUE(r.table_text.empty());
}

// The window's import stops when its flag is set: read and cleaned, then Cancelled before the
// fit (what the window's command-line check uses), and a flag left unset changes nothing.
TEST(TrackImport, ACancelFlagSetStopsItBeforeTheFitAndOneUnsetChangesNothing) {
  std::string track = GYROPANEL_SOURCE_DIR;
  track.append("/tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx");
  const std::atomic<bool> set{true}, unset{false};
  const TrackImport stopped =
      import_track(track, TrackFormat::Gpx, {}, "/abs/cessna.gpx", "cessna.csv", "a test", {}, std::nullopt, {}, &set);
  EXPECT_EQ(stopped.failure, TrackImport::Failure::Cancelled);
  EXPECT_EQ(stopped.fixes_kept, 442u);
  EXPECT_TRUE(stopped.table_text.empty());
  const TrackImport whole = import_track(track, TrackFormat::Gpx, {}, "/abs/cessna.gpx", "cessna.csv", "a test", {},
                                         std::nullopt, {}, &unset);
  ASSERT_TRUE(whole.ok());
  EXPECT_EQ(whole.table_text,
            import_track(track, TrackFormat::Gpx, {}, "/abs/cessna.gpx", "cessna.csv", "a test").table_text);
}

TEST(CancelScope, ThrowsOnlyWhileItsFlagIsSetAndOnlyWithinIt) {
  std::atomic<bool> flag{false};
  EXPECT_NO_THROW(throw_if_cancelled());  // no scope: never
  {
    const CancelScope scope(&flag);
    EXPECT_NO_THROW(throw_if_cancelled());
    flag = true;
    EXPECT_THROW(throw_if_cancelled(), ImportCancelled);
    {
      const CancelScope inner(nullptr);  // a nested import without a flag
      EXPECT_NO_THROW(throw_if_cancelled());
    }
    EXPECT_THROW(throw_if_cancelled(), ImportCancelled);
  }
  EXPECT_NO_THROW(throw_if_cancelled());
}

TEST(ExportFormat, ComesFromTheExtensionInAnyCase) {
  EXPECT_EQ(export_format_of_path("/a/b/flight.KML"), "kml");
  EXPECT_EQ(export_format_of_path("x.gpx"), "gpx");
  EXPECT_EQ(export_format_of_path("x.igc"), "igc");
  EXPECT_EQ(export_format_of_path("x.acmi"), "acmi");
  EXPECT_EQ(export_format_of_path("x.csv"), "csv");
  EXPECT_EQ(export_format_of_path("x.txt"), "");
  EXPECT_EQ(export_format_of_path("gpx"), "");
  EXPECT_FALSE(export_text("csv", ExportFlight{}));  // the command line's, with the trace's columns
}

}  // namespace
}  // namespace gyropanel::interop
