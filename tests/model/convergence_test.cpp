#include "gyropanel/model/convergence.hpp"

#include <gtest/gtest.h>

#include "support/plan_builders.hpp"

namespace gyropanel {
namespace {

TEST(Convergence, EulerStudyReportsFirstOrderAndShrinkingErrors) {
  const FlightPlan plan = test::bundled_flight("flight1.csv");
  const ConvergenceStudy s = run_convergence(plan, Integrator::Euler, {10, 100, 1000, 10000}, 2);
  ASSERT_EQ(s.rows.size(), 4u);
  for (std::size_t i = 1; i < s.rows.size(); ++i) EXPECT_LT(s.rows[i].error_m, s.rows[i - 1].error_m);
  ASSERT_TRUE(s.observed_order.has_value());
  EXPECT_NEAR(*s.observed_order, 1.0, 0.02);
  EXPECT_FALSE(s.rows[0].order.has_value());
}

TEST(Convergence, ThreadCountDoesNotChangeTheResult) {
  const FlightPlan plan = test::bundled_flight("flight3.csv");
  std::vector<int> steps;
  for (int n = 1; n <= 60; ++n) steps.push_back(n);
  const ConvergenceStudy one = run_convergence(plan, Integrator::Euler, steps, 1);
  const ConvergenceStudy two = run_convergence(plan, Integrator::Euler, steps, 2);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(one.rows[i].steps, steps[i]);
    EXPECT_EQ(one.rows[i].result.position.x, two.rows[i].result.position.x);
    EXPECT_EQ(one.rows[i].result.path_length_m, two.rows[i].result.path_length_m);
  }
}

TEST(Convergence, ExactSchemeHasNoMeasurableOrder) {
  const ConvergenceStudy s = run_convergence(test::bundled_flight("flight2.csv"), Integrator::Exact, {1, 10, 100});
  EXPECT_FALSE(s.observed_order.has_value());
  for (const ConvergenceRow& r : s.rows) EXPECT_LT(r.error_m, 1e-6);
}

TEST(StepList, ParsesListsRangesAndLogSpacing) {
  std::string error;
  EXPECT_EQ(parse_step_list("10,100,1000", error), (std::vector<int>{10, 100, 1000}));
  EXPECT_EQ(parse_step_list("1:1000:4", error), (std::vector<int>{1, 10, 100, 1000}));
  EXPECT_EQ(parse_step_list("1:3:5", error), (std::vector<int>{1, 2, 3}));  // duplicates dropped
  const auto all = parse_step_list("1..3000", error);
  ASSERT_TRUE(all.has_value());
  EXPECT_EQ(all->size(), 3000u);
  EXPECT_EQ(all->back(), 3000);
}

TEST(StepList, RejectsMalformedLists) {
  std::string error;
  EXPECT_FALSE(parse_step_list("10,,100", error));
  EXPECT_EQ(error, "expected a whole number, got \"\"");
  EXPECT_FALSE(parse_step_list("0,10", error));
  EXPECT_EQ(error, "steps must be between 1 and 100000000, got 0");
  EXPECT_FALSE(parse_step_list("100:10:3", error));
  EXPECT_FALSE(parse_step_list("1:10", error));
  EXPECT_FALSE(parse_step_list("1.5", error));
  EXPECT_FALSE(parse_step_list("5..1", error));
}

}  // namespace
}  // namespace gyropanel
