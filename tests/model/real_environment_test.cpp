// The flight environment: defaults, failure specs, validation and the dipole field.
#include "gyropanel/model/real_environment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_constants.hpp"

namespace gyropanel {
namespace {

using test::kPi, test::rad, test::deg;

TEST(RealEnvironment, DefaultIsTheSeedsWorld) {
  const FlightEnvironment env;
  EXPECT_EQ(env.field_elevation_m, 0.0);
  EXPECT_EQ(env.qnh_hpa, 1013.25);
  EXPECT_EQ(env.isa_dev_c, 0.0);
  EXPECT_EQ(effective_kollsman_hpa(env), 1013.25);
  EXPECT_TRUE(validate_environment(env).empty());
  EXPECT_EQ(active_failures(env, 1e9), 0u);
}

TEST(RealEnvironment, KollsmanDefaultsToTheQnhAndExplicitValuesWin) {
  FlightEnvironment env;
  env.qnh_hpa = 998.0;
  EXPECT_EQ(effective_kollsman_hpa(env), 998.0);
  env.kollsman_hpa = 1013.25;
  EXPECT_EQ(effective_kollsman_hpa(env), 1013.25);
  env.variation_deg = -3.5;
  env.dip_deg = 64.0;
  EXPECT_EQ(effective_variation_deg(env, 2026.5), -3.5);
  EXPECT_EQ(effective_dip_deg(env, 2026.5), 64.0);
}

TEST(RealEnvironment, ParsesFailureSpecsAndRefusesMalformedOnes) {
  std::string why;
  auto f = parse_failure_spec("vacuum@600", &why);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, FailureKind::Vacuum);
  EXPECT_EQ(f->from_s, 600.0);
  f = parse_failure_spec("static@12.5");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, FailureKind::Static);
  EXPECT_EQ(f->from_s, 12.5);
  EXPECT_FALSE(parse_failure_spec("vacum@600", &why));
  EXPECT_NE(why.find("unknown failure"), std::string::npos);
  EXPECT_FALSE(parse_failure_spec("pitot", &why));
  EXPECT_FALSE(parse_failure_spec("pitot@", &why));
  EXPECT_FALSE(parse_failure_spec("pitot@-1", &why));
  EXPECT_FALSE(parse_failure_spec("pitot@10s", &why));
  for (const char* n : {"vacuum", "pitot", "static", "electrical"}) {
    ASSERT_TRUE(parse_failure_name(n)) << n;
    EXPECT_STREQ(failure_name(*parse_failure_name(n)), n);
  }
}

TEST(RealEnvironment, FailuresActiveFromTheirTimeAndListedInOrder) {
  FlightEnvironment env;
  env.failures = {{FailureKind::Electrical, 100.0}, {FailureKind::Vacuum, 50.0}, {FailureKind::Static, 300.0}};
  EXPECT_EQ(active_failures(env, 49.9), 0u);
  EXPECT_EQ(failure_list_text(active_failures(env, 50.0)), "vacuum");
  EXPECT_EQ(failure_list_text(active_failures(env, 100.0)), "vacuum;electrical");
  EXPECT_EQ(failure_list_text(active_failures(env, 1000.0)), "vacuum;static;electrical");
  EXPECT_EQ(failure_list_text(0), "");
}

TEST(RealEnvironment, ValidationNamesTheField) {
  const auto only = [](const FlightEnvironment& env, SettingKey field, Severity severity) {
    const auto problems = validate_environment(env);
    return problems.size() == 1 && problems[0].field == field && problems[0].severity == severity;
  };
  FlightEnvironment env;
  env.origin_lat_deg = 91.0;
  EXPECT_TRUE(only(env, SettingKey::OriginLat, Severity::Error));
  env = {};
  env.origin_lon_deg = -181.0;
  EXPECT_TRUE(only(env, SettingKey::OriginLon, Severity::Error));
  env = {};
  env.field_elevation_m = NAN;
  EXPECT_TRUE(only(env, SettingKey::FieldElevation, Severity::Error));
  env = {};
  env.qnh_hpa = 849.0;
  env.kollsman_hpa = 1000.0;
  EXPECT_TRUE(only(env, SettingKey::Qnh, Severity::Error));
  env.qnh_hpa = 1101.0;
  EXPECT_TRUE(only(env, SettingKey::Qnh, Severity::Error));
  env.qnh_hpa = 1100.0;
  EXPECT_TRUE(validate_environment(env).empty());
  env = {};
  env.qnh_hpa = 940.0;  // fine as weather, but no altimeter can be set to it
  EXPECT_TRUE(only(env, SettingKey::Qnh, Severity::Warning));
  env = {};
  env.kollsman_hpa = 947.0;
  EXPECT_TRUE(only(env, SettingKey::Kollsman, Severity::Error));
  env = {};
  env.isa_dev_c = 61.0;
  EXPECT_TRUE(only(env, SettingKey::IsaDev, Severity::Error));
  env = {};
  env.variation_deg = 190.0;
  EXPECT_TRUE(only(env, SettingKey::Variation, Severity::Error));
  env = {};
  env.dip_deg = -91.0;
  EXPECT_TRUE(only(env, SettingKey::Dip, Severity::Error));
  env = {};
  env.failures = {{FailureKind::Pitot, -1.0}};
  auto problems = validate_environment(env);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].field, SettingKey::Fail);
  EXPECT_EQ(problems[0].index, 0);
  env.failures = {{FailureKind::Pitot, 10.0}, {FailureKind::Pitot, 20.0}};
  problems = validate_environment(env);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].severity, Severity::Warning);
  EXPECT_EQ(problems[0].index, 1);
  EXPECT_STREQ(environment_field_name(SettingKey::OriginLat), "origin");
}

}  // namespace
}  // namespace gyropanel
