// The export writers, read back by independent readers: gpsbabel for GPX, KML and IGC, a
// reader written from the format's rules for ACMI; positions against Vincenty's direct
// solution, heights and times against values computed here.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyropanel/interop/export_flight.hpp"
#include "gyropanel/interop/sample_columns.hpp"
#include "support/acmi_reader.hpp"
#include "support/geodesy_oracle.hpp"
#include "support/gpsbabel.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel::interop {
namespace {

using test::BabelRead;
using test::LatLon;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kLat0 = 47.26, kLon0 = 11.35, kField_m = 581.0;

// A flight that goes 60 km out and back, north-east, with a roll and a pitch that change sign.
ExportFlight test_flight(double every_s, std::int64_t start_ms = 1777627800000 /* 2026-05-01T09:30:00Z */) {
  ExportFlight f;
  f.name = "Tom & Jerry's <\"flight\">";
  f.aircraft_name = "C172, \"Skyhawk\" & co";
  f.settings.environment.origin_lat_deg = kLat0;
  f.settings.environment.origin_lon_deg = kLon0;
  f.settings.environment.field_elevation_m = kField_m;
  f.settings.start_time_unix_ms = start_ms;
  const int n = int(std::lround(600.0 / every_s));
  for (int i = 0; i <= n; ++i) {
    ExportSample s;
    s.t_s = i * every_s;
    s.maneuver = s.t_s < 300 ? 1 : 2;
    const double d_m = 100.0 * (s.t_s < 300 ? s.t_s : 600 - s.t_s) * 2;  // out and back
    s.position_m.x = d_m * std::cos(0.6) - 0.25 * s.t_s;
    s.position_m.y = d_m * std::sin(0.6) + 0.5 * s.t_s;
    s.position_m.z = 1500 * std::sin(M_PI * s.t_s / 600) - 20;  // starts below the field
    s.heading_true_deg = s.t_s < 300 ? -5 - s.t_s : 34.4;
    s.roll_deg = 25 * std::sin(s.t_s / 40);
    s.pitch_deg = 8 * std::cos(s.t_s / 50);
    s.readings.ias_kt = 95 + s.t_s / 100;
    s.readings.tas_kt = 100 + s.t_s / 100;
    s.readings.mach = 0.15;
    s.readings.rpm_ind = 2400;
    s.readings.fuel_flow_kgph = 30;
    s.readings.fuel_ind_kg = 150 - s.t_s / 120;
    f.samples.push_back(s);
  }
  for (int m : {1, 2}) {
    ManeuverStart start;
    start.maneuver = m;
    start.note = m == 1 ? "climb > 500 & turn <left>, \"now\"" : "";
    start.at = f.samples[m == 1 ? 0 : std::size_t(n / 2)];
    f.maneuver_starts.push_back(start);
  }
  return f;
}

LatLon expected(const ExportSample& s) { return test::expected_position(kLat0, kLon0, s.position_m.x, s.position_m.y); }

std::string utc(std::int64_t start_ms, double t_s) { return format_utc_iso(start_ms + std::llround(t_s * 1000)); }

BabelRead read_back(const std::string& format, const std::string& text) {
  if (!test::have_gpsbabel()) return {};
  test::TempDir dir("export-writer");
  const std::string path = dir / ("flight." + format);
  test::write_bytes(path, text);
  const std::optional<BabelRead> read = test::read_with_gpsbabel(format, path);
  EXPECT_TRUE(read) << "gpsbabel could not read the " << format << " file";
  return read.value_or(BabelRead{});
}

std::vector<test::BabelPoint> timed_points(const BabelRead& read, const std::string& track = "") {
  std::vector<test::BabelPoint> out;
  for (const auto& p : read.track_points)
    if (!p.time.empty() && (track.empty() || p.track == track)) out.push_back(p);
  return out;
}

void expect_track_matches(const ExportFlight& f, const std::vector<test::BabelPoint>& points) {
  ASSERT_EQ(points.size(), f.samples.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ExportSample& s = f.samples[i];
    EXPECT_LT(test::nearby_distance_m(expected(s), {points[i].lat_deg, points[i].lon_deg}), 0.01) << "t = " << s.t_s;
    ASSERT_TRUE(points[i].ele_m);
    EXPECT_NEAR(*points[i].ele_m, kField_m + s.position_m.z, 0.0006) << "t = " << s.t_s;
    EXPECT_EQ(points[i].time, utc(*f.settings.start_time_unix_ms, s.t_s));
  }
}

TEST(XmlEscape, EscapesTheFiveCharactersAndDropsControlCharacters) {
  EXPECT_EQ(xml_escape("a & b < c > \"d\" 'e'"), "a &amp; b &lt; c &gt; &quot;d&quot; &apos;e&apos;");
  EXPECT_EQ(xml_escape(std::string("x\x01y\tz\n", 6)), "x y\tz\n");
  EXPECT_EQ(xml_escape("Zürich"), "Zürich");
}

TEST(SampleColumns, TrimmedCellsDropTrailingZerosAndNegativeZero) {
  const auto cell = [](double v, int decimals) {
    std::string out;
    append_number(out, ColumnFormat::Trimmed, decimals, v);
    return out;
  };
  EXPECT_EQ(cell(1.5000, 3), "1.5");
  EXPECT_EQ(cell(2.0, 3), "2");
  EXPECT_EQ(cell(-0.0001, 3), "0");
  EXPECT_EQ(cell(-12.25, 1), "-12.2");  // printf's rounding (to even on the binary value)
}

TEST(SampleColumns, FixedAndIntegerCellsKeepPrintfsDigits) {
  std::string out;
  append_number(out, ColumnFormat::Fixed, 3, 2.0);
  out += ' ';
  append_number(out, ColumnFormat::Fixed, 6, -0.0);
  out += ' ';
  append_number(out, ColumnFormat::Integer, 0, 7.0);
  EXPECT_EQ(out, "2.000 -0.000000 7");  // %.3f, %.6f (with its -0) and %d, as the trace had
}

struct Pair {
  double a, b;
};

TEST(SampleColumns, AColumnAddedToTheTableAppearsInTheHeaderAndInEveryRow) {
  static constexpr Column<Pair> kTwo[] = {
      {"a_m", "m", ColumnFormat::Fixed, 1, [](const Pair& p) { return p.a; }},
      {"b_s", "s", ColumnFormat::Trimmed, 2, [](const Pair& p) { return p.b; }},
  };
  static constexpr Column<Pair> kOneMore[] = {
      {"sum", "", ColumnFormat::Integer, 0, [](const Pair& p) { return p.a + p.b; }},
  };
  EXPECT_EQ(column_header<Pair>({kTwo}), "a_m,b_s");
  EXPECT_EQ(column_row<Pair>({kTwo}, {1.25, 2.5}), "1.2,2.5");
  EXPECT_EQ(column_header<Pair>({kTwo, kOneMore}, '|'), "a_m|b_s|sum");
  EXPECT_EQ(column_row<Pair>({kTwo, kOneMore}, {1.25, 2.5}, '|'), "1.2|2.5|4");
}

TEST(SampleTimes, GridPlusTheEndAndWholeUtcSecondsForIgc) {
  EXPECT_THAT(grid_sample_times(2.5, 1.0), ::testing::ElementsAre(0.0, 1.0, 2.0, 2.5));
  EXPECT_THAT(grid_sample_times(0.3, 0.1), ::testing::ElementsAre(0.0, 0.1, 0.2, 0.3));
  FlightSettings settings;
  settings.start_time_unix_ms = 1000 * 1000 + 250;  // a quarter of a second into a second
  EXPECT_THAT(igc_sample_times(settings, 2.8), ::testing::ElementsAre(0.75, 1.75, 2.75));
}

TEST(GpxWriter, GpsbabelReadsThePositionsHeightsAndTimesBack) {
  if (!test::have_gpsbabel()) GTEST_SKIP() << "gpsbabel is not installed";
  const ExportFlight f = test_flight(2.5);
  const BabelRead read = read_back("gpx", write_gpx(f));
  expect_track_matches(f, timed_points(read));
  ASSERT_EQ(read.waypoints.size(), 2u);
  EXPECT_EQ(read.waypoints[1].name, "Maneuver 2");
  EXPECT_LT(test::nearby_distance_m(expected(f.samples[120]), {read.waypoints[1].lat_deg, read.waypoints[1].lon_deg}),
            0.01);
}

TEST(GpxWriter, FractionalIntervalsGiveFractionalSeconds) {
  if (!test::have_gpsbabel()) GTEST_SKIP() << "gpsbabel is not installed";
  const ExportFlight f = test_flight(0.25);
  const std::string gpx = write_gpx(f);
  EXPECT_THAT(gpx, HasSubstr("<time>2026-05-01T09:30:00.250Z</time>"));
  expect_track_matches(f, timed_points(read_back("gpx", gpx)));
}

TEST(GpxWriter, IsGpx11WithOneSegmentAndEscapedText) {
  const std::string gpx = write_gpx(test_flight(10));
  EXPECT_THAT(gpx, HasSubstr("<gpx version=\"1.1\""));
  EXPECT_THAT(gpx, HasSubstr("xmlns=\"http://www.topografix.com/GPX/1/1\""));
  // 61 points, 2 waypoints and the 6 lines around them.
  EXPECT_EQ(std::count(gpx.begin(), gpx.end(), '\n'), std::ptrdiff_t(61 + 2 + 6));
  EXPECT_THAT(gpx, HasSubstr("<name>Tom &amp; Jerry&apos;s &lt;&quot;flight&quot;&gt;</name>"));
  EXPECT_THAT(gpx, HasSubstr("<desc>climb &gt; 500 &amp; turn &lt;left&gt;, &quot;now&quot;</desc>"));
  EXPECT_THAT(gpx, Not(HasSubstr("Tom & ")));
  EXPECT_LT(gpx.find("<wpt "), gpx.find("<trk>"));  // GPX 1.1's order: wpt before trk
}

TEST(KmlWriter, GpsbabelReadsTheTrackBack) {
  if (!test::have_gpsbabel()) GTEST_SKIP() << "gpsbabel is not installed";
  const ExportFlight f = test_flight(2.5);
  const BabelRead read = read_back("kml", write_kml(f));
  expect_track_matches(f, timed_points(read));
  ASSERT_EQ(read.waypoints.size(), 2u);
  EXPECT_EQ(read.waypoints[0].name, "Maneuver 1");
}

TEST(KmlWriter, HasTheGxTrackTheLineStringAndTheNotes) {
  const ExportFlight f = test_flight(10);
  const std::string kml = write_kml(f);
  EXPECT_THAT(kml, HasSubstr("<gx:Track><altitudeMode>absolute</altitudeMode>"));
  EXPECT_THAT(kml, HasSubstr("<LineString><altitudeMode>absolute</altitudeMode><coordinates>"));
  EXPECT_THAT(kml, HasSubstr("<description>climb &gt; 500 &amp; turn &lt;left&gt;, &quot;now&quot;</description>"));
  // The same points in both geometries: lon lat alt in the track, lon,lat,alt in the line.
  const LatLon p = expected(f.samples[7]);
  char coord[128], line[128];
  std::snprintf(coord, sizeof coord, "<gx:coord>%.8f %.8f %.3f</gx:coord>", p.lon_deg, p.lat_deg,
                kField_m + f.samples[7].position_m.z);
  std::snprintf(line, sizeof line, "%.8f,%.8f,%.3f\n", p.lon_deg, p.lat_deg, kField_m + f.samples[7].position_m.z);
  // Vincenty and GeographicLib agree far below the 8th decimal's 1 mm, but a last digit may round
  // either way: compare the text up to the last decimal.
  EXPECT_THAT(kml, HasSubstr(std::string(coord).substr(0, 20)));
  EXPECT_THAT(kml, HasSubstr(std::string(line).substr(0, 10)));
}

// ISA pressure altitude of the day's pressure, computed here from the troposphere's closed
// forms: p = QNH ((T0 + dev - L H) / (T0 + dev))^(g0 / (R L)), H_p = (T0 / L) (1 - (p / p0)^(R L / g0)).
double expected_pressure_altitude_m(double altitude_msl_m, double qnh_hpa, double isa_dev_c) {
  const double r = 287.05287, lapse = 0.0065, g0 = 9.80665, t0 = 288.15, r0 = 6356766.0;
  const double h = r0 * altitude_msl_m / (r0 + altitude_msl_m);  // geopotential
  const double p = qnh_hpa * 100 * std::pow((t0 + isa_dev_c - lapse * h) / (t0 + isa_dev_c), g0 / (r * lapse));
  return t0 / lapse * (1 - std::pow(p / 101325.0, r * lapse / g0));
}

TEST(IgcWriter, RecordsAreInTheFormatsLayoutWithPressureAndGnssAltitude) {
  ExportFlight f = test_flight(0.5);
  f.settings.environment.qnh_hpa = 995;
  f.settings.environment.isa_dev_c = -15;
  const std::string igc = write_igc(f);
  std::istringstream in(igc);
  int b = 0;
  std::vector<std::string> headers;
  for (std::string line; std::getline(in, line);) {
    ASSERT_FALSE(line.empty());
    ASSERT_EQ(line.back(), '\r') << "IGC lines end in CR LF";
    line.pop_back();
    if (line[0] != 'B') {
      headers.push_back(line);
      continue;
    }
    // B HHMMSS DDMMmmm N DDDMMmmm E A PPPPP GGGGG: 35 characters, fixed columns.
    ASSERT_EQ(line.size(), 35u) << line;
    const auto field = [&](std::size_t at, std::size_t n) { return line.substr(at, n); };
    const auto all_digits = [](const std::string& t) {
      return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    const auto altitude_field = [&](std::size_t at) {
      const std::string t = field(at, 5);
      return (t[0] == '-' && all_digits(t.substr(1))) || all_digits(t);
    };
    ASSERT_TRUE(all_digits(field(1, 6)) && all_digits(field(7, 7)) && (line[14] == 'N' || line[14] == 'S') &&
                all_digits(field(15, 8)) && (line[23] == 'E' || line[23] == 'W') && line[24] == 'A' &&
                altitude_field(25) && altitude_field(30))
        << line;
    const ExportSample& s = f.samples[std::size_t(2 * b)];  // whole seconds only: every other sample
    const LatLon p = expected(s);
    EXPECT_EQ(field(1, 6), utc(*f.settings.start_time_unix_ms, s.t_s).substr(11, 8).erase(5, 1).erase(2, 1));
    EXPECT_NEAR(std::stoi(field(7, 2)) + std::stoi(field(9, 5)) / 60000.0, p.lat_deg, 0.0005 / 60 + 1e-9);
    EXPECT_NEAR(std::stoi(field(15, 3)) + std::stoi(field(18, 5)) / 60000.0, p.lon_deg, 0.0005 / 60 + 1e-9);
    const double alt = kField_m + s.position_m.z;
    EXPECT_NEAR(std::stoi(field(25, 5)), expected_pressure_altitude_m(alt, 995, -15), 0.5 + 0.05) << line;
    EXPECT_NEAR(std::stoi(field(30, 5)), alt, 0.5 + 1e-9) << line;
    ++b;
  }
  EXPECT_EQ(b, 601);
  ASSERT_GE(headers.size(), 4u);
  EXPECT_THAT(headers[0], ::testing::StartsWith("AXXX"));
  EXPECT_THAT(igc, HasSubstr("HFDTEDATE:010526,01\r\n"));
  EXPECT_THAT(igc, HasSubstr("HFPLTPILOTINCHARGE:unknown\r\n"));
  EXPECT_THAT(igc, HasSubstr("HFGTYGLIDERTYPE:C172, \"Skyhawk\" & co\r\n"));
}

TEST(IgcWriter, NegativeAltitudesHaveTheSignInTheFirstCharacter) {
  ExportFlight f = test_flight(1);
  f.settings.environment.field_elevation_m = -30;  // the Dead Sea's shore is far lower; -30 + z(0) = -50
  const std::string igc = write_igc(f);
  const std::string first_b = igc.substr(igc.find("\nB") + 1, 35);
  EXPECT_EQ(first_b.substr(25), "-0050-0050") << first_b;
}

TEST(IgcWriter, GpsbabelReadsTheFixesBackAndTheDateRollsOverAtMidnight) {
  if (!test::have_gpsbabel()) GTEST_SKIP() << "gpsbabel is not installed";
  const std::int64_t start_ms = 1777679700000;  // 2026-05-01T23:55:00Z
  const ExportFlight f = test_flight(1, start_ms);
  const BabelRead read = read_back("igc", write_igc(f));
  const auto gnss = timed_points(read, "GNSSALTTRK");
  ASSERT_EQ(gnss.size(), f.samples.size());
  for (std::size_t i = 0; i < gnss.size(); ++i) {
    const ExportSample& s = f.samples[i];
    // Thousandths of a minute: 1.9 m of latitude, less of longitude; half of that at most.
    EXPECT_LT(test::nearby_distance_m(expected(s), {gnss[i].lat_deg, gnss[i].lon_deg}), 1.3) << s.t_s;
    EXPECT_NEAR(gnss[i].ele_m.value_or(NAN), kField_m + s.position_m.z, 0.5 + 1e-9);
    EXPECT_EQ(gnss[i].time, utc(start_ms, s.t_s));
  }
  EXPECT_EQ(gnss[299].time, "2026-05-01T23:59:59Z");
  EXPECT_EQ(gnss[300].time, "2026-05-02T00:00:00Z");
  const auto pressure = timed_points(read, "PRESALTTRK");
  ASSERT_EQ(pressure.size(), f.samples.size());
  EXPECT_NEAR(pressure[200].ele_m.value_or(NAN),
              expected_pressure_altitude_m(kField_m + f.samples[200].position_m.z, 1013.25, 0), 0.55);
}

TEST(AcmiWriter, ReadsBackWithTheFormatsConventions) {
  const ExportFlight f = test_flight(0.5);
  const test::AcmiFile acmi = test::read_acmi(write_acmi(f));
  ASSERT_EQ(acmi.error, "");
  EXPECT_EQ(acmi.globals.at("ReferenceTime"), "2026-05-01T09:30:00Z");
  EXPECT_EQ(acmi.globals.at("ReferenceLongitude"), "11");
  EXPECT_EQ(acmi.globals.at("ReferenceLatitude"), "47");
  EXPECT_EQ(acmi.globals.at("Title"), f.name);
  ASSERT_EQ(acmi.objects.size(), 1u);
  const std::vector<test::AcmiState>& states = acmi.objects.begin()->second;
  ASSERT_EQ(states.size(), f.samples.size());
  EXPECT_EQ(states[0].properties.at("Type"), "Air+FixedWing");
  EXPECT_EQ(states[0].properties.at("Name"), "C172, \"Skyhawk\" & co");  // the comma escaped and read back
  for (std::size_t i = 0; i < states.size(); ++i) {
    const ExportSample& s = f.samples[i];
    const test::AcmiState& a = states[i];
    EXPECT_DOUBLE_EQ(a.t_s, s.t_s);
    EXPECT_LT(test::nearby_distance_m(expected(s), {a.lat_deg, a.lon_deg}), 0.01) << s.t_s;
    EXPECT_NEAR(a.alt_m, kField_m + s.position_m.z, 0.0006);
    // Roll + when rolling right (ours: + right wing down), pitch + nose up, yaw = true
    // heading clockwise from north in [0, 360).
    EXPECT_NEAR(a.roll_deg, s.roll_deg, 0.0006);
    EXPECT_NEAR(a.pitch_deg, s.pitch_deg, 0.0006);
    EXPECT_NEAR(a.yaw_deg, std::fmod(s.heading_true_deg + 720, 360), 0.0006);
    const RealReadings& r = s.readings;
    EXPECT_NEAR(std::stod(a.properties.at("IAS")), r.ias_kt * 1852 / 3600, 0.0006);
    EXPECT_NEAR(std::stod(a.properties.at("TAS")), r.tas_kt * 1852 / 3600, 0.0006);
    EXPECT_NEAR(std::stod(a.properties.at("Mach")), r.mach, 1e-4);
    EXPECT_NEAR(std::stod(a.properties.at("EngineRPM")), r.rpm_ind, 0.05);
    EXPECT_NEAR(std::stod(a.properties.at("FuelWeight")), r.fuel_ind_kg, 0.0006);
    EXPECT_NEAR(std::stod(a.properties.at("FuelFlowWeight")), r.fuel_flow_kgph, 0.0006);
  }
  EXPECT_GT(states[40].roll_deg, 0);  // the test flight rolls right first, then left
  EXPECT_LT(states[300].roll_deg, 0);
  ASSERT_EQ(acmi.events.size(), 2u);
  EXPECT_EQ(acmi.events[0].type, "Bookmark");
  EXPECT_EQ(acmi.events[0].t_s, 0.0);
  EXPECT_EQ(acmi.events[0].text, "Maneuver 1: climb > 500 & turn <left>, \"now\"");
  EXPECT_EQ(acmi.events[1].t_s, 300.0);
  EXPECT_EQ(acmi.events[1].text, "Maneuver 2");
}

TEST(AcmiWriter, AFractionalStartKeepsEveryTimeExact) {
  const ExportFlight f = test_flight(10, 1777627800250);  // 09:30:00.250
  const test::AcmiFile acmi = test::read_acmi(write_acmi(f));
  ASSERT_EQ(acmi.error, "");
  EXPECT_EQ(acmi.globals.at("ReferenceTime"), "2026-05-01T09:30:00Z");
  const auto& states = acmi.objects.begin()->second;
  EXPECT_DOUBLE_EQ(states[0].t_s, 0.25);
  EXPECT_DOUBLE_EQ(states[3].t_s, 30.25);
}

}  // namespace
}  // namespace gyropanel::interop
