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

}  // namespace
}  // namespace gyropanel::session
