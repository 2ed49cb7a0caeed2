#pragma once
// What the editor-session tests share: a copy of flight 1 in a fresh folder, and the editor's
// configuration over it (its recovery folder inside, the file watch polled every call).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/session/editor_session.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::test {

class EditorSessionFixture : public testing::Test {
 protected:
  EditorSessionFixture(std::string_view tag, int steps_per_maneuver) : tmp_(tag), steps_(steps_per_maneuver) {
    std::filesystem::copy_file(flight_path("flight1.csv"), flight_);
  }

  session::EditorSession::Config config() const {
    session::EditorSession::Config c;
    c.profile = default_aircraft_profile();
    c.sim.steps_per_maneuver = steps_;
    c.recovery_dir = (dir_ / "state" / "recovery").string();
    c.watch_interval = std::chrono::milliseconds(0);
    return c;
  }

  // Waits for the background simulation and takes its result, as the cockpit would. The limit
  // only stops a hang: 10 s was reached on a loaded 2-core machine under the sanitizers.
  static std::optional<session::SimResult> wait_and_take(session::EditorSession& ed) {
    EXPECT_TRUE(ed.wait_for_simulation(std::chrono::seconds(120)));
    return ed.take_result();
  }

  TempDir tmp_;
  std::filesystem::path dir_ = tmp_.path();
  std::string flight_ = (dir_ / "flight1.csv").string();

 private:
  int steps_;
};

}  // namespace gyropanel::test
