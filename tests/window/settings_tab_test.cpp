// The Flight settings tab marks a box whose value the table's check finds wrong, and says so
// under it in the tab's words (the setting's key), not the command line's (--kollsman).
#include <gtest/gtest.h>

#include <string>

#include "gyropanel/window/editor_panel.hpp"
#include "support/temp_dir.hpp"

namespace gyropanel::window {
namespace {

constexpr const char* kTable = "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0,0\n1,100,0,0,2\n";

class SettingsTab : public testing::Test {
 protected:
  EditorSession& open(const std::string& settings) {
    EditorSession::Config config;
    config.profile = default_aircraft_profile();
    config.recovery_dir = tmp_.path().string();
    editor_ = std::make_unique<EditorSession>(std::move(config));
    editor_->new_from_text(settings + kTable, "settings.csv");
    return *editor_;
  }

  test::TempDir tmp_{"settings-tab"};
  std::unique_ptr<EditorSession> editor_;
};

TEST_F(SettingsTab, AnOutOfRangeValueMarksItsBoxAndNamesTheSettingsKey) {
  EditorSession& ed = open("#! qnh_hpa = 1002\n#! kollsman_hpa = 2000\n");
  const std::optional<SettingProblem> p = setting_problem(ed, SettingKey::Kollsman);
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->error);
  EXPECT_EQ(p->message, "kollsman_hpa: altimeter setting 2000 hPa is outside 948 .. 1050 hPa");
  EXPECT_FALSE(setting_problem(ed, SettingKey::Qnh));     // the box next to it is fine
  EXPECT_FALSE(setting_problem(ed, SettingKey::IsaDev));  // not written at all
}

TEST_F(SettingsTab, AWarningSaysWhichBoxToFillInsteadOfWhichOption) {
  EditorSession& ed = open("#! qnh_hpa = 1080\n");
  const std::optional<SettingProblem> p = setting_problem(ed, SettingKey::Qnh);
  ASSERT_TRUE(p);
  EXPECT_FALSE(p->error);
  EXPECT_EQ(p->message.rfind("qnh_hpa: QNH 1080 hPa is outside", 0), 0u) << p->message;
  EXPECT_EQ(p->message.find("--"), std::string::npos) << p->message;
  EXPECT_NE(p->message.find("(the kollsman_hpa box)"), std::string::npos) << p->message;
}

TEST_F(SettingsTab, AnUnknownAircraftMarksItsBoxAndKeepsWhatWasTyped) {
  EditorSession& ed = open("#! aircraft = gldier\n");
  const std::optional<SettingProblem> p = setting_problem(ed, SettingKey::Aircraft);
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->error);
  EXPECT_NE(p->message.find("aircraft: unknown aircraft 'gldier'"), std::string::npos) << p->message;
  EXPECT_NE(p->message.find("did you mean glider?"), std::string::npos) << p->message;
  EXPECT_EQ(setting_values(ed.doc().settings(), SettingKey::Aircraft), std::vector<std::string>{"gldier"});
  EXPECT_FALSE(setting_problem(open("#! aircraft = glider\n"), SettingKey::Aircraft));
}

TEST(SettingsTabWords, LeaveAMessageWithoutTheCommandLinesWordsAsItIs) {
  EXPECT_EQ(in_tab_words("latitude 95 deg is outside -90 .. 90 deg"), "latitude 95 deg is outside -90 .. 90 deg");
  EXPECT_EQ(in_tab_words("give it (--kollsman, or kollsman_hpa in the file); then"),
            "give it (the kollsman_hpa box); then");
}

}  // namespace
}  // namespace gyropanel::window
