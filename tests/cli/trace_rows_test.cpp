// The trace's one column table: the header and every row come from the same list, for every
// shipped flight in both instrument modes, and in ideal mode each instrument column is its
// seed counterpart, digits included.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gyropanel/cli/trace_rows.hpp"
#include "support/test_support.hpp"

namespace gyropanel::cli {
namespace {

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::optional<SimulatedFlight> simulated(const std::string& path, const std::string& mode) {
  SimulationFlags sim;
  sim.steps_per_maneuver = 200;
  EnvironmentFlags environment;
  environment.instruments = mode;
  environment.failures = {"electrical@60", "vacuum@120"};  // a failures cell with two names
  int status = 0;
  return simulate_for("trace", path, sim, environment, status);
}

TEST(TraceColumns, TheHeaderIsTheTablesNamesInOrder) {
  std::string names;
  for (const TraceColumn& c : trace_columns()) names += (names.empty() ? "" : ",") + std::string(c.name);
  EXPECT_EQ(trace_header(), names);
  EXPECT_EQ(trace_header().rfind("t_s,maneuver,x_m,", 0), 0u);
  EXPECT_EQ(trace_columns().size(), 45u);  // the command-line contract's columns
  const std::string appended = "gs_kt,track_deg,drift_deg,wind_from_deg,wind_kt,gust_u_mps,gust_v_mps,gust_w_mps";
  EXPECT_EQ(trace_header().substr(trace_header().size() - appended.size()), appended);
}

TEST(TraceColumns, EveryRowOfEveryShippedFlightHasACellPerHeaderName) {
  const std::size_t header_count = cells(trace_header()).size();
  int flights = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::source_path("flights"))) {
    if (entry.path().extension() != ".csv") continue;
    for (const char* mode : {"ideal", "real"}) {
      const auto flight = simulated(entry.path().string(), mode);
      ASSERT_TRUE(flight) << entry.path();
      const double end_s = flight->trajectory->duration_s();
      for (const double t_s : {0.0, 0.25 * end_s, 0.5 * end_s, end_s}) {
        const std::string row = trace_row(trace_sample(*flight, t_s));
        EXPECT_EQ(cells(row).size(), header_count) << entry.path() << " " << mode << " at " << t_s << ": " << row;
      }
    }
    ++flights;
  }
  EXPECT_GE(flights, 5);
}

TEST(TraceColumns, InIdealModeEachInstrumentColumnIsItsSeedCounterpartDigitForDigit) {
  const auto flight = simulated(test::flight_path("flight1.csv"), "ideal");
  ASSERT_TRUE(flight);
  const std::vector<std::string> names = cells(trace_header());
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"airspeed_kt", "ias_kt"},
      {"airspeed_kt", "tas_kt"},
      {"altitude_ft", "altimeter_ft"},
      {"vsi_fpm", "vsi_ind_fpm"},
      {"compass_deg", "compass_ind_deg"},
      {"pitch_deg", "ai_pitch_deg"},
      {"roll_deg", "ai_roll_deg"},
      {"turn_rate_dps", "turn_ind_dps"},
      {"slip_ball", "ball_ind"},
      {"oat_c", "oat_ind_c"},
      {"rpm", "rpm_ind"},
      {"fuel_kg", "fuel_ind_kg"},
  };
  const auto index = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return std::size_t(0);
  };
  for (const double t_s : {0.0, 95.5, 600.0, 1500.0}) {
    const std::vector<std::string> row = cells(trace_row(trace_sample(*flight, t_s)));
    for (const auto& [seed, shown] : pairs) EXPECT_EQ(row[index(seed)], row[index(shown)]) << seed << " at " << t_s;
    EXPECT_EQ(row[index("compass_deg")], row[index("heading_ind_deg")]) << t_s;
  }
}

}  // namespace
}  // namespace gyropanel::cli
