#pragma once
// Builds FlightPlans inline for the kinematics tests, in the table's units.
#include <initializer_list>
#include <string>

#include "gyropanel/model/flight_plan.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/model/units.hpp"
#include "support/test_support.hpp"

namespace gyropanel::test {

struct Row {
  double v_hor_kmh, v_vert_kmh, heading_deg, duration_min;
};

inline FlightPlan make_plan(std::initializer_list<Row> rows) {
  FlightPlan plan;
  plan.name = "inline";
  for (const Row& r : rows) {
    Maneuver m;
    m.v_hor_mps = units::kmh_to_mps(r.v_hor_kmh);
    m.v_vert_mps = units::kmh_to_mps(r.v_vert_kmh);
    m.heading_deg = r.heading_deg;
    m.duration_s = units::min_to_s(r.duration_min);
    plan.maneuvers.push_back(m);
  }
  return plan;
}

// One of the bundled flights; fails the test (via the empty plan) when it does not parse.
inline FlightPlan bundled_flight(const std::string& name) {
  TableReadResult r = read_table_file(flight_path(name));
  return r.plan ? *r.plan : FlightPlan{};
}

inline const char* const kSeedFlights[] = {"flight1.csv", "flight2.csv", "flight3.csv"};
inline const char* const kAllFlights[] = {"flight1.csv", "flight2.csv", "flight3.csv", "standard-rate-360.csv",
                                          "climb-3000m.csv"};

}  // namespace gyropanel::test
