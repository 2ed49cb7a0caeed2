// EditorSession::set_settings: the flight settings edited like a cell, one undo step that
// re-simulates with the new settings and undoes to the file's exact bytes.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <optional>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/session/editor_session.hpp"
#include "support/editor_session_fixture.hpp"
#include "support/test_support.hpp"

namespace gyropanel::session {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class EditorSessionSettings : public test::EditorSessionFixture {
 protected:
  EditorSessionSettings() : EditorSessionFixture("editor-settings", 200) {}
  static std::optional<SimResult> next_result(EditorSession& ed) { return wait_and_take(ed); }
};

TEST_F(EditorSessionSettings, NewSettingsAreOneUndoStepAndTheFlightFliesWithThem) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  ASSERT_TRUE(next_result(ed));
  const std::string original = test::read_bytes(flight_);

  FlightSettings s = ed.doc().settings();
  s.environment.qnh_hpa = 1002.0;
  s.environment.failures.push_back({FailureKind::Vacuum, 600.0});
  ASSERT_TRUE(ed.set_settings(s));
  EXPECT_FALSE(ed.set_settings(s));  // nothing changed
  EXPECT_TRUE(ed.dirty());
  EXPECT_EQ(ed.history().undo_label(), "Change flight settings");
  std::optional<SimResult> r = next_result(ed);
  ASSERT_TRUE(r && r->trajectory);
  EXPECT_EQ(r->tag, EditorSession::kEdit);
  EXPECT_DOUBLE_EQ(r->trajectory->plan().settings.environment.qnh_hpa, 1002.0);
  ASSERT_TRUE(r->instruments);
  EXPECT_EQ(r->instruments->readings_at(700.0).failures, failure_bit(FailureKind::Vacuum));

  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.doc().serialize(), original);
  EXPECT_FALSE(ed.dirty());
}

TEST_F(EditorSessionSettings, AnInvalidValueIsAnErrorAtItsLineAndTheFlightKeepsTheLastValidTable) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  ASSERT_TRUE(next_result(ed));
  FlightSettings s = ed.doc().settings();
  s.environment.qnh_hpa = 5000.0;
  ASSERT_TRUE(ed.set_settings(s));
  EXPECT_FALSE(ed.validation().ok);
  ASSERT_FALSE(ed.validation().diagnostics.empty());
  EXPECT_GT(ed.validation().diagnostics[0].diagnostic.line, 0);
  EXPECT_TRUE(ed.has_valid_plan());
}

TEST_F(EditorSessionSettings, ANewInstrumentModeSimulatesTheSameTableAgain) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  ASSERT_TRUE(next_result(ed));
  ed.set_instrument_mode(InstrumentMode::Ideal);
  std::optional<SimResult> r = next_result(ed);
  ASSERT_TRUE(r && r->instruments);
  EXPECT_EQ(r->tag, EditorSession::kEdit);  // the replay keeps its time
  EXPECT_EQ(r->instruments->mode(), InstrumentMode::Ideal);
  EXPECT_FALSE(ed.dirty());  // the table did not change
}

// The command line's --wind (the instruments' settings override) replaces the table's wind in
// every re-simulation, not only the first.
TEST_F(EditorSessionSettings, TheCommandLinesWindIsKeptAfterAnEdit) {
  EditorSession::Config c = config();
  c.instruments.settings.wind = std::vector<WindLayer>{{270, 20, std::nullopt}};
  EditorSession ed(c);
  ASSERT_TRUE(ed.open(flight_).ok);
  std::optional<SimResult> first = next_result(ed);
  ASSERT_TRUE(first && first->trajectory);
  EXPECT_EQ(first->trajectory->plan().settings.environment.wind, *c.instruments.settings.wind);
  FlightSettings s = ed.doc().settings();
  s.environment.qnh_hpa = 1002.0;
  s.environment.wind = {{90, 5, std::nullopt}};  // the file's own wind: the option still wins
  ASSERT_TRUE(ed.set_settings(s));
  std::optional<SimResult> r = next_result(ed);
  ASSERT_TRUE(r && r->trajectory);
  EXPECT_DOUBLE_EQ(r->trajectory->plan().settings.environment.qnh_hpa, 1002.0);
  EXPECT_EQ(r->trajectory->plan().settings.environment.wind, *c.instruments.settings.wind);
  EXPECT_NEAR(wind_from_deg(r->trajectory->state_at(60.0).wind), 270.0, 1e-9);
}

TEST_F(EditorSessionSettings, TheAircraftSettingFliesThatAircraftUnlessTheOptionGaveOne) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  ASSERT_TRUE(next_result(ed));
  const AircraftProfile* trainer = &ed.profile();
  EXPECT_TRUE(trainer->has_engine);
  FlightSettings s = ed.doc().settings();
  s.aircraft = "glider";
  ASSERT_TRUE(ed.set_settings(s));
  EXPECT_NE(ed.doc().serialize().find("#! aircraft = glider"), std::string::npos);
  std::optional<SimResult> r = next_result(ed);
  ASSERT_TRUE(r && r->trajectory);
  EXPECT_FALSE(r->trajectory->profile().has_engine);
  EXPECT_FALSE(ed.profile().has_engine);
  const AircraftProfile* glider = &ed.profile();
  ASSERT_TRUE(r->instruments);
  EXPECT_EQ(r->instruments->readings_at(600.0).rpm_ind, 0.0);
  // Back to the trainer and to the glider again: the same objects (the panel's faces are
  // cached by the profile's address).
  ASSERT_TRUE(ed.undo());
  ASSERT_TRUE(next_result(ed));
  EXPECT_EQ(&ed.profile(), trainer);
  ASSERT_TRUE(ed.redo());
  ASSERT_TRUE(next_result(ed));
  EXPECT_EQ(&ed.profile(), glider);

  // --aircraft wins over the table's setting.
  EditorSession::Config given = config();
  given.profile = *bundled_aircraft_profile("fast-trainer");
  given.profile_given = true;
  given.recovery_dir = (dir_ / "state" / "recovery2").string();
  EditorSession fast(given);
  ASSERT_TRUE(ed.save().ok);
  ASSERT_TRUE(fast.open(flight_).ok);
  std::optional<SimResult> f = next_result(fast);
  ASSERT_TRUE(f && f->trajectory);
  EXPECT_EQ(f->trajectory->profile().name, "Turboprop trainer");
}

}  // namespace
}  // namespace gyropanel::session
