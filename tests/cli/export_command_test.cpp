// `gyropanel export` end to end: every format read back by an independent reader (gpsbabel for
// GPX, KML and IGC, a reader from the format's rules for ACMI), positions against the flight's
// closed form placed on the ellipsoid by Vincenty's direct solution; the CSV against `trace`;
// the exit statuses and messages, and that a failed export leaves nothing behind.
#include <cmath>
#include <filesystem>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyropanel/model/flight_settings.hpp"
#include "support/acmi_reader.hpp"
#include "support/geodesy_oracle.hpp"
#include "support/gpsbabel.hpp"
#include "support/run_process.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kLat0 = -33.9461, kLon0 = 151.1772, kField_m = 6.0;
constexpr std::int64_t kStartMs = 1777679880000;  // 2026-05-01T23:58:00Z: the flight crosses midnight

// 60 s straight at 50 m/s on 030 climbing at 5 m/s, then a 90 s turn to 120 at 1 deg/s while
// the climb eases linearly to level.
constexpr const char* kTable =
    "#! origin_lat_deg = -33.9461\n"
    "#! origin_lon_deg = 151.1772\n"
    "#! field_elevation_m = 6\n"
    "#! start_time_utc = 2026-05-01T23:58:00Z\n"
    "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n"
    "0,180,18,30,0,\n"
    "1,180,18,30,1,straight & climbing\n"
    "2,180,0,120,1.5,\"turn <right>, level off\"\n";

struct Closed {
  double x_m, y_m, z_m;
};
Closed closed_form(double t_s) {
  const double v = 50.0, d2r = M_PI / 180;
  if (t_s <= 60) return {v * t_s * std::cos(30 * d2r), v * t_s * std::sin(30 * d2r), 5 * t_s};
  const double u = t_s - 60, w = 1.0 * d2r, h1 = 30 * d2r, h = h1 + w * u;
  const Closed p1 = closed_form(60);
  return {p1.x_m + v / w * (std::sin(h) - std::sin(h1)), p1.y_m - v / w * (std::cos(h) - std::cos(h1)),
          p1.z_m + 5 * u - 5.0 / 90 * u * u / 2};
}

double flight_time_of(const std::string& utc) {
  const std::optional<std::int64_t> ms = parse_utc_iso(utc);
  EXPECT_TRUE(ms) << utc;
  return ms ? double(*ms - kStartMs) / 1000.0 : NAN;
}

class ExportCommand : public ::testing::Test {
 protected:
  TempDir dir{"export-cli"};
  std::string table = dir / "climb & turn.csv";
  void SetUp() override { write_bytes(table, kTable); }

  ProcessResult export_to(const std::string& format, const std::string& out, const std::string& more = "") {
    return run_gyropanel("export " + test::quoted(table) + " --format " + format + " --out " + test::quoted(out) +
                         " --integrator exact " + more);
  }
};

// Each point at its time against the closed form; returns how many were checked.
std::size_t expect_points_on_the_closed_form(const std::vector<BabelPoint>& points, double tolerance_m,
                                             double height_tolerance_m) {
  std::size_t checked = 0;
  for (const BabelPoint& p : points) {
    if (p.time.empty()) continue;
    const double t_s = flight_time_of(p.time);
    const Closed c = closed_form(t_s);
    EXPECT_LT(nearby_distance_m(expected_position(kLat0, kLon0, c.x_m, c.y_m), {p.lat_deg, p.lon_deg}), tolerance_m)
        << p.track << " at t = " << t_s;
    EXPECT_NEAR(p.ele_m.value_or(NAN), kField_m + c.z_m, height_tolerance_m) << p.track << " at t = " << t_s;
    ++checked;
  }
  return checked;
}

TEST_F(ExportCommand, GpxReadBackByGpsbabelIsTheClosedFormOnTheEllipsoid) {
  if (!have_gpsbabel()) GTEST_SKIP() << "gpsbabel is not installed";
  const ProcessResult r = export_to("gpx", dir / "f.gpx", "--every 0.5");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::optional<BabelRead> read = read_with_gpsbabel("gpx", dir / "f.gpx");
  ASSERT_TRUE(read);
  ASSERT_EQ(read->track_points.size(), 301u);  // 0 .. 150 s every 0.5 s
  EXPECT_EQ(expect_points_on_the_closed_form(read->track_points, 0.5, 0.01), 301u);
  EXPECT_EQ(read->track_points[1].time, "2026-05-01T23:58:00.500Z");
  EXPECT_EQ(read->track_points[300].time, "2026-05-02T00:00:30Z");
  ASSERT_EQ(read->waypoints.size(), 2u);
  EXPECT_EQ(flight_time_of(read->waypoints[1].time), 60.0);
  EXPECT_THAT(read_bytes(dir / "f.gpx"), HasSubstr("<desc>turn &lt;right&gt;, level off</desc>"));
  EXPECT_THAT(read_bytes(dir / "f.gpx"), HasSubstr("<name>climb &amp; turn.csv</name>"));
}

TEST_F(ExportCommand, KmlReadBackByGpsbabelIsTheClosedFormOnTheEllipsoid) {
  if (!have_gpsbabel()) GTEST_SKIP() << "gpsbabel is not installed";
  const ProcessResult r = export_to("kml", dir / "f.kml", "--every 2");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::optional<BabelRead> read = read_with_gpsbabel("kml", dir / "f.kml");
  ASSERT_TRUE(read);
  EXPECT_EQ(expect_points_on_the_closed_form(read->track_points, 0.5, 0.01), 76u);  // the gx:Track's timed points
  ASSERT_EQ(read->waypoints.size(), 2u);
  EXPECT_EQ(read->waypoints[0].name, "Maneuver 1");
}

TEST_F(ExportCommand, IgcReadBackByGpsbabelHasAFixEverySecondAndRollsOverAtMidnight) {
  if (!have_gpsbabel()) GTEST_SKIP() << "gpsbabel is not installed";
  const ProcessResult r = export_to("igc", dir / "f.igc", "--every 10");  // B records stay once a second
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::optional<BabelRead> read = read_with_gpsbabel("igc", dir / "f.igc");
  ASSERT_TRUE(read);
  std::vector<BabelPoint> gnss;
  for (const BabelPoint& p : read->track_points)
    if (p.track == "GNSSALTTRK") gnss.push_back(p);
  ASSERT_EQ(gnss.size(), 151u);
  // The format's precision: thousandths of a minute (1.85 m north, 1.5 m east here) and metres.
  EXPECT_EQ(expect_points_on_the_closed_form(gnss, 1.3, 0.5 + 1e-6), 151u);
  EXPECT_EQ(gnss[119].time, "2026-05-01T23:59:59Z");
  EXPECT_EQ(gnss[120].time, "2026-05-02T00:00:00Z");
  EXPECT_THAT(read_bytes(dir / "f.igc"), HasSubstr("HFDTEDATE:010526,01\r\n"));
  EXPECT_THAT(read_bytes(dir / "f.igc"), HasSubstr("HFGTYGLIDERTYPE:Light aircraft (default)\r\n"));
}

TEST_F(ExportCommand, AcmiReadBackHasThePositionsAttitudeAndBookmarks) {
  const ProcessResult r = export_to("acmi", dir / "f.acmi", "--every 1");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const AcmiFile acmi = read_acmi(read_bytes(dir / "f.acmi"));
  ASSERT_EQ(acmi.error, "");
  EXPECT_EQ(acmi.globals.at("ReferenceTime"), "2026-05-01T23:58:00Z");
  ASSERT_EQ(acmi.objects.size(), 1u);
  const auto& states = acmi.objects.begin()->second;
  ASSERT_EQ(states.size(), 151u);
  EXPECT_EQ(states[0].properties.at("Type"), "Air+FixedWing");
  for (const AcmiState& s : states) {
    const Closed c = closed_form(s.t_s);
    EXPECT_LT(nearby_distance_m(expected_position(kLat0, kLon0, c.x_m, c.y_m), {s.lat_deg, s.lon_deg}), 0.5) << s.t_s;
    EXPECT_NEAR(s.alt_m, kField_m + c.z_m, 0.01) << s.t_s;
    const double heading = s.t_s <= 60 ? 30 : 30 + (s.t_s - 60);
    EXPECT_NEAR(s.yaw_deg, heading, 1e-3) << s.t_s;
  }
  // In the right turn the aircraft banks right: positive roll in ACMI. Climbing: nose up.
  EXPECT_GT(states[100].roll_deg, 5);
  EXPECT_NEAR(states[100].roll_deg, std::atan(50 * (M_PI / 180) / 9.80665) * 180 / M_PI, 0.5);
  EXPECT_GT(states[30].pitch_deg, 3);
  ASSERT_EQ(acmi.events.size(), 2u);
  EXPECT_EQ(acmi.events[0].text, "Maneuver 1: straight & climbing");
  EXPECT_EQ(acmi.events[1].t_s, 60.0);
  EXPECT_EQ(acmi.events[1].text, "Maneuver 2: turn <right>, level off");
}

TEST_F(ExportCommand, CsvIsTheTraceWithLatitudeLongitudeAndAltitude) {
  const ProcessResult r = export_to("csv", dir / "f.csv", "--every 7 --qnh 1002");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const ProcessResult trace =
      run_gyropanel("trace " + test::quoted(table) + " --integrator exact --every 7 --qnh 1002");
  ASSERT_EQ(trace.exit_status, 0) << trace.err;
  const std::vector<std::string> csv = lines_of(read_bytes(dir / "f.csv")), rows = lines_of(trace.out);
  ASSERT_EQ(csv.size(), rows.size());
  EXPECT_EQ(csv[0], rows[0] + ",latitude_deg,longitude_deg,altitude_msl_m");
  for (std::size_t i = 1; i < csv.size(); ++i) {
    ASSERT_EQ(csv[i].substr(0, rows[i].size() + 1), rows[i] + ",");
    double lat = 0, lon = 0, alt = 0;
    ASSERT_EQ(std::sscanf(csv[i].c_str() + rows[i].size() + 1, "%lf,%lf,%lf", &lat, &lon, &alt), 3) << csv[i];
    const double t_s = std::stod(rows[i]);
    const Closed c = closed_form(t_s);
    EXPECT_LT(nearby_distance_m(expected_position(kLat0, kLon0, c.x_m, c.y_m), {lat, lon}), 0.5) << t_s;
    EXPECT_NEAR(alt, kField_m + c.z_m, 0.01) << t_s;
  }
}

TEST_F(ExportCommand, OptionsGoOverTheTablesSettings) {
  if (!have_gpsbabel()) GTEST_SKIP() << "gpsbabel is not installed";
  const ProcessResult r =
      export_to("gpx", dir / "f.gpx", "--every 30 --origin 47.26,11.35,581 --start 2027-01-02T03:04:05Z");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::optional<BabelRead> read = read_with_gpsbabel("gpx", dir / "f.gpx");
  ASSERT_TRUE(read);
  ASSERT_EQ(read->track_points.size(), 6u);
  EXPECT_EQ(read->track_points[0].time, "2027-01-02T03:04:05Z");
  EXPECT_EQ(read->track_points[0].lat_deg, 47.26);
  EXPECT_EQ(read->track_points[0].ele_m.value_or(NAN), 581.0);
  const Closed c = closed_form(150);
  EXPECT_LT(nearby_distance_m(expected_position(47.26, 11.35, c.x_m, c.y_m),
                              {read->track_points[5].lat_deg, read->track_points[5].lon_deg}),
            0.5);
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST_F(ExportCommand, UsageErrorsExitTwoAndWriteNothing) {
  const std::string out = dir / "f.out";
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--format shp", "--format"},
           {"--format gpx --start 2026-05-01", "--start '2026-05-01' is not a UTC time"},
           {"--format gpx --start 2026-13-01T00:00:00Z", "--start"},
           {"--format gpx --every 0.0005", "--every 0.0005 is not a whole number of milliseconds"},
           {"--format gpx --origin 91,0,0", "gyropanel export:"},
       }) {
    const ProcessResult r = run_gyropanel("export " + test::quoted(table) + " " + args + " --out " + test::quoted(out));
    EXPECT_EQ(r.exit_status, 2) << args;
    EXPECT_THAT(r.err, HasSubstr(message)) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  EXPECT_EQ(run_gyropanel("export " + test::quoted(table) + " --out " + test::quoted(out)).exit_status,
            2);  // no --format
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"climb & turn.csv"});
}

TEST_F(ExportCommand, AFormatThatTheNameContradictsIsAUsageError) {
  for (const auto& [format, name] : std::vector<std::pair<std::string, std::string>>{
           {"kml", "x.gpx"}, {"gpx", "x.KML"}, {"csv", "x.igc"}, {"acmi", "x.csv"}}) {
    const std::string out = dir / name;
    const ProcessResult r = export_to(format, out);
    EXPECT_EQ(r.exit_status, 2) << format << " " << name;
    EXPECT_THAT(r.err, HasSubstr("--format " + format + " does not match --out " + out)) << r.err;
    EXPECT_THAT(r.err, HasSubstr("nothing was written"));
    EXPECT_FALSE(fs::exists(out)) << name;
  }
  // A name that names no format, or the same one, is written as before.
  EXPECT_EQ(export_to("acmi", dir / "x.txt.acmi").exit_status, 0);
  EXPECT_EQ(export_to("gpx", dir / "x.GPX").exit_status, 0);
  EXPECT_EQ(export_to("kml", dir / "x.xml").exit_status, 0);
}

TEST_F(ExportCommand, ABadTableExitsOne) {
  write_bytes(table, "maneuver,v_hor_kmh\n0,1\n");
  const ProcessResult r = export_to("gpx", dir / "f.gpx");
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_THAT(r.err, HasSubstr("error:"));
  EXPECT_FALSE(fs::exists(dir / "f.gpx"));
}

TEST_F(ExportCommand, AnUnwritableOutputExitsOneAndLeavesNothingBehind) {
  const ProcessResult missing_dir = export_to("kml", dir / "no/such/dir/f.kml");
  EXPECT_EQ(missing_dir.exit_status, 1);
  EXPECT_THAT(missing_dir.err, HasSubstr("gyropanel export: cannot write"));
  EXPECT_THAT(missing_dir.err, HasSubstr("nothing was written"));
  // A directory in the way: the temporary file is made, the rename fails, and it is removed.
  fs::create_directory(dir / "taken");
  const ProcessResult is_dir = export_to("kml", dir / "taken");
  EXPECT_EQ(is_dir.exit_status, 1);
  EXPECT_THAT(is_dir.err, HasSubstr("cannot write"));
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"climb & turn.csv", "taken"}));
}

TEST_F(ExportCommand, AFailedWriteLeavesTheOldFileUntouched) {
  const std::string out = dir / "f.gpx";
  write_bytes(out, "the old export\n");
  // A file size limit of 512 bytes makes the write fail part way (EFBIG, with SIGXFSZ ignored).
  const std::string cmd = "sh -c \"trap '' XFSZ; ulimit -f 1; exec '" + exe_path() + "' export '" + table +
                          "' --format gpx --out '" + out + "'\" 2>'" + (dir / "err") + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_THAT(read_bytes(dir / "err"), HasSubstr("an existing file is unchanged"));
  fs::remove(dir / "err");
  EXPECT_EQ(read_bytes(out), "the old export\n");
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"climb & turn.csv", "f.gpx"}));
}

TEST_F(ExportCommand, ReplacesAnExistingFile) {
  const std::string out = dir / "f.acmi";
  write_bytes(out, "old");
  ASSERT_EQ(export_to("acmi", out).exit_status, 0);
  EXPECT_THAT(read_bytes(out), ::testing::StartsWith("FileType=text/acmi/tacview\nFileVersion=2.2\n"));
  EXPECT_EQ(fs::status(out).permissions() & fs::perms::owner_read, fs::perms::owner_read);
}

TEST(ExportHelp, NamesTheFormatsAndTheIgcRule) {
  const ProcessResult r = run_gyropanel("export --help");
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_THAT(r.out, HasSubstr("kml,gpx,igc,acmi,csv"));
  EXPECT_THAT(r.out, HasSubstr("B record once per second"));
  EXPECT_THAT(r.out, HasSubstr("--origin"));
  EXPECT_THAT(r.out, HasSubstr("--instruments"));
}

}  // namespace
}  // namespace gyropanel::test
