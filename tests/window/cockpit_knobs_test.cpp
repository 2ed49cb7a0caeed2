// The knobs on the panel and the instructor's failures, through the window's own event loop
// on SDL's dummy video driver: the wheel over the altimeter turns its Kollsman knob, the keys
// cage the attitude indicator, set the heading indicator and switch the instrument model, and
// "Fail vacuum now" writes a `#! fail` line into the table that undo takes out again.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gyropanel/session/flight_session.hpp"
#include "gyropanel/window/cockpit_window.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel::window {
namespace {

using test::ScopedEnv;

class CockpitKnobs : public testing::Test {
 protected:
  static constexpr double kAt = 600.04;  // mid-flight, between two tenths of a second

  void SetUp() override { open_at("", kAt); }
  // Opens `flight` ("": the built-in flight 1) with the real instruments, paused at t_s.
  void open_at(const std::string& flight, double t_s) {
    app_.prefs.settings_file = (tmp_.path() / "config" / "settings.toml").string();
    app_.replay.sim.steps_per_maneuver = 200;
    ASSERT_EQ(load_first_flight(app_, flight), 0);
    ASSERT_EQ(open_window(app_, loop_), 0) << SDL_GetError();
    frames(2);
    app_.replay.clock.pause();
    app_.replay.clock.seek(t_s);
    frames(1);
  }
  void TearDown() override {
    if (app_.display.window) close_window(app_, loop_);
    app_.editor_pane.editor.reset();
  }

  void frame() {
    run_frame(app_, loop_);
    frame_ms_.push_back(loop_.frame_ms);
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) frame();
  }
  bool frames_until(const std::function<bool()>& done, int limit = 600) {
    for (int i = 0; i < limit; ++i) {
      frame();
      if (done()) return true;
    }
    return false;
  }
  void key(SDL_Keycode sym, Uint16 mod = KMOD_NONE) {
    for (Uint32 type : {Uint32(SDL_KEYDOWN), Uint32(SDL_KEYUP)}) {
      SDL_Event e{};
      e.type = type;
      e.key.windowID = SDL_GetWindowID(app_.display.window);
      e.key.state = type == SDL_KEYDOWN ? SDL_PRESSED : SDL_RELEASED;
      e.key.keysym.sym = sym;
      e.key.keysym.scancode = SDL_GetScancodeFromKey(sym);
      e.key.keysym.mod = mod;
      ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
      frames(2);
    }
  }
  // A wheel turned `notches` (+ away from the user) over the centre of a dial.
  void wheel_over(gauges::InstrumentId id, int notches) {
    const gauges::Slot* slot = nullptr;
    for (const gauges::Slot& s : app_.display.panel_layout.slots)
      if (s.id == id) slot = &s;
    ASSERT_NE(slot, nullptr) << gauges::instrument_name(id);
    SDL_Event e{};
    e.type = SDL_MOUSEWHEEL;
    e.wheel.windowID = SDL_GetWindowID(app_.display.window);
    e.wheel.y = notches;
    e.wheel.direction = SDL_MOUSEWHEEL_NORMAL;
    e.wheel.mouseX = int(slot->centre.x + slot->radius * 0.3f);
    e.wheel.mouseY = int(slot->centre.y);
    ASSERT_EQ(SDL_PushEvent(&e), 1) << SDL_GetError();
    frames(1);
  }
  // Frames until the instruments recomputed after the knobs are on the panel.
  void settle() {
    while (app_.replay.recompute.pending() || !app_.replay.heading_turns.empty()) {
      if (app_.replay.recompute.pending()) {
        ASSERT_TRUE(app_.replay.recompute.wait(std::chrono::minutes(1)));
      }
      frames(1);
    }
  }
  struct Status {  // what the knobs change, as the panel draws it
    double kollsman_hpa;
    bool ai_caged;
    InstrumentMode mode;
  };
  // The panel once the knobs' recompute has arrived.
  Status status() {
    const gauges::PanelData p = panel();
    return {p.readings.kollsman_hpa, p.readings.ai_caged, p.mode};
  }
  gauges::PanelData panel() {
    settle();
    return gauges::panel_data_at(*app_.replay.session->instruments, app_.replay.clock.time());
  }
  RealReadings readings(double t_s) {
    settle();
    return app_.replay.session->instruments->readings_at(t_s);
  }

  ScopedEnv driver_{"SDL_VIDEODRIVER", "dummy"};
  ScopedEnv scale_{"GYROPANEL_UI_SCALE", "1"};
  test::TempDir state_tmp_{"knobs-state"};
  ScopedEnv state_{"XDG_STATE_HOME", state_tmp_.path().string()};
  test::TempDir tmp_{"knobs"};
  Cockpit app_;
  FrameLoop loop_;
  std::vector<double> frame_ms_;  // the window's frame timer, frame by frame
};

TEST_F(CockpitKnobs, TheWheelOverTheAltimeterTurnsItsKollsmanKnobAndTheKeysToo) {
  const double before_hpa = std::round(status().kollsman_hpa);
  wheel_over(gauges::InstrumentId::Altimeter, 3);
  EXPECT_DOUBLE_EQ(status().kollsman_hpa, before_hpa + 3);
  EXPECT_EQ(app_.editor_pane.status, "Altimeter set to " + std::to_string(int(before_hpa + 3)) + " hPa");
  key(SDLK_LEFTBRACKET);
  EXPECT_DOUBLE_EQ(status().kollsman_hpa, before_hpa + 2);
  // One action at this time (the later turn replaced the earlier), kept by the editor too.
  ASSERT_EQ(app_.replay.session->instruments->pilot_actions().size(), 1u);
  ASSERT_EQ(app_.editor_pane.editor->instrument_setup().actions.size(), 1u);
  EXPECT_DOUBLE_EQ(app_.editor_pane.editor->instrument_setup().actions[0].value, before_hpa + 2);
  // Before the turn the altimeter still had its old setting.
  EXPECT_DOUBLE_EQ(std::round(readings(kAt - 10.0).kollsman_hpa), before_hpa);

  // An edit of the table simulates again: the knob stays where it was turned.
  const auto old = app_.replay.session->trajectory;
  ASSERT_TRUE(app_.editor_pane.editor->set_cell(1, 1, "110"));
  ASSERT_TRUE(frames_until([&] { return app_.replay.session->trajectory != old; }));
  EXPECT_DOUBLE_EQ(status().kollsman_hpa, before_hpa + 2);
}

TEST_F(CockpitKnobs, TheWheelStopsAtTheEndOfTheSettingWindow) {
  wheel_over(gauges::InstrumentId::Altimeter, 200);
  EXPECT_DOUBLE_EQ(status().kollsman_hpa, 1050.0);
  wheel_over(gauges::InstrumentId::Altimeter, -400);
  EXPECT_DOUBLE_EQ(status().kollsman_hpa, 948.0);
}

TEST_F(CockpitKnobs, TheWheelElsewhereTurnsNothing) {
  wheel_over(gauges::InstrumentId::Airspeed, 2);
  EXPECT_TRUE(app_.replay.session->instruments->pilot_actions().empty());
}

TEST_F(CockpitKnobs, TheCageKeyCagesAndUncagesTheAttitudeIndicator) {
  ASSERT_FALSE(status().ai_caged);
  key(SDLK_c);
  EXPECT_TRUE(status().ai_caged);
  EXPECT_TRUE(readings(kAt + 30.0).ai_caged);  // it stays caged
  app_.replay.clock.seek(kAt + 30.0);
  key(SDLK_c);
  EXPECT_FALSE(status().ai_caged);
  EXPECT_TRUE(readings(kAt + 10.0).ai_caged);
}

TEST_F(CockpitKnobs, TheHeadingIndicatorTurnsWithTheWheelAndIsSetToTheCompassWithH) {
  const double before_deg = readings(kAt).heading_ind_deg;
  wheel_over(gauges::InstrumentId::HeadingIndicator, 5);
  // Set at the instruments' step before kAt: the gyro drifts a little over the rest of it.
  EXPECT_NEAR(std::remainder(readings(kAt).heading_ind_deg - before_deg - 5.0, 360.0), 0.0, 0.01);
  key(SDLK_h);
  EXPECT_NEAR(std::remainder(readings(kAt).heading_ind_deg - readings(kAt).compass_ind_deg, 360.0), 0.0, 0.05);
}

TEST_F(CockpitKnobs, TheModeKeySwitchesTheInstrumentsAfterTheResimulation) {
  ASSERT_EQ(status().mode, InstrumentMode::Real);
  key(SDLK_i);
  ASSERT_TRUE(frames_until([&] { return status().mode == InstrumentMode::Ideal; }));
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), kAt);  // the replay kept its place
  key(SDLK_i);
  ASSERT_TRUE(frames_until([&] { return status().mode == InstrumentMode::Real; }));
}

TEST_F(CockpitKnobs, FailVacuumNowWritesAFailLineIntoTheTableAndUndoTakesItOut) {
  const std::string original = app_.editor_pane.editor->doc().serialize();
  const auto old = app_.replay.session->trajectory;
  app_.fail_now(FailureKind::Vacuum);  // Instructor > Fail vacuum now
  const std::string text = app_.editor_pane.editor->doc().serialize();
  const std::size_t line = text.find("#! fail = vacuum@600\n");
  ASSERT_NE(line, std::string::npos) << text;
  EXPECT_LT(line, text.find("maneuver,"));  // above the header
  EXPECT_TRUE(app_.editor_pane.editor->dirty());
  ASSERT_TRUE(frames_until([&] { return app_.replay.session->trajectory != old; }));
  EXPECT_EQ(readings(kAt + 1.0).failures, failure_bit(FailureKind::Vacuum));
  EXPECT_EQ(readings(kAt - 1.0).failures, 0u);

  app_.fail_now(FailureKind::Pitot);
  app_.clear_failures();
  EXPECT_EQ(app_.editor_pane.editor->doc().settings().environment.failures.size(), 0u);
  key(SDLK_z, KMOD_LCTRL);  // the clearing
  key(SDLK_z, KMOD_LCTRL);  // pitot
  key(SDLK_z, KMOD_LCTRL);  // vacuum
  EXPECT_EQ(app_.editor_pane.editor->doc().serialize(), original);
  EXPECT_FALSE(app_.editor_pane.editor->dirty());
}

TEST_F(CockpitKnobs, TheFlightSettingsTabShowsTheTablesFailures) {
  app_.fail_now(FailureKind::Static);
  app_.prefs.settings.show_side_pane = true;
  app_.pane_tab_request = "Flight settings";
  frames(3);
  EXPECT_EQ(app_.prefs.settings.side_pane_tab, "Flight settings");
  const std::vector<Failure>& f = app_.editor_pane.editor->doc().settings().environment.failures;
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, FailureKind::Static);
  EXPECT_DOUBLE_EQ(f[0].from_s, 600.0);
}

TEST_F(CockpitKnobs, AKnobLeavesThePanelsInstrumentsAsTheyAreUntilTheWorkerHasRecomputedThem) {
  const auto before = app_.replay.session->instruments;
  app_.turn_kollsman(2);  // no frame yet: whatever the UI thread did, it did here
  EXPECT_TRUE(app_.replay.recompute.pending());
  EXPECT_EQ(app_.replay.session->instruments, before);
  EXPECT_TRUE(before->pilot_actions().empty());  // not stepped again on this thread
  settle();
  EXPECT_NE(app_.replay.session->instruments, before);
  EXPECT_EQ(app_.replay.session->instruments->pilot_actions().size(), 1u);
  EXPECT_NE(app_.replay.instruments_stepped_on, std::thread::id());
  EXPECT_NE(app_.replay.instruments_stepped_on, std::this_thread::get_id());
}

TEST_F(CockpitKnobs, QuickTurnsBeforeTheRecomputeArrivesCountEveryNotch) {
  const double before_hpa = std::round(status().kollsman_hpa);
  const bool caged = status().ai_caged;
  for (int i = 0; i < 5; ++i) app_.turn_kollsman(1);  // within one frame
  app_.toggle_attitude_cage();                        // caged, and at once uncaged again
  app_.toggle_attitude_cage();
  EXPECT_EQ(app_.editor_pane.status, "Attitude indicator uncaged");
  EXPECT_DOUBLE_EQ(status().kollsman_hpa, before_hpa + 5);
  EXPECT_EQ(status().ai_caged, caged);
}

TEST_F(CockpitKnobs, QuickHeadingTurnsGiveTheSameActionsAsTurnsOneAtATime) {
  // What turning one notch at a time, each on the instruments of the last, gives.
  RealInstruments one_at_a_time = *app_.replay.session->instruments;
  std::vector<PilotAction> expected;
  for (int i = 0; i < 3; ++i) {
    const double deg = std::fmod(one_at_a_time.readings_at(kAt).heading_ind_deg + 1 + 360.0, 360.0);
    expected = {{kAt, PilotAction::Kind::SetHeadingIndicator, deg}};
    one_at_a_time.set_pilot_actions(expected);
  }
  app_.turn_kollsman(1);  // a recompute on its way: the heading turns wait for it
  for (int i = 0; i < 3; ++i) app_.turn_heading_indicator(1);
  EXPECT_EQ(app_.replay.heading_turns.size(), 3u);
  settle();
  const std::vector<PilotAction>& got = app_.replay.session->instruments->pilot_actions();
  ASSERT_EQ(got.size(), 2u);
  const PilotAction& heading = got[0].kind == PilotAction::Kind::SetHeadingIndicator ? got[0] : got[1];
  EXPECT_EQ(heading.value, expected[0].value);  // bit for bit
  EXPECT_EQ(readings(kAt + 60.0).heading_ind_deg, one_at_a_time.readings_at(kAt + 60.0).heading_ind_deg);
}

TEST_F(CockpitKnobs, AKnobTurnedWhileAnEditSimulatesStaysOnTheEditedFlight) {
  const double before_hpa = std::round(status().kollsman_hpa);
  const auto old = app_.replay.session->trajectory;
  ASSERT_TRUE(app_.editor_pane.editor->set_cell(1, 1, "110"));  // simulated without the knob
  app_.turn_kollsman(4);
  ASSERT_TRUE(frames_until([&] { return app_.replay.session->trajectory != old; }));
  EXPECT_DOUBLE_EQ(status().kollsman_hpa, before_hpa + 4);
}

// A 10-hour flight: after a knob the real instruments step again from its time to the end
// (about a third of a second from mid-flight), which once froze the window for every notch.
class CockpitKnobsOnATenHourFlight : public CockpitKnobs {
 protected:
  static constexpr double kMidFlight = 5.0 * 3600.0 + 0.04;

  void SetUp() override {
    const std::string path = (tmp_.path() / "ten_hours.csv").string();
    std::ofstream table(path);
    table << "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0,0\n1,150,300,20,5\n";
    for (int m = 2; m <= 11; ++m) table << m << ",160,0," << m * 30 << "," << (m == 11 ? 55 : 60) << "\n";
    table.close();
    open_at(path, kMidFlight);
  }
};

TEST_F(CockpitKnobsOnATenHourFlight, KnobsKeysAndAFailureLeaveTheRecomputeToTheWorker) {
  ASSERT_NEAR(app_.replay.session->duration_s(), 10.0 * 3600.0, 1.0);
  const auto first = app_.replay.session->instruments;
  loop_.worst_frame_ms = 0.0;
  frame_ms_.clear();
  wheel_over(gauges::InstrumentId::Altimeter, 1);
  EXPECT_EQ(app_.replay.session->instruments, first);                           // the notch's frame showed the old ones
  for (int i = 0; i < 19; ++i) wheel_over(gauges::InstrumentId::Altimeter, 1);  // a quick spin
  key(SDLK_c);
  key(SDLK_h);
  wheel_over(gauges::InstrumentId::HeadingIndicator, 3);
  settle();
  EXPECT_NE(app_.replay.instruments_stepped_on, std::this_thread::get_id());
  key(SDLK_i);  // the ideal instruments, simulated again, and back to the real ones
  ASSERT_TRUE(frames_until([&] { return status().mode == InstrumentMode::Ideal; }, 100000));
  key(SDLK_i);
  ASSERT_TRUE(frames_until([&] { return status().mode == InstrumentMode::Real; }, 100000));
  const auto old = app_.replay.session->trajectory;
  app_.fail_now(FailureKind::Vacuum);
  ASSERT_TRUE(frames_until([&] { return app_.replay.session->trajectory != old; }, 100000));
  settle();
  std::vector<double> sorted = frame_ms_;
  std::sort(sorted.begin(), sorted.end());
  std::printf(
      "[ measured ] 10-hour flight, 20 notches, C, H, 3 heading notches, I twice, a failure: %zu frames, "
      "median %.1f ms, worst %.1f ms; the slowest recompute, on the worker: %.0f ms\n",
      sorted.size(), sorted[sorted.size() / 2], loop_.worst_frame_ms, app_.replay.slowest_recompute_ms);

  // What the panel shows is what instruments built at once with the same actions show.
  const session::FlightSession& s = *app_.replay.session;
  EXPECT_EQ(s.instruments->pilot_actions().size(), 3u);
  const auto direct = session::make_instruments(s.trajectory, app_.editor_pane.editor->instrument_setup());
  for (double t : {kMidFlight - 100.0, kMidFlight, kMidFlight + 0.5, kMidFlight + 3600.0, 36000.0}) {
    const RealReadings a = s.instruments->readings_at(t), b = direct->evaluate_at(t);
    EXPECT_EQ(a.kollsman_hpa, b.kollsman_hpa) << t;
    EXPECT_EQ(a.altimeter_ft, b.altimeter_ft) << t;
    EXPECT_EQ(a.heading_ind_deg, b.heading_ind_deg) << t;
    EXPECT_EQ(a.ai_roll_deg, b.ai_roll_deg) << t;
    EXPECT_EQ(a.ai_caged, b.ai_caged) << t;
  }
  EXPECT_DOUBLE_EQ(s.instruments->readings_at(kMidFlight).kollsman_hpa,
                   std::round(first->readings_at(kMidFlight).kollsman_hpa) + 20);
}

}  // namespace
}  // namespace gyropanel::window
