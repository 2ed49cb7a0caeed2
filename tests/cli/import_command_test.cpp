// gyropanel import: round trips through every export format, the real tracks, the report, and
// bad input (exit 1, FILE:LINE: error, nothing written, an old table left as it was).

#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/run_process.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

struct Deviation {
  double max_h = 1e9, max_v = 1e9;
  int maneuvers = -1;
};

// "N maneuvers written" and "horizontal max H m ... vertical max V m" from the report.
Deviation deviation_of(const std::string& out) {
  // (Plain string search: GCC 12 warns inside <regex> at the tests' -O1.)
  Deviation d;
  const auto number_after = [&](const std::string& key) -> std::optional<double> {
    const std::size_t at = out.find(key);
    if (at == std::string::npos) return std::nullopt;
    return std::stod(out.substr(at + key.size()));
  };
  const auto number_before = [&](const std::string& key) -> std::optional<int> {
    const std::size_t at = out.find(key);
    if (at == std::string::npos) return std::nullopt;
    std::size_t from = at;
    while (from > 0 && std::isdigit(static_cast<unsigned char>(out[from - 1]))) --from;
    if (from == at) return std::nullopt;
    return std::stoi(out.substr(from, at - from));
  };
  if (const auto n = number_before(" maneuvers written")) d.maneuvers = *n;
  if (const auto h = number_after("horizontal max ")) d.max_h = *h;
  if (const auto v = number_after("vertical max ")) d.max_v = *v;
  return d;
}

class ImportRoundTrip : public ::testing::TestWithParam<std::string> {};

// Each shipped flight, exported to the format and imported back, passes within the tolerance
// of every fix, and the table it writes is a valid table.
TEST_P(ImportRoundTrip, EveryFlightComesBackWithinTolerance) {
  const std::string format = GetParam();
  TempDir dir("import-round-trip");
  for (const char* flight : {"flight1", "flight2", "flight3", "standard-rate-360", "climb-3000m"}) {
    SCOPED_TRACE(std::string(flight) + "." + format);
    // (The table is not written over the track: a CSV track and its table are two files.)
    const std::string track = dir / (std::string(flight) + "." + format),
                      table = dir / (std::string(flight) + "-table.csv");
    const ProcessResult e = run_gyropanel("export " + quoted(flight_path(std::string(flight) + ".csv")) + " --format " +
                                          format + " --out " + quoted(track));
    ASSERT_EQ(e.exit_status, 0) << e.err;
    const ProcessResult i = run_gyropanel("import " + quoted(track) + " --out " + quoted(table));
    ASSERT_EQ(i.exit_status, 0) << i.err;
    EXPECT_EQ(i.err, "");
    const Deviation d = deviation_of(i.out);
    EXPECT_LE(d.max_h, 25.0) << i.out;
    EXPECT_LE(d.max_v, 12.0) << i.out;
    EXPECT_GT(d.maneuvers, 0);
    EXPECT_LT(d.maneuvers, 30) << i.out;  // the tables have 5 to 10 maneuvers
    const ProcessResult c = run_gyropanel("check " + quoted(table));
    EXPECT_EQ(c.exit_status, 0) << c.err;
    EXPECT_THAT(read_bytes(table), HasSubstr("#! track = " + fs::path(track).filename().string() + "\n"));
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, ImportRoundTrip, ::testing::Values("gpx", "igc", "kml", "acmi", "csv"));

// --wind auto (the default) finds the glider's wind from its circling and uses it; a given
// wind is used; a bad --wind is a usage error that writes nothing.
TEST(CliImport, TheGlidersWindIsFoundFromItsCirclesAndBadWindsAreUsageErrors) {
  TempDir dir("import-glider-wind");
  const std::string table = dir / "glider.csv";
  const std::string track = quoted(source_path("tests/data/tracks/igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc"));
  const ProcessResult r = run_gyropanel("import " + track + " --out " + quoted(table));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(table + ": wind 202° at 12.2 kt, from 73 circles\n"));
  EXPECT_THAT(read_bytes(table), HasSubstr("\n#! wind = 202@12.2\n"));
  const ProcessResult given = run_gyropanel("import " + track + " --out " + quoted(table) + " --wind 250@10");
  ASSERT_EQ(given.exit_status, 0) << given.err;
  EXPECT_THAT(given.out, HasSubstr(table + ": wind 250° at 10 kt, as given\n"));
  EXPECT_THAT(read_bytes(table), HasSubstr("\n#! wind = 250@10\n"));
  const std::string kept = read_bytes(table);
  for (const char* bad : {"400@10", "250", "250@10@3000", "calm"}) {
    const ProcessResult b = run_gyropanel("import " + track + " --out " + quoted(table) + " --wind " + bad);
    EXPECT_EQ(b.exit_status, 2) << bad;
    EXPECT_THAT(b.err, HasSubstr("gyropanel import: --wind: expected auto, none or FROM_DEG@KT: ")) << b.err;
    EXPECT_EQ(b.out, "");
    EXPECT_EQ(read_bytes(table), kept);
  }
}

TEST(CliImport, TheRealGliderTrackSaysWhatWasDone) {
  TempDir dir("import-glider");
  const std::string table = dir / "glider.csv";
  const ProcessResult r = run_gyropanel(
      "import " + quoted(source_path("tests/data/tracks/igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc")) +
      " --out " + quoted(table) + " --wind none");  // the fit in calm air; the wind's below
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.out, Not(HasSubstr(": wind ")));
  EXPECT_THAT(r.out, Not(HasSubstr(": no wind")));
  EXPECT_THAT(r.out, HasSubstr("2470 fixes read (igc, GNSS altitude), none dropped"));
  EXPECT_THAT(r.out, HasSubstr("of flight from 2019-02-17T17:32:57Z"));
  EXPECT_THAT(r.out, HasSubstr("RMS"));
  const Deviation d = deviation_of(r.out);
  EXPECT_LE(d.max_h, 25.0);
  EXPECT_LE(d.max_v, 12.0);
  const std::string text = read_bytes(table);
  EXPECT_THAT(text, HasSubstr("#! start_time_utc = 2019-02-17T17:32:57Z\n"));
  EXPECT_THAT(text, HasSubstr("#! origin_lat_deg = 28.40943"));
  EXPECT_THAT(text, HasSubstr("#! track = "));
  EXPECT_THAT(text, HasSubstr("turn"));
  EXPECT_FALSE(fs::exists(table + ".tmp"));
}

TEST(CliImport, SaysWhatWasDropped) {
  TempDir dir("import-dropped");
  const std::string gpx = dir / "d.gpx";
  std::string points;
  const int seconds[] = {0, 1, 1, 3, 2, 4, 5, 6};
  for (int i = 0; i < 8; ++i) {
    const double lat = i == 5 ? 48.0 : 47.0 + seconds[i] * 0.0003;  // fix 5 is 100 km off
    points += "<trkpt lat=\"" + std::to_string(lat) + "\" lon=\"8\"><ele>500</ele><time>2020-01-01T00:00:0" +
              std::to_string(seconds[i]) + "Z</time></trkpt>\n";
  }
  write_bytes(gpx, "<gpx><trk><trkseg>\n" + points + "</trkseg></trk></gpx>\n");
  const ProcessResult r = run_gyropanel("import " + quoted(gpx) + " --out " + quoted(dir / "d.csv"));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("8 fixes read (gpx, GPX <ele>), 3 dropped (1 duplicates, 1 with the time going "
                               "backwards, 1 impossible jumps)"));
}

TEST(CliImport, AnIgcTrackFliesTheGliderUnlessTold) {
  TempDir dir("import-aircraft");
  const std::string igc = quoted(source_path("tests/data/tracks/igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc"));
  const std::string gpx = quoted(source_path("tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx"));
  const auto imported = [&](const std::string& track, const std::string& name, const std::string& options) {
    const std::string table = dir / name;
    const ProcessResult r = run_gyropanel("import " + track + " --out " + quoted(table) + options);
    EXPECT_EQ(r.exit_status, 0) << r.err;
    return read_bytes(table);
  };
  const std::string glider = imported(igc, "glider.csv", "");
  EXPECT_THAT(glider, HasSubstr("\n#! aircraft = glider\n"));
  EXPECT_THAT(imported(gpx, "cessna.csv", ""), Not(HasSubstr("#! aircraft")));
  EXPECT_THAT(imported(igc, "trainer.csv", " --aircraft trainer"), Not(HasSubstr("#! aircraft")));
  EXPECT_THAT(imported(gpx, "fast.csv", " --aircraft fast-trainer"), HasSubstr("\n#! aircraft = fast-trainer\n"));
  // The imported glider flies without an engine.
  const ProcessResult sim = run_gyropanel("simulate " + quoted(dir / "glider.csv"));
  EXPECT_THAT(sim.out, HasSubstr("engine           none"));
  EXPECT_EQ(run_gyropanel("import " + igc + " --out " + quoted(dir / "x.csv") + " --aircraft gldier").exit_status, 2);
}

TEST(CliImport, FormatFromTheOptionAndTolerance) {
  TempDir dir("import-format");
  const std::string track = dir / "track.txt";
  ASSERT_EQ(run_gyropanel("export " + quoted(flight_path("flight1.csv")) + " --format kml --out " + quoted(track))
                .exit_status,
            0);
  // A KML track named .txt is read as KML by its content.
  const ProcessResult by_content = run_gyropanel("import " + quoted(track) + " --out " + quoted(dir / "c.csv"));
  EXPECT_EQ(by_content.exit_status, 0) << by_content.err;
  EXPECT_THAT(by_content.out, HasSubstr("fixes read (kml, "));
  // Neither content nor name says what it is.
  write_bytes(dir / "notes.txt", "a pilot's notes\n");
  const ProcessResult no_format =
      run_gyropanel("import " + quoted(dir / "notes.txt") + " --out " + quoted(dir / "t.csv"));
  EXPECT_EQ(no_format.exit_status, 2);
  EXPECT_THAT(no_format.err, HasSubstr("give --format gpx|igc|kml|acmi|csv"));
  const ProcessResult loose =
      run_gyropanel("import " + quoted(track) + " --format kml --tolerance 100,50 --out " + quoted(dir / "t.csv"));
  ASSERT_EQ(loose.exit_status, 0) << loose.err;
  EXPECT_THAT(loose.out, HasSubstr("tolerance 100 m and 50 m"));
  EXPECT_LE(deviation_of(loose.out).max_h, 100.0);
  const ProcessResult bad =
      run_gyropanel("import " + quoted(track) + " --format kml --tolerance 5,x --out " + quoted(dir / "t.csv"));
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_THAT(bad.err, HasSubstr("--tolerance must be H or H,V"));
}

// --out never writes over a track: the one being imported, or another; a usage error that
// names the file, and nothing written.
TEST(CliImport, RefusesToWriteTheTableOverATrack) {
  TempDir dir("import-over-track");
  const std::string gpx = dir / "flight.gpx", igc = dir / "other.IGC";
  ASSERT_EQ(
      run_gyropanel("export " + quoted(flight_path("flight1.csv")) + " --format gpx --out " + quoted(gpx)).exit_status,
      0);
  ASSERT_EQ(
      run_gyropanel("export " + quoted(flight_path("flight2.csv")) + " --format igc --out " + quoted(igc)).exit_status,
      0);
  for (const std::string& out : {gpx, igc}) {
    SCOPED_TRACE(out);
    const std::string before = read_bytes(out);
    const ProcessResult r = run_gyropanel("import " + quoted(gpx) + " --out " + quoted(out));
    EXPECT_EQ(r.exit_status, 2);
    EXPECT_THAT(r.err, HasSubstr("--out " + out + " is "));
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(read_bytes(out), before);
    EXPECT_FALSE(fs::exists(out + ".tmp"));
  }
  // The same file by another name is still the track.
  const ProcessResult same = run_gyropanel("import " + quoted(gpx) + " --out " + quoted(dir / "./flight.gpx"));
  EXPECT_THAT(same.err, HasSubstr("is the track being imported"));
  // An old table is replaced, as before.
  write_bytes(dir / "table.csv", "the old table\n");
  EXPECT_EQ(run_gyropanel("import " + quoted(gpx) + " --out " + quoted(dir / "table.csv")).exit_status, 0);
  EXPECT_THAT(read_bytes(dir / "table.csv"), HasSubstr("#! track = flight.gpx"));
}

TEST(CliImport, TheReportSaysHowMuchTheTableTurnsAgainstTheTrack) {
  TempDir dir("import-turns");
  const ProcessResult r = run_gyropanel(
      "import " + quoted(source_path("tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx")) +
      " --out " + quoted(dir / "cessna.csv"));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  // The track's own turning, from legs of 150 m or more: 433 degrees.
  EXPECT_THAT(r.out, HasSubstr(" deg; the track turns 433 deg\n"));
  EXPECT_THAT(r.out, HasSubstr("442 fixes read (gpx, GPX <ele>), none dropped"));
}

struct BadTrack {
  const char* name;
  std::string text;
  const char* located;  // FILE:LINE: error: ... after the file name
};

TEST(CliImport, BadInputIsExitOneAtItsLineAndWritesNothing) {
  const std::string point = "<trkpt lat=\"47\" lon=\"8\"><ele>1</ele><time>2020-01-01T00:00:00Z</time></trkpt>\n";
  const std::vector<BadTrack> cases = {
      {"truncated.gpx", "<gpx><trk><trkseg>\n" + point + "<trkpt lat=\"47\" lo", ":3:"},
      {"none.gpx", "<gpx>\n</gpx>\n", ":2: error: no fixes"},
      {"one.gpx", "<gpx><trk><trkseg>\n" + point + "</trkseg></trk></gpx>\n", ":2: error: only one fix"},
      {"word.csv", "time,lat,lon,alt\n0,47,8,100\n1,47,8,high\n", ":3:8: error: altitude must be a number"},
      {"north.csv", "time,lat,lon,alt\n0,47,8,100\n1,95,8,100\n", ":3:3: error: latitude must be between -90 and 90"},
      {"binary.igc", std::string("HFDTE010120\nB\0\0\0\x01\x02", 18), ":2:2: error: file is binary"},
  };
  TempDir dir("import-bad");
  const std::string table = dir / "table.csv";
  write_bytes(table, "the old table\n");
  for (const BadTrack& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string track = dir / c.name;
    write_bytes(track, c.text);
    const ProcessResult r = run_gyropanel("import " + quoted(track) + " --out " + quoted(table));
    EXPECT_EQ(r.exit_status, 1);
    EXPECT_THAT(r.err, HasSubstr(track + std::string(c.located))) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(read_bytes(table), "the old table\n");
    EXPECT_FALSE(fs::exists(table + ".tmp"));
    const ProcessResult fresh = run_gyropanel("import " + quoted(track) + " --out " + quoted(dir / "new.csv"));
    EXPECT_EQ(fresh.exit_status, 1);
    EXPECT_FALSE(fs::exists(dir / "new.csv"));
  }
}

TEST(CliImport, AnUnwritableOutputIsExitOne) {
  TempDir dir("import-unwritable");
  const std::string track = dir / "t.gpx";
  ASSERT_EQ(run_gyropanel("export " + quoted(flight_path("flight1.csv")) + " --format gpx --out " + quoted(track))
                .exit_status,
            0);
  const ProcessResult r = run_gyropanel("import " + quoted(track) + " --out " + quoted(dir / "no/such/dir/t.csv"));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_THAT(r.err, HasSubstr("error: cannot write the table"));
}

// A track of 100 000 fixes imports whole. Its speed (the "under 2 s") is measured in
// bench/track_import_bench.cpp and docs/interop.md, not timed here. The sanitizer build does not
// have it: it takes minutes there.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
TEST(CliImport, AHundredThousandFixTrackImportsWhole) {
  TempDir dir("import-100k");
  const std::string track = dir / "big.gpx";
  ASSERT_EQ(run_gyropanel("export " + quoted(flight_path("flight1.csv")) + " --format gpx --every 0.027 --out " +
                          quoted(track))
                .exit_status,
            0);
  const ProcessResult r = run_gyropanel("import " + quoted(track) + " --out " + quoted(dir / "big.csv"));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("102557 fixes read"));
  EXPECT_THAT(r.err, Not(HasSubstr("beyond the tolerance")));
}
#endif

TEST(CliImport, IsListedInTheHelp) {
  const ProcessResult r = run_gyropanel("--help");
  EXPECT_THAT(r.out, HasSubstr("import"));
  const ProcessResult h = run_gyropanel("import --help");
  EXPECT_EQ(h.exit_status, 0);
  EXPECT_THAT(h.out, HasSubstr("--tolerance"));
}

}  // namespace
}  // namespace gyropanel::test
