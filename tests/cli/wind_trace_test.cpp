// Wind on the command line: the trace's ground and wind columns for the wind triangle's
// reference case (wind 270/10, course 000, TAS 90 kt: heading 354, GS 89.4 kt), the file's
// wind and --wind replacing it, and a malformed --wind as a usage error.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "support/run_process.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel::test {
namespace {

// The header's names and the last row's cells.
std::map<std::string, std::string> last_row(const std::string& csv) {
  std::istringstream in(csv);
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line)) last = line;
  std::map<std::string, std::string> out;
  std::istringstream names(header), cells(last);
  for (std::string name, cell; std::getline(names, name, ',');) {
    std::getline(cells, cell, ',');
    out[name] = cell;
  }
  return out;
}

std::string table(const std::string& settings) {
  // 90 kt true airspeed, heading 360 - asin(10/90) (the wind correction angle), level, 10 min.
  const double heading_deg = 360.0 - std::asin(10.0 / 90.0) * 180.0 / M_PI;
  const double tas_kmh = 90 * 1.852;
  std::ostringstream t;
  t.precision(17);
  t << settings << "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n"
    << tas_kmh << ",0," << heading_deg << ",0\n"
    << tas_kmh << ",0," << heading_deg << ",10\n";
  return t.str();
}

TEST(WindTrace, TheWindTriangleInTheTrace) {
  TempDir dir("wind-trace");
  const std::string path = (dir.path() / "triangle.csv").string();
  std::ofstream(path) << table("#! wind = 270@10\n");
  const ProcessResult r = run_gyropanel("trace " + quoted(path) + " --every 60 --integrator exact");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto row = last_row(r.out);
  EXPECT_NEAR(std::stod(row.at("gs_kt")), 89.4, 0.05);
  EXPECT_NEAR(std::stod(row.at("gs_kt")), std::sqrt(90.0 * 90.0 - 100.0), 1e-5);
  const double track = std::stod(row.at("track_deg"));
  EXPECT_NEAR(std::min(track, 360.0 - track), 0.0, 1e-5);
  EXPECT_NEAR(std::stod(row.at("heading_deg")), 354.0, 0.5);
  EXPECT_NEAR(std::stod(row.at("drift_deg")), std::asin(10.0 / 90.0) * 180.0 / M_PI, 1e-5);
  EXPECT_EQ(row.at("wind_from_deg"), "270.000000");
  EXPECT_EQ(row.at("wind_kt"), "10.000000");
  EXPECT_NEAR(std::stod(row.at("y_m")), 0.0, 1e-5);      // along the course, over the ground
  EXPECT_NEAR(std::stod(row.at("tas_kt")), 90.0, 0.01);  // the airspeed is the air's

  // --wind replaces the file's: a calm from the command line flies the air path.
  const ProcessResult calm = run_gyropanel("trace " + quoted(path) + " --every 60 --wind 0@0");
  ASSERT_EQ(calm.exit_status, 0) << calm.err;
  EXPECT_EQ(last_row(calm.out).at("gs_kt"), "90.000000");
  EXPECT_LT(std::stod(last_row(calm.out).at("y_m")), -1000.0);  // heading 354 without a wind: west of north
}

TEST(WindTrace, AMalformedWindIsAUsageError) {
  const ProcessResult r = run_gyropanel("simulate " + quoted(flight_path("flight1.csv")) + " --wind 270@x");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--wind '270@x': 'x' is not a number"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace gyropanel::test
