// The track readers: each format's fixes, its errors at FILE:LINE, and the cleaning.
#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_import.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "gyropanel/model/flight_settings.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::interop {
namespace {

using ::testing::HasSubstr;

std::string errors_of(const TrackReadResult& r) {
  std::string all;
  for (const Diagnostic& d : r.diagnostics) all += format_diagnostic(d) + "\n";
  return all;
}

constexpr std::int64_t k2019_02_17 = 1550361600000;  // 2019-02-17T00:00:00Z

TEST(TrackTime, ReadsIso8601WithZonesAndFractionsToTheMillisecond) {
  EXPECT_EQ(parse_iso_time_ms("2019-02-17T00:00:00Z"), k2019_02_17);
  EXPECT_EQ(parse_iso_time_ms("2019-02-17T01:00:00.250+01:00"), k2019_02_17 + 250);
  EXPECT_EQ(parse_iso_time_ms("2019-02-16T19:00:00-05:00"), k2019_02_17);
  EXPECT_EQ(parse_iso_time_ms(" 2019-02-17T00:00:00 "), k2019_02_17);  // no zone: UTC
  EXPECT_FALSE(parse_iso_time_ms("2019-02-30T00:00:00Z"));
  EXPECT_FALSE(parse_iso_time_ms("2019-02-17"));
  EXPECT_FALSE(parse_iso_time_ms("2019-02-17T00:00:00Zjunk"));
}

TEST(TrackFormat, ComesFromTheFileExtension) {
  EXPECT_EQ(track_format_of_path("a/b.GPX"), TrackFormat::Gpx);
  EXPECT_EQ(track_format_of_path("x.txt.acmi"), TrackFormat::Acmi);
  EXPECT_EQ(track_format_of_path("flight.igc"), TrackFormat::Igc);
  EXPECT_FALSE(track_format_of_path("dir.kml/track"));
  EXPECT_FALSE(track_format_of_path("track.fit"));
}

TEST(TrackFormat, IsSniffedFromTheFirstBytes) {
  EXPECT_EQ(sniff_track_format("<?xml version=\"1.0\"?>\n<!-- a logger -->\n<gpx version=\"1.1\">"), TrackFormat::Gpx);
  EXPECT_EQ(sniff_track_format("\xEF\xBB\xBF<?xml version=\"1.0\"?><kml xmlns=\"x\"><Document>"), TrackFormat::Kml);
  EXPECT_EQ(sniff_track_format("<gpx creator=\"x\">"), TrackFormat::Gpx);  // no prologue
  EXPECT_EQ(sniff_track_format("AXXXABC FLIGHT:1\r\nHFDTE170219\r\nB1200..."), TrackFormat::Igc);
  EXPECT_EQ(sniff_track_format("FileType=text/acmi/tacview\nFileVersion=2.2\n"), TrackFormat::Acmi);
  EXPECT_FALSE(sniff_track_format("<?xml version=\"1.0\"?><svg>"));
  EXPECT_FALSE(sniff_track_format("AXXX\nB1200..."));       // an A record, but no H record after it
  EXPECT_FALSE(sniff_track_format("Alt,Speed\nHigh,1\n"));  // a CSV line, not an A record
  EXPECT_EQ(sniff_track_format("Altitude,Latitude,Longitude,Time\n"), TrackFormat::Csv);
  EXPECT_FALSE(sniff_track_format(""));
}

TEST(TrackFormat, ACsvOfFixesIsATrackAndAManeuverTableIsNot) {
  EXPECT_EQ(sniff_track_format("time,lat,lon,alt\n0,47,8,500\n"), TrackFormat::Csv);
  EXPECT_EQ(sniff_track_format("t_s,x_m,latitude_deg,longitude_deg,altitude_msl_m\n"), TrackFormat::Csv);  // export
  EXPECT_EQ(sniff_track_format("# from the logger\n\"Time\",\"Latitude\",\"Longitude\"\n"), TrackFormat::Csv);
  EXPECT_FALSE(sniff_track_format("maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n0,0,0,0,0,\n"));
  EXPECT_FALSE(sniff_track_format("# a table\n#! track = a.gpx\nv_hor_kmh,v_vert_kmh,heading_deg,duration_min\n"));
  // A table that happens to have a latitude column is still a table: it has v_hor_kmh.
  EXPECT_FALSE(sniff_track_format("v_hor_kmh,v_vert_kmh,heading_deg,duration_min,lat,lon\n"));
  EXPECT_FALSE(sniff_track_format("time,lat,alt\n"));  // no longitude: not fixes
}

TEST(TrackFormat, OfAFileGoesByItsContentThenItsName) {
  test::TempDir dir("track-sniff");
  const auto file = [&](const char* name, const std::string& text) {
    test::write_bytes(dir / name, text);
    return (dir / name);
  };
  EXPECT_EQ(track_format_of_file(file("a.csv", "<?xml version=\"1.0\"?>\n<gpx>")), TrackFormat::Gpx);
  EXPECT_EQ(track_format_of_file(file("b.txt", "AXXX\nHFDTE170219\n")), TrackFormat::Igc);
  EXPECT_EQ(track_format_of_file(file("c.csv", "time,lat,lon,alt\n")), TrackFormat::Csv);
  EXPECT_FALSE(track_format_of_file(file("d.csv", "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n")));
  EXPECT_FALSE(track_format_of_file(file("e.csv", "")));
  EXPECT_FALSE(track_format_of_file(file("f.txt", "hello\n")));
  EXPECT_EQ(track_format_of_file(file("g.gpx", "not xml at all\n")),
            TrackFormat::Gpx);  // its name: the import says why
  EXPECT_EQ(track_format_of_file(dir / "missing.kml"), TrackFormat::Kml);
  EXPECT_FALSE(track_format_of_file(dir / "missing.csv"));
}

const char* kGpx = R"(<?xml version="1.0"?>
<gpx version="1.1" xmlns="http://www.topografix.com/GPX/1/1">
 <trk><trkseg>
  <trkpt lat="47.5" lon="8.25"><ele>400</ele><time>2019-02-17T00:00:00Z</time></trkpt>
  <trkpt lat="47.501" lon="8.25"><ele>410.5</ele><time>2019-02-17T00:00:02Z</time></trkpt>
 </trkseg></trk>
</gpx>
)";

TEST(GpxReader, ReadsTrackPoints) {
  const TrackReadResult r = read_track_text(kGpx, TrackFormat::Gpx, "t.gpx");
  ASSERT_EQ(errors_of(r), "");
  ASSERT_EQ(r.fixes.size(), 2u);
  EXPECT_EQ(r.fixes[1].time_unix_ms, k2019_02_17 + 2000);
  EXPECT_DOUBLE_EQ(r.fixes[1].lat_deg, 47.501);
  EXPECT_DOUBLE_EQ(r.fixes[1].altitude_msl_m, 410.5);
  EXPECT_EQ(r.fixes[1].line, 5);
}

TEST(GpxReader, ReadsTheTimedRouteWhenThereIsNoTrack) {
  const std::string gpx = R"(<gpx><rte>
<rtept lat="1" lon="2"><ele>3</ele><time>2019-02-17T00:00:00Z</time></rtept>
<rtept lat="1.001" lon="2"><ele>3</ele><time>2019-02-17T00:00:05Z</time></rtept></rte></gpx>)";
  const TrackReadResult r = read_track_text(gpx, TrackFormat::Gpx, "r.gpx");
  ASSERT_EQ(errors_of(r), "");
  EXPECT_EQ(r.fixes.size(), 2u);
}

TEST(GpxReader, ReportsTruncatedXmlAtItsLine) {
  const std::string cut(kGpx, 200);
  const TrackReadResult r = read_track_text(cut, TrackFormat::Gpx, "cut.gpx");
  EXPECT_THAT(errors_of(r), HasSubstr("cut.gpx:5:"));
  EXPECT_THAT(errors_of(r), HasSubstr("error: not well-formed XML"));
}

TEST(GpxReader, LocatesEachBadValueAtItsLineAndColumn) {
  const std::string gpx = R"(<gpx>
<trk><trkseg><trkpt lat="97" lon="8"><ele>1</ele><time>2019-02-17T00:00:00Z</time></trkpt>
<trkpt lat="47" lon="x"><ele>1</ele><time>2019-02-17T00:00:00Z</time></trkpt>
<trkpt lat="47" lon="8"><ele>1</ele></trkpt></trkseg></trk></gpx>)";
  const std::string e = errors_of(read_track_text(gpx, TrackFormat::Gpx, "b.gpx"));
  EXPECT_THAT(e, HasSubstr("b.gpx:2:14: error: latitude must be between -90 and 90, got 97"));
  EXPECT_THAT(e, HasSubstr("b.gpx:3:1: error: lon must be a number, got \"x\""));
  EXPECT_THAT(e, HasSubstr("b.gpx:4:1: error: track point has no <time>"));
}

TEST(TrackReader, RefusesNoFixesOneFixBinaryAndEmptyFiles) {
  EXPECT_THAT(errors_of(read_track_text("<gpx></gpx>\n", TrackFormat::Gpx, "e.gpx")),
              HasSubstr("e.gpx:1: error: no fixes"));
  const std::string one = R"(<gpx><trk><trkseg>
<trkpt lat="1" lon="2"><ele>3</ele><time>2019-02-17T00:00:00Z</time></trkpt></trkseg></trk></gpx>)";
  EXPECT_THAT(errors_of(read_track_text(one, TrackFormat::Gpx, "o.gpx")), HasSubstr("o.gpx:2: error: only one fix"));
  EXPECT_THAT(errors_of(read_track_text(std::string("AB\0CD", 5), TrackFormat::Igc, "b.igc")), HasSubstr("binary"));
  EXPECT_THAT(errors_of(read_track_text("", TrackFormat::Csv, "z.csv")), HasSubstr("z.csv: error: file is empty"));
  EXPECT_THAT(errors_of(read_track_file("/nonexistent/x.gpx", TrackFormat::Gpx)), HasSubstr("cannot read file"));
}

TEST(IgcReader, TakesTheGnssAltitudeAndTheDateAndGoesPastMidnight) {
  const std::string igc =
      "AXXX001\r\nHFDTE170219\r\n"
      "B2359582824566N08150244WA0001900029\r\n"
      "B0000012824666S08150244EA0001900031\r\n";
  const TrackReadResult r = read_track_text(igc, TrackFormat::Igc, "g.igc");
  ASSERT_EQ(errors_of(r), "");
  ASSERT_EQ(r.fixes.size(), 2u);
  EXPECT_EQ(r.fixes[0].time_unix_ms, k2019_02_17 + (23 * 3600 + 59 * 60 + 58) * 1000);
  EXPECT_EQ(r.fixes[1].time_unix_ms, k2019_02_17 + 86400000 + 1000);  // the next day
  EXPECT_NEAR(r.fixes[0].lat_deg, 28 + 24.566 / 60, 1e-12);
  EXPECT_NEAR(r.fixes[0].lon_deg, -(81 + 50.244 / 60), 1e-12);
  EXPECT_NEAR(r.fixes[1].lat_deg, -(28 + 24.666 / 60), 1e-12);
  EXPECT_EQ(r.fixes[1].altitude_msl_m, 31);
  EXPECT_EQ(r.altitude_source, "GNSS altitude");
}

TEST(IgcReader, FallsBackToThePressureAltitudeWhenThereIsNoGnssAltitude) {
  const std::string igc =
      "HFDTEDATE:170219,01\nB1200002824566N08150244WA-001200000\nB1200012824566N08150244WA0002000000\n";
  const TrackReadResult r = read_track_text(igc, TrackFormat::Igc, "p.igc");
  ASSERT_EQ(errors_of(r), "");
  EXPECT_EQ(r.fixes[0].altitude_msl_m, -12);
  EXPECT_EQ(r.fixes[1].altitude_msl_m, 20);
  EXPECT_THAT(r.altitude_source, HasSubstr("pressure altitude"));
}

TEST(IgcReader, LocatesEachBadRecordAtItsLineAndColumn) {
  const std::string igc =
      "HFDTE170219\nB12000028245x6N08150244WA0001900029\nB120000\nB1200002824566N08150244WA0001900029\n";
  const std::string e = errors_of(read_track_text(igc, TrackFormat::Igc, "x.igc"));
  EXPECT_THAT(e, HasSubstr("x.igc:2:8: error: B record latitude"));
  EXPECT_THAT(e, HasSubstr("x.igc:3:1: error: B record is too short"));
  EXPECT_THAT(errors_of(read_track_text("B1200002824566N08150244WA0001900029\nB1200012824566N08150244WA0001900029\n",
                                        TrackFormat::Igc, "d.igc")),
              HasSubstr("d.igc:1:1: error: B record before any HFDTE"));
}

// A B record at 12:00:ss, 28°24.566'N 81°50.244'W, with its validity, pressure and GNSS altitudes.
std::string b_record(int second, char validity, int pressure_m, int gnss_m) {
  char line[64];
  std::snprintf(line, sizeof line, "B1200%02d2824566N08150244W%c%05d%05d\n", second, validity, pressure_m, gnss_m);
  return line;
}

TEST(IgcReader, LeavesOutAndCountsTheFixesWithoutAGpsFix) {
  // A logger's first records before its GPS has a fix (V, GNSS altitude 0), then one more V
  // between valid ones.
  std::string igc = "HFDTE170219\n";
  for (int s = 0; s < 8; ++s) igc += b_record(s, 'V', 100, 0);
  igc += b_record(8, 'A', 100, 130) + b_record(9, 'V', 101, 0) + b_record(10, 'A', 102, 132);
  const TrackReadResult r = read_track_text(igc, TrackFormat::Igc, "v.igc");
  ASSERT_EQ(errors_of(r), "");
  EXPECT_EQ(r.no_gps_fix, 9);
  ASSERT_EQ(r.fixes.size(), 2u);
  EXPECT_EQ(r.fixes[0].line, 10);
  EXPECT_EQ(r.fixes[0].altitude_msl_m, 130);  // GNSS: the V records' zeros do not count
  EXPECT_EQ(r.fixes[1].altitude_msl_m, 132);
  EXPECT_EQ(r.altitude_source, "GNSS altitude");
  DroppedFixes dropped;
  dropped.no_gps_fix = r.no_gps_fix;
  EXPECT_EQ(dropped_text(dropped), "9 dropped: no GPS fix (validity V)");
  dropped.duplicates = 2;
  EXPECT_EQ(dropped_text(dropped),
            "11 dropped (9 with no GPS fix (validity V), 2 duplicates, 0 with the time going "
            "backwards, 0 impossible jumps)");
}

TEST(IgcReader, ATrackWithNoGpsFixAtAllIsAnError) {
  const std::string igc = "HFDTE170219\n" + b_record(0, 'V', 100, 0) + b_record(1, 'V', 100, 0);
  EXPECT_THAT(errors_of(read_track_text(igc, TrackFormat::Igc, "n.igc")),
              HasSubstr("n.igc:3: error: no fixes: all 2 B records have validity V"));
  EXPECT_THAT(errors_of(read_track_text("HFDTE170219\nB1200002824566N08150244WX0010000130\n" + b_record(1, 'A', 1, 1),
                                        TrackFormat::Igc, "x.igc")),
              HasSubstr("x.igc:2:25: error: B record validity must be A (3-D fix) or V"));
}

TEST(IgcReader, PressureAltitudeIsMovedToTheGnssAltitudeAtTheFirstValidFix) {
  const std::string igc = "HFDTE170219\n" + b_record(0, 'V', 90, 0) + b_record(1, 'A', 100, 130) +
                          b_record(2, 'A', 110, 145) + b_record(3, 'A', 120, 148);
  const TrackReadResult r = read_track_text(igc, TrackFormat::Igc, "p.igc", {AltitudeChoice::Pressure});
  ASSERT_EQ(errors_of(r), "");
  ASSERT_EQ(r.fixes.size(), 3u);
  EXPECT_EQ(r.fixes[0].altitude_msl_m, 130);  // 100 + 30
  EXPECT_EQ(r.fixes[1].altitude_msl_m, 140);  // the pressure altitude's climb, not the GNSS's
  EXPECT_EQ(r.fixes[2].altitude_msl_m, 150);
  EXPECT_EQ(r.altitude_source, "pressure altitude, moved by 30 m to the GNSS altitude at line 3");
  EXPECT_EQ(read_track_text(igc, TrackFormat::Igc, "p.igc", {AltitudeChoice::Gnss}).fixes[1].altitude_msl_m, 145);
}

TEST(IgcReader, AskingForTheGnssAltitudeOfARecorderThatWroteNoneIsAnError) {
  const std::string igc = "HFDTE170219\n" + b_record(0, 'A', 100, 0) + b_record(1, 'A', 110, 0);
  EXPECT_THAT(errors_of(read_track_text(igc, TrackFormat::Igc, "g.igc", {AltitudeChoice::Gnss})),
              HasSubstr("g.igc:2:31: error: --altitude gnss: the recorder wrote no GNSS altitude"));
  const TrackReadResult automatic = read_track_text(igc, TrackFormat::Igc, "g.igc");
  ASSERT_EQ(errors_of(automatic), "");
  EXPECT_EQ(automatic.fixes[1].altitude_msl_m, 110);
}

TEST(IgcReader, NamesTheGliderAndThePilotFromTheHeader) {
  const std::string igc =
      "HFDTE170219\nHFPLTPILOTINCHARGE: Ann Smith \nHFGTYGLIDERTYPE:ASK 21\nHFGIDGLIDERID:D-1234\n" +
      b_record(0, 'A', 1, 1) + b_record(1, 'A', 1, 1);
  EXPECT_EQ(read_track_text(igc, TrackFormat::Igc, "h.igc").aircraft, "ASK 21 D-1234, pilot Ann Smith");
  EXPECT_EQ(
      read_track_text("HFDTE170219\n" + b_record(0, 'A', 1, 1) + b_record(1, 'A', 1, 1), TrackFormat::Igc, "h.igc")
          .aircraft,
      "");
}

TEST(KmlReader, PairsTheWhensAndCoordsOfAGxTrack) {
  const std::string kml = R"(<kml xmlns="http://www.opengis.net/kml/2.2" xmlns:gx="http://www.google.com/kml/ext/2.2">
<Document><Placemark><gx:Track>
<when>2019-02-17T00:00:00Z</when><when>2019-02-17T00:00:01Z</when>
<gx:coord>8.25 47.5 400</gx:coord>
<gx:coord>8.26 47.5 401</gx:coord>
</gx:Track></Placemark>
<Placemark><TimeStamp><when>2019-02-17T00:00:00Z</when></TimeStamp><Point><coordinates>1,2,3</coordinates></Point></Placemark>
</Document></kml>)";
  const TrackReadResult r = read_track_text(kml, TrackFormat::Kml, "t.kml");
  ASSERT_EQ(errors_of(r), "");
  ASSERT_EQ(r.fixes.size(), 2u);  // the track, not the placemark
  EXPECT_DOUBLE_EQ(r.fixes[1].lon_deg, 8.26);
  EXPECT_DOUBLE_EQ(r.fixes[1].altitude_msl_m, 401);
  EXPECT_EQ(r.fixes[1].line, 5);
}

TEST(KmlReader, ReadsTimedPlacemarksWhenThereIsNoTrack) {
  const std::string kml = R"(<kml><Document>
<Placemark><TimeStamp><when>2019-02-17T00:00:00Z</when></TimeStamp><Point><coordinates>8.25,47.5,400</coordinates></Point></Placemark>
<Placemark><name>untimed</name><Point><coordinates>0,0,0</coordinates></Point></Placemark>
<Placemark><TimeStamp><when>2019-02-17T00:00:09Z</when></TimeStamp><Point><coordinates>8.25,47.51,420</coordinates></Point></Placemark>
</Document></kml>)";
  const TrackReadResult r = read_track_text(kml, TrackFormat::Kml, "p.kml");
  ASSERT_EQ(errors_of(r), "");
  ASSERT_EQ(r.fixes.size(), 2u);
  EXPECT_EQ(r.fixes[1].time_unix_ms, k2019_02_17 + 9000);
}

TEST(KmlReader, RefusesWhensWithoutAsManyCoords) {
  const std::string kml = "<kml><Track>\n<when>2019-02-17T00:00:00Z</when>\n</Track></kml>";
  EXPECT_THAT(errors_of(read_track_text(kml, TrackFormat::Kml, "u.kml")),
              HasSubstr("u.kml:1:6: error: gx:Track has 1 <when> and 0"));
}

TEST(AcmiReader, AddsTheReferenceAndKeepsTheFieldsLeftEmpty) {
  const std::string acmi =
      "\xEF\xBB\xBF"
      "FileType=text/acmi/tacview\nFileVersion=2.2\n"
      "0,ReferenceTime=2019-02-17T00:00:00Z\n0,ReferenceLongitude=8\n0,ReferenceLatitude=47\n"
      "#0\n1,T=0.25|0.5|400|0|0|90,Name=Plane\\, small\n"
      "2,T=5|5|5\n"
      "#1.5\n1,T=|0.501||||91\n"
      "// a comment\n#3\n1,T=0.26||\n";
  const TrackReadResult r = read_track_text(acmi, TrackFormat::Acmi, "a.acmi");
  ASSERT_EQ(errors_of(r), "");
  ASSERT_EQ(r.fixes.size(), 3u);  // object 2 is not the aircraft
  EXPECT_DOUBLE_EQ(r.fixes[0].lon_deg, 8.25);
  EXPECT_DOUBLE_EQ(r.fixes[1].lat_deg, 47.501);
  EXPECT_DOUBLE_EQ(r.fixes[1].lon_deg, 8.25);  // unchanged
  EXPECT_EQ(r.fixes[1].time_unix_ms, k2019_02_17 + 1500);
  EXPECT_DOUBLE_EQ(r.fixes[2].altitude_msl_m, 400);
  EXPECT_EQ(r.fixes[2].line, 13);
}

TEST(AcmiReader, RefusesTextThatIsNotAcmiAndLocatesBadNumbers) {
  EXPECT_THAT(errors_of(read_track_text("hello\n", TrackFormat::Acmi, "n.acmi")),
              HasSubstr("n.acmi:1:1: error: not a Tacview ACMI"));
  const std::string acmi =
      "FileType=text/acmi/tacview\nFileVersion=2.2\n0,ReferenceTime=2019-02-17T00:00:00Z\n#x\n1,T=a|1|1\n";
  const std::string e = errors_of(read_track_text(acmi, TrackFormat::Acmi, "b.acmi"));
  EXPECT_THAT(e, HasSubstr("b.acmi:4:2: error: a frame's time must be a number"));
  EXPECT_THAT(e, HasSubstr("b.acmi:5:5: error: T longitude must be a number"));
}

TEST(TrackCsvReader, ReadsIsoTimesAndFlightSeconds) {
  const std::string csv =
      "Time,Latitude,Longitude,Altitude,speed\n2019-02-17T00:00:00Z,47.5,8.25,400,1\n1550361601,47.5,8.26,401,2\n";
  const TrackReadResult r = read_track_text(csv, TrackFormat::Csv, "t.csv");
  ASSERT_EQ(errors_of(r), "");
  ASSERT_EQ(r.fixes.size(), 2u);
  EXPECT_EQ(r.fixes[1].time_unix_ms, k2019_02_17 + 1000);
  const TrackReadResult t =
      read_track_text("t_s,latitude_deg,longitude_deg,altitude_msl_m\n0,1,2,3\n1.5,1,2,3\n", TrackFormat::Csv, "f.csv");
  ASSERT_EQ(errors_of(t), "");
  EXPECT_EQ(t.fixes[1].time_unix_ms, kDefaultStartTimeUnixMs + 1500);
}

TEST(TrackCsvReader, ReportsMissingColumnsAndBadCells) {
  EXPECT_THAT(errors_of(read_track_text("time,lat,lon\n0,1,2\n", TrackFormat::Csv, "m.csv")),
              HasSubstr("m.csv:1: error: the header has no altitude column"));
  const std::string e = errors_of(read_track_text("time,lat,lon,alt\n0,91,2,3\n1,1,2,x\n", TrackFormat::Csv, "b.csv"));
  EXPECT_THAT(e, HasSubstr("b.csv:2:3: error: latitude must be between -90 and 90, got 91"));
  EXPECT_THAT(e, HasSubstr("b.csv:3:7: error: altitude must be a number, got \"x\""));
}

Fix fix_at(double t_s, double lat, int line) { return Fix{std::int64_t(t_s * 1000), lat, 8.0, 500.0, line}; }

TEST(CleanTrack, DropsDuplicatesTimeGoingBackwardsAndSpikes) {
  const double m = 1.0 / 111000;  // about a metre of latitude
  const CleanTrack c =
      clean_track({fix_at(0, 47, 1), fix_at(1, 47 + 50 * m, 2), fix_at(1, 47 + 50 * m, 3), fix_at(0.5, 47, 4),
                   fix_at(2, 47 + 5000 * m, 5), fix_at(3, 47 + 150 * m, 6), fix_at(4, 47 + 200 * m, 7)});
  EXPECT_EQ(c.dropped.duplicates, 1);
  EXPECT_EQ(c.dropped.time_backwards, 1);
  EXPECT_EQ(c.dropped.impossible_jumps, 1);
  ASSERT_EQ(c.fixes.size(), 4u);
  EXPECT_EQ(c.fixes[2].line, 6);
}

}  // namespace
}  // namespace gyropanel::interop
