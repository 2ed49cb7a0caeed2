// The one diagnostics sink of the track readers: its message form, its count and its cap, and
// every reader stopping at the same cap on a file of garbage.
#include "gyropanel/interop/reader_diagnostics.hpp"

#include <string>

#include <gtest/gtest.h>

#include "gyropanel/interop/track.hpp"

namespace gyropanel::interop {
namespace {

TEST(ReaderDiagnostics, FormatsEachErrorAtFileLineAndColumn) {
  ReaderDiagnostics issues("track.gpx");
  issues.error(3, 7, "lon must be a number, got \"x\"");
  issues.error(5, 0, "row has 2 fields, header has 4");
  const std::vector<Diagnostic> list = issues.take();
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(format_diagnostic(list[0]), "track.gpx:3:7: error: lon must be a number, got \"x\"");
  EXPECT_EQ(format_diagnostic(list[1]), "track.gpx:5: error: row has 2 fields, header has 4");
}

TEST(ReaderDiagnostics, IsFullAfterTheCapAndAtOnceWhenStopped) {
  ReaderDiagnostics issues("t.igc");
  EXPECT_FALSE(issues.any());
  for (int k = 1; k < kMaxReaderErrors; ++k) issues.error(k, 1, "bad");
  EXPECT_TRUE(issues.any());
  EXPECT_FALSE(issues.full());
  issues.error(kMaxReaderErrors, 1, "bad");
  EXPECT_TRUE(issues.full());
  EXPECT_EQ(issues.errors(), kMaxReaderErrors);

  ReaderDiagnostics once("t.acmi");
  once.error(1, 1, "not ACMI");
  once.stop();
  EXPECT_TRUE(once.full());
  EXPECT_EQ(once.take().size(), 1u);
}

// One bad fix a line, many more lines than the cap.
std::string garbage(TrackFormat format, int lines) {
  std::string text;
  switch (format) {
    case TrackFormat::Gpx:
      text = "<gpx><trk><trkseg>\n";
      for (int k = 0; k < lines; ++k)
        text += "<trkpt lat=\"x\" lon=\"1\"><ele>1</ele><time>2019-02-17T00:00:00Z</time></trkpt>\n";
      return text + "</trkseg></trk></gpx>\n";
    case TrackFormat::Kml:
      text = "<kml><Placemark>\n";
      for (int k = 0; k < lines; ++k) text += "<Point><coordinates>x,1,1</coordinates></Point>\n";
      return text + "</Placemark></kml>\n";
    case TrackFormat::Igc:
      text = "HFDTE170219\n";
      for (int k = 0; k < lines; ++k) text += "B12XX000000000N000000000EA0000000000\n";
      return text;
    case TrackFormat::Acmi:
      text = "FileType=text/acmi/tacview\n";
      for (int k = 0; k < lines; ++k) text += "#x\n";
      return text;
    case TrackFormat::Csv:
      text = "time,lat,lon,alt\n";
      for (int k = 0; k < lines; ++k) text += "0,x,1,1\n";
      return text;
  }
  return text;
}

TEST(ReaderDiagnostics, EveryReaderStopsAtTheSameCap) {
  for (TrackFormat f : {TrackFormat::Gpx, TrackFormat::Kml, TrackFormat::Igc, TrackFormat::Acmi, TrackFormat::Csv}) {
    const TrackReadResult r = read_track_text(garbage(f, 3 * kMaxReaderErrors), f, "g");
    EXPECT_EQ(int(r.diagnostics.size()), kMaxReaderErrors) << track_format_name(f);
    ASSERT_FALSE(r.diagnostics.empty()) << track_format_name(f);
    EXPECT_EQ(r.diagnostics.front().line, 2)
        << track_format_name(f) << ": " << format_diagnostic(r.diagnostics.front());
  }
}

}  // namespace
}  // namespace gyropanel::interop
