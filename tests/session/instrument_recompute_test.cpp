// The real instruments recomputed after a pilot action on the background worker: the same
// readings, bit for bit, as set_pilot_actions on the calling thread, and only the newest
// request's result handed over.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "gyropanel/model/embedded.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/session/flight_session.hpp"
#include "gyropanel/session/instrument_recompute.hpp"

namespace gyropanel::session {
namespace {

std::shared_ptr<RealInstruments> flight1_instruments() {
  const TableReadResult r = read_table_text(*embedded_file(kBuiltinFlight), kBuiltinFlight);
  auto trajectory = std::make_shared<const Trajectory>(*r.plan, default_aircraft_profile(), SimOptions{200});
  return make_instruments(trajectory, InstrumentSetup{});
}

void expect_same_readings(RealInstruments& a, RealInstruments& b, double t_s) {
  const RealReadings x = a.readings_at(t_s), y = b.readings_at(t_s);
  EXPECT_EQ(x.kollsman_hpa, y.kollsman_hpa) << t_s;
  EXPECT_EQ(x.altimeter_ft, y.altimeter_ft) << t_s;
  EXPECT_EQ(x.heading_ind_deg, y.heading_ind_deg) << t_s;
  EXPECT_EQ(x.ai_roll_deg, y.ai_roll_deg) << t_s;
  EXPECT_EQ(x.ai_pitch_deg, y.ai_pitch_deg) << t_s;
  EXPECT_EQ(x.ai_caged, y.ai_caged) << t_s;
  EXPECT_EQ(x.vsi_ind_fpm, y.vsi_ind_fpm) << t_s;
}

const std::vector<PilotAction> kActions = {
    {300.0, PilotAction::Kind::SetKollsman, 1020.0},
    {400.0, PilotAction::Kind::CageAttitude},
    {500.0, PilotAction::Kind::SetHeadingIndicator, 90.0},
};

TEST(InstrumentRecompute, GivesTheReadingsOfASynchronousRecomputeBitForBit) {
  const auto panel = flight1_instruments();
  RealInstruments synchronous = *panel;
  synchronous.set_pilot_actions(kActions);
  InstrumentRecompute recompute;
  recompute.request(*panel, kActions);
  ASSERT_TRUE(recompute.wait(std::chrono::minutes(1)));
  std::optional<InstrumentRecompute::Result> r = recompute.take();
  ASSERT_TRUE(r);
  EXPECT_NE(r->computed_on, std::this_thread::get_id());
  EXPECT_TRUE(panel->pilot_actions().empty());  // the instruments asked from are left alone
  for (double t : {0.0, 299.95, 300.0, 450.3, 500.0, 800.0, panel->trajectory().duration_s()})
    expect_same_readings(*r->instruments, synchronous, t);
  EXPECT_FALSE(recompute.take());  // once
}

TEST(InstrumentRecompute, OnlyTheNewestRequestIsHandedOver) {
  const auto panel = flight1_instruments();
  InstrumentRecompute recompute;
  recompute.request(*panel, {kActions[0]});
  const std::uint64_t newest = recompute.request(*panel, kActions);
  EXPECT_TRUE(recompute.pending());
  EXPECT_EQ(recompute.wanted_actions().size(), kActions.size());
  ASSERT_TRUE(recompute.wait(std::chrono::minutes(1)));
  std::optional<InstrumentRecompute::Result> r = recompute.take();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->generation, newest);
  EXPECT_EQ(r->instruments->pilot_actions().size(), kActions.size());
  EXPECT_FALSE(recompute.pending());
}

TEST(InstrumentRecompute, ACancelledRequestHandsNothingOver) {
  const auto panel = flight1_instruments();
  InstrumentRecompute recompute;
  recompute.request(*panel, kActions);
  recompute.cancel();
  EXPECT_FALSE(recompute.pending());
  EXPECT_FALSE(recompute.wait(std::chrono::milliseconds(0)));
  // A request after it is handed over as usual (a result of the cancelled one never is).
  const std::uint64_t g = recompute.request(*panel, {kActions[1]});
  ASSERT_TRUE(recompute.wait(std::chrono::minutes(1)));
  std::optional<InstrumentRecompute::Result> r = recompute.take();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->generation, g);
  EXPECT_EQ(r->instruments->pilot_actions().size(), 1u);
}

}  // namespace
}  // namespace gyropanel::session
