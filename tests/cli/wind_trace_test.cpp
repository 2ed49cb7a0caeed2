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

// The gusts at a time are the same bits whatever the trace's interval.
TEST(WindTrace, TheGustsDoNotDependOnTheTracesInterval) {
  const std::string args = "trace " + quoted(flight_path("standard-rate-360.csv")) +
                           " --turbulence severe --turbulence-seed 9 --steps 100 --every ";
  const ProcessResult coarse = run_gyropanel(args + "5"), fine = run_gyropanel(args + "0.25");
  ASSERT_EQ(coarse.exit_status, 0) << coarse.err;
  ASSERT_EQ(fine.exit_status, 0) << fine.err;
  std::map<std::string, std::string> fine_gusts;  // t_s -> the three gust cells
  const auto gusts_by_time = [](const std::string& csv, std::map<std::string, std::string>& out) {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::size_t third_last = line.size();
      for (int i = 0; i < 3; ++i) third_last = line.rfind(',', third_last - 1);
      out[line.substr(0, line.find(','))] = line.substr(third_last);
    }
  };
  std::map<std::string, std::string> coarse_gusts;
  gusts_by_time(coarse.out, coarse_gusts);
  gusts_by_time(fine.out, fine_gusts);
  ASSERT_GT(coarse_gusts.size(), 50u);
  for (const auto& [t, cells] : coarse_gusts) {
    ASSERT_TRUE(fine_gusts.count(t)) << t;
    EXPECT_EQ(fine_gusts.at(t), cells) << t;
  }
  EXPECT_NE(coarse_gusts.at("100.000"), ",0.000000,0.000000,0.000000");
}

TEST(WindTrace, AMalformedWindIsAUsageError) {
  const ProcessResult r = run_gyropanel("simulate " + quoted(flight_path("flight1.csv")) + " --wind 270@x");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--wind '270@x': 'x' is not a number"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace gyropanel::test
