// The panel's data from the flight's instruments: ideal mode draws the seed's readings, real
// mode what the modelled instruments read; the dials' derivations; the heading indicator's slot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "gyropanel/gauges/panel.hpp"
#include "gyropanel/model/instruments.hpp"
#include "gyropanel/model/units.hpp"
#include "support/plan_builders.hpp"

namespace gyropanel::gauges {
namespace {

std::shared_ptr<const Trajectory> flight(const char* name) {
  return std::make_shared<const Trajectory>(test::bundled_flight(name), default_aircraft_profile(), SimOptions{});
}

TEST(PanelData, IdealModeDrawsTheSeedsReadings) {
  const auto t = flight("flight1.csv");
  RealInstruments ideal(t, FlightEnvironment{}, RealInstrumentParams{}, InstrumentMode::Ideal);
  for (double s : {0.0, 150.0, 600.0, 1234.5, t->duration_s()}) {
    const Readings seed = read_instruments(t->state_at(s), t->profile());
    const PanelData d = panel_data_at(ideal, s);
    EXPECT_EQ(d.mode, InstrumentMode::Ideal);
    EXPECT_EQ(compass_dial(d.readings).heading_deg, seed.compass.heading_deg) << s;
    EXPECT_EQ(compass_dial(d.readings).needle_deg, seed.compass.needle_deg) << s;
    EXPECT_EQ(attitude_dial(d.readings).roll_deg, seed.attitude.roll_deg) << s;
    EXPECT_EQ(attitude_dial(d.readings).pitch_deg, seed.attitude.pitch_deg) << s;
    EXPECT_EQ(turn_slip_dial(d.readings).needle_deg, seed.turn_slip.needle_deg) << s;
    EXPECT_EQ(turn_slip_dial(d.readings).ball, seed.turn_slip.ball) << s;
    EXPECT_EQ(d.readings.rpm_ind, seed.rpm) << s;
    EXPECT_EQ(d.readings.ias_kt, seed.airspeed_kt) << s;
    EXPECT_EQ(d.readings.altimeter_ft, seed.altimeter.altitude_ft) << s;
    EXPECT_NEAR(altimeter_dial_m(d.readings), seed.altitude_m, 1e-9) << s;
    EXPECT_EQ(d.readings.vsi_ind_fpm, seed.vsi_fpm) << s;
    EXPECT_EQ(d.readings.tank_fuel_kg, seed.fuel_kg) << s;
    EXPECT_EQ(d.tank_capacity_kg, seed.fuel_capacity_kg) << s;
    // The seed's dials have no windows, and its heading indicator shows the compass.
    EXPECT_TRUE(std::isnan(window_value(d, d.readings.tas_kt)));
    EXPECT_TRUE(std::isnan(window_value(d, d.readings.kollsman_hpa)));
    EXPECT_EQ(d.readings.heading_ind_deg, seed.compass.heading_deg);
    // Without instruments the panel shows the same ideal readings.
    EXPECT_EQ(panel_data_at(*t, s).readings.altimeter_ft, d.readings.altimeter_ft);
  }
}

TEST(PanelData, RealModeHoldsTheModelledInstrumentsReadings) {
  const auto t = flight("climb-3000m.csv");
  FlightEnvironment env;
  env.kollsman_hpa = 1000.0;
  RealInstruments real(t, env, RealInstrumentParams{}, InstrumentMode::Real);
  RealInstruments probe(t, env, RealInstrumentParams{}, InstrumentMode::Real);
  for (double s : {30.0, 400.0, t->duration_s() * 0.8}) {
    const RealReadings r = probe.evaluate_at(s);
    const PanelData d = panel_data_at(real, s);
    EXPECT_EQ(d.mode, InstrumentMode::Real);
    EXPECT_EQ(d.readings.ias_kt, r.ias_kt) << s;
    EXPECT_EQ(window_value(d, d.readings.tas_kt), r.tas_kt) << s;
    EXPECT_DOUBLE_EQ(read_altimeter(altimeter_dial_m(d.readings)).altitude_ft, r.altimeter_ft) << s;
    EXPECT_EQ(window_value(d, d.readings.kollsman_hpa), 1000.0);
    EXPECT_NEAR(compass_dial(d.readings).heading_deg, r.compass_ind_deg, 1e-12);
    EXPECT_EQ(d.readings.heading_ind_deg, r.heading_ind_deg);
    EXPECT_EQ(attitude_dial(d.readings).roll_deg, r.ai_roll_deg);
    EXPECT_EQ(turn_slip_dial(d.readings).ball, r.ball_ind);
    EXPECT_EQ(turn_slip_dial(d.readings).turn_rate_std, r.turn_ind_dps / kStandardRateDps);
    EXPECT_EQ(d.readings.tank_fuel_kg[0], r.tank_fuel_kg[0]);
    // In a climb the airspeed dial reads below the true airspeed.
    if (s > 300) {
      EXPECT_LT(d.readings.ias_kt, d.readings.tas_kt) << s;
    }
  }
}

TEST(PanelData, TheTurnNeedleStopsAtTwoAndAHalfStandardRates) {
  RealReadings r;
  r.turn_ind_dps = 3.0;
  EXPECT_DOUBLE_EQ(turn_slip_dial(r).needle_deg, kStandardRateNeedleDeg);
  r.turn_ind_dps = -30.0;
  EXPECT_DOUBLE_EQ(turn_slip_dial(r).needle_deg, -kTurnNeedleMaxStdRate * kStandardRateNeedleDeg);
}

TEST(PanelData, FlagsFollowTheFailuresAndTheCageKnob) {
  const auto t = flight("flight1.csv");
  FlightEnvironment env;
  env.failures = {{FailureKind::Electrical, 100.0}};
  RealInstruments real(t, env, RealInstrumentParams{}, InstrumentMode::Real);
  EXPECT_FALSE(panel_data_at(real, 50.0).readings.turn_off_flag);
  EXPECT_TRUE(panel_data_at(real, 200.0).readings.turn_off_flag);
  real.set_pilot_actions({{300.0, PilotAction::Kind::CageAttitude}});
  EXPECT_FALSE(panel_data_at(real, 250.0).readings.ai_caged);
  EXPECT_TRUE(panel_data_at(real, 350.0).readings.ai_caged);
  EXPECT_FALSE(panel_data_at(real, 350.0).readings.engine_stopped);
}

TEST(Layout, TheHeadingIndicatorSitsUnderTheAttitudeAndNoSlotsOverlap) {
  const auto l = layout_panel(ImVec2(0, 0), ImVec2(1280, 800), 3);
  const Slot* hi = nullptr;
  const Slot* ai = nullptr;
  for (const Slot& s : l.slots) {
    if (s.id == InstrumentId::HeadingIndicator) hi = &s;
    if (s.id == InstrumentId::Attitude) ai = &s;
  }
  ASSERT_TRUE(hi && ai);
  EXPECT_FLOAT_EQ(hi->centre.x, ai->centre.x);
  EXPECT_GT(hi->min.y, ai->max.y);
  for (std::size_t i = 0; i < l.slots.size(); ++i)
    for (std::size_t j = i + 1; j < l.slots.size(); ++j) {
      const Slot &a = l.slots[i], &b = l.slots[j];
      const bool apart = a.max.x <= b.min.x || b.max.x <= a.min.x || a.max.y <= b.min.y || b.max.y <= a.min.y;
      EXPECT_TRUE(apart) << instrument_name(a.id) << " and " << instrument_name(b.id);
    }
  EXPECT_EQ(parse_instrument("heading-indicator"), InstrumentId::HeadingIndicator);
}

}  // namespace
}  // namespace gyropanel::gauges
