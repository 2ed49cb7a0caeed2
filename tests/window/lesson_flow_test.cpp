// A lesson in the cockpit window, through SDL's dummy video driver and the frame loop
// `gyropanel` runs: opened from the command line and by a drop, the replay paused at each
// question and held there (no peeking: scrub, keys, maneuver jumps), the answers, the debrief,
// the result file (the grade schema, the lesson's SHA-256 as sha256sum gives it), a results
// folder that cannot be written, the instructor's appended question and its undo, covers and
// read-outs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "gyropanel/lesson/json_reader.hpp"
#include "gyropanel/render/lesson_panel.hpp"
#include "gyropanel/window/cockpit_window.hpp"
#include "gyropanel/window/fly_mode.hpp"
#include "gyropanel/window/lesson_ui.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::window {
namespace {

namespace fs = std::filesystem;
using gauges::InstrumentId;
using test::ScopedEnv;

constexpr const char* kLesson = R"(title = "Window flow"
flight = "flight.csv"

[[fail]]
system = "vacuum"
at = "1:00"

[[cover]]
instruments = ["attitude"]
from = "1:30"

[[question]]
at = "1:20"
kind = "failed"
explain = "The gyros ran down together."

[[question]]
at = "2:30"
kind = "reading"
instrument = "altimeter"
tolerance = 50
)";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The digest as coreutils' sha256sum prints it: an oracle outside the program.
std::string sha256sum(const std::string& path) {
  std::string out;
  if (FILE* p = popen(("sha256sum '" + path + "'").c_str(), "r")) {
    char buf[128];
    if (std::fgets(buf, sizeof buf, p)) out = std::string(buf).substr(0, 64);
    pclose(p);
  }
  return out;
}

lesson::GivenAnswer text_answer(const char* word) {
  lesson::GivenAnswer g;
  g.type = lesson::GivenAnswer::Type::Text;
  g.text = word;
  return g;
}

class LessonWindow : public testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(test::flight_path("standard-rate-360.csv"), dir_ / "flight.csv");
    std::ofstream(lesson_, std::ios::binary) << kLesson;
    app_.prefs.settings_file = (dir_ / "config" / "gyropanel" / "settings.toml").string();
  }
  void TearDown() override {
    if (app_.display.window) close_window(app_, loop_);
    app_.editor_pane.editor.reset();
  }
  void open(const std::string& flight) {
    ASSERT_EQ(load_first_flight(app_, flight), 0);
    ASSERT_EQ(open_window(app_, loop_), 0) << SDL_GetError();
  }
  bool frames_until(const std::function<bool()>& done, int limit = 2000) {
    for (int i = 0; i < limit; ++i) {
      run_frame(app_, loop_);
      if (done()) return true;
    }
    return false;
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) run_frame(app_, loop_);
  }
  // To the next question, as fast as frames are drawn.
  bool play_to_question() {
    app_.replay.clock.set_as_fast_as_possible(true);
    app_.replay.clock.play();
    return frames_until([&] { return app_.lesson_pane.asking.has_value(); });
  }
  std::vector<std::string> results() const {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(data_.path() / "gyropanel" / "results", ec))
      out.push_back(e.path().string());
    return out;
  }

  ScopedEnv driver_{"SDL_VIDEODRIVER", "dummy"};
  ScopedEnv scale_{"GYROPANEL_UI_SCALE", "1"};
  test::TempDir state_tmp_{"lesson-window-state"};
  ScopedEnv state_{"XDG_STATE_HOME", state_tmp_.path().string()};
  test::TempDir data_{"lesson-window-data"};
  ScopedEnv data_env_{"XDG_DATA_HOME", data_.path().string()};
  test::TempDir tmp_{"lesson-window"};
  fs::path dir_ = tmp_.path();
  std::string lesson_ = (dir_ / "window-flow.toml").string();
  Cockpit app_;
  FrameLoop loop_;
};

TEST_F(LessonWindow, TheCommandLinesLessonFliesWithItsFailuresCoversAndNoReadouts) {
  open(lesson_);
  ASSERT_TRUE(app_.lesson_pane.run);
  EXPECT_EQ(app_.replay.session->source, "window-flow.toml");
  EXPECT_EQ(app_.replay.session->trajectory, app_.lesson_pane.run->key().flight.trajectory);
  frames(2);
  EXPECT_EQ(std::string(SDL_GetWindowTitle(app_.display.window)), "gyropanel - lesson: Window flow");
  app_.replay.clock.seek(75.0);  // before the first question, after the vacuum failure
  gauges::PanelData d = app_.panel_data();
  EXPECT_FALSE(d.readouts);
  EXPECT_TRUE(d.readings.failures) << "the lesson's [[fail]] is flown";
  EXPECT_FALSE(gauges::is_covered(d, InstrumentId::Attitude));  // covered from 1:30
}

TEST_F(LessonWindow, TheReplayPausesAtTheQuestionAndNothingGoesPastIt) {
  open(lesson_);
  ASSERT_TRUE(play_to_question());
  EXPECT_EQ(*app_.lesson_pane.asking, 0u);
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 80.0);
  EXPECT_FALSE(app_.replay.clock.playing());
  frames(3);  // the box is drawn, and stays
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 80.0);
  app_.replay.clock.seek(300.0);  // a scrub on the timeline
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 80.0);
  app_.apply(key_action(SDLK_RIGHT, KMOD_NONE));
  app_.apply(key_action(SDLK_END, KMOD_NONE));
  app_.apply(KeyAction{Action::JumpManeuver, 7});
  app_.replay.clock.step(50);
  app_.replay.clock.play();
  frames(5);
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 80.0);
  app_.replay.clock.seek(20.0);  // going back to look again is allowed
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 20.0);
  EXPECT_TRUE(play_to_question());
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 80.0);
}

// P (fly from here) is refused while a lesson runs: the live flight would show the panel
// uncovered and fly on past the unanswered question.
TEST_F(LessonWindow, FlyingIsRefusedWhileALessonRuns) {
  open(lesson_);
  ASSERT_TRUE(play_to_question());
  start_flying(app_, false);
  start_flying(app_, true);
  EXPECT_FALSE(app_.fly.active());
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 80.0);
  EXPECT_TRUE(app_.lesson_pane.run);
}

// Clicks on the replay bar's timeline (a scrub's first frame), with the mouse as SDL gives it.
TEST_F(LessonWindow, AScrubOfTheTimelinePastTheQuestionStopsAtIt) {
  open(lesson_);
  ASSERT_TRUE(play_to_question());
  int ww = 0, wh = 0;
  SDL_GetWindowSize(app_.display.window, &ww, &wh);
  const ImGuiStyle& st = ImGui::GetStyle();
  const float y = float(wh) - app_.controls_height() + st.WindowPadding.y + app_.display.ui_px();  // on the timeline
  // One frame after each event: the time a press leaves is the one the panel is drawn at.
  const auto mouse = [&](Uint32 type, float x) {
    SDL_Event e{};
    e.type = type;
    if (type == SDL_MOUSEMOTION) {
      e.motion.x = int(x);
      e.motion.y = int(y);
      e.motion.windowID = SDL_GetWindowID(app_.display.window);
    } else {
      e.button.button = SDL_BUTTON_LEFT;
      e.button.state = type == SDL_MOUSEBUTTONDOWN ? SDL_PRESSED : SDL_RELEASED;
      e.button.x = int(x);
      e.button.y = int(y);
      e.button.windowID = SDL_GetWindowID(app_.display.window);
    }
    ASSERT_EQ(SDL_PushEvent(&e), 1);
    frames(1);
  };
  const auto click = [&](float x) {
    mouse(SDL_MOUSEMOTION, x);
    mouse(SDL_MOUSEMOTION, x);
    mouse(SDL_MOUSEBUTTONDOWN, x);
    const double t = app_.replay.clock.time();
    mouse(SDL_MOUSEBUTTONUP, x);
    return t;
  };
  const double back = click(40.0f);  // near the start, before the question: the replay goes back there
  EXPECT_LT(back, 60.0) << "the click did not land on the timeline";
  EXPECT_GT(back, 0.0);
  EXPECT_DOUBLE_EQ(click(float(ww) - 20.0f), 80.0);  // near the end: held at the question
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 80.0);
  EXPECT_EQ(app_.lesson_pane.asking, 0u);
}

TEST_F(LessonWindow, AnsweredTheDebriefAndTheResultFile) {
  open(lesson_);
  ASSERT_TRUE(play_to_question());
  EXPECT_FALSE(app_.answer_question(text_answer("hydraulic")));  // not one of the buttons
  ASSERT_TRUE(app_.answer_question(text_answer("vacuum")));
  ASSERT_TRUE(play_to_question());
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 150.0);
  EXPECT_TRUE(gauges::is_covered(app_.panel_data(), InstrumentId::Attitude));
  lesson::GivenAnswer reading;
  reading.number = 0.0;  // far off: wrong
  ASSERT_TRUE(app_.answer_question(reading));
  ASSERT_TRUE(frames_until([&] { return app_.lesson_pane.debrief; }));
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), app_.replay.clock.duration());
  frames(2);
  const std::vector<std::string> files = results();
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(app_.lesson_pane.result_path, files[0]);
  EXPECT_EQ(fs::path(files[0]).filename().string().rfind("window-flow-", 0), 0u) << files[0];
  lesson::json::ParseError e;
  const std::optional<lesson::json::Value> doc = lesson::json::parse(read_text(files[0]), e);
  ASSERT_TRUE(doc) << e.message;
  EXPECT_EQ(doc->member("title")->string, "Window flow");
  EXPECT_EQ(doc->member("score")->number, 1.0);
  EXPECT_EQ(doc->member("max")->number, 2.0);
  EXPECT_EQ(doc->member("lesson_sha256")->string, sha256sum(lesson_));
  EXPECT_EQ(doc->member("date")->string.size(), std::string("2026-12-21T21:30:05Z").size());
  EXPECT_GE(doc->member("time_taken_s")->number, 0.0);
  EXPECT_EQ(doc->member("questions")->items.at(0).member("given")->string, "vacuum");
  // A click on a question in the debrief: the panel at its moment, uncovered, with read-outs.
  app_.review_question(1);
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 150.0);
  const gauges::PanelData d = app_.panel_data();
  EXPECT_TRUE(d.readouts);
  EXPECT_FALSE(gauges::is_covered(d, InstrumentId::Attitude));
  frames(2);
}

// Every kind's box and debrief row drawn, each answered as its widgets answer.
TEST_F(LessonWindow, EveryKindIsAskedAndDebriefed) {
  std::ofstream(lesson_, std::ios::binary) << R"(title = "Kinds"
flight = "flight.csv"

[[question]]
at = "0:10"
kind = "attitude"

[[question]]
at = "0:20"
kind = "choice"
choices = ["one", "two", "three"]
answer = 3

[[question]]
at = "0:30"
kind = "predict"
when = "1:00"
instrument = "heading-indicator"
)";
  open(lesson_);
  ASSERT_TRUE(play_to_question());
  frames(3);
  lesson::GivenAnswer attitude;
  attitude.type = lesson::GivenAnswer::Type::Words;
  attitude.words = {"level", "wings-level"};  // on the runway
  ASSERT_TRUE(app_.answer_question(attitude));
  ASSERT_TRUE(play_to_question());
  frames(3);
  lesson::GivenAnswer choice;
  choice.number = 3;
  ASSERT_TRUE(app_.answer_question(choice));
  ASSERT_TRUE(play_to_question());
  EXPECT_DOUBLE_EQ(app_.replay.clock.time(), 30.0);
  frames(3);
  lesson::GivenAnswer heading;
  heading.number = app_.lesson_pane.run->key().answers[2].value + 359.0;  // 1 degree off, across north
  ASSERT_TRUE(app_.answer_question(heading));
  ASSERT_TRUE(frames_until([&] { return app_.lesson_pane.debrief; }));
  frames(3);
  const lesson::Grade g = app_.lesson_pane.run->grade();
  EXPECT_TRUE(g.questions[0].correct);
  EXPECT_TRUE(g.questions[1].correct);
  EXPECT_TRUE(g.questions[2].correct);
}

TEST_F(LessonWindow, AResultThatCannotBeWrittenSaysSoAndOffersAnotherPlace) {
  std::ofstream(data_.path() / "gyropanel") << "a file where the folder would go";
  open(lesson_);
  for (const char* word : {"vacuum"}) {
    ASSERT_TRUE(play_to_question());
    ASSERT_TRUE(app_.answer_question(text_answer(word)));
  }
  ASSERT_TRUE(play_to_question());
  lesson::GivenAnswer reading;
  ASSERT_TRUE(app_.answer_question(reading));
  ASSERT_TRUE(frames_until([&] { return app_.lesson_pane.debrief; }));
  EXPECT_TRUE(app_.lesson_pane.result_path.empty());
  EXPECT_NE(app_.lesson_pane.save_box.error.find("could not be saved"), std::string::npos);
  frames(3);  // the box is up
  const std::string elsewhere = (dir_ / "mine.json").string();
  ASSERT_TRUE(app_.save_result_to(elsewhere));
  EXPECT_EQ(app_.lesson_pane.result_path, elsewhere);
  EXPECT_NE(read_text(elsewhere).find("\"lesson_sha256\": \"" + sha256sum(lesson_) + "\""), std::string::npos);
  EXPECT_FALSE(app_.save_result_to(elsewhere));  // never over a file
}

TEST_F(LessonWindow, ADroppedLessonOpensAndAnotherFlightEndsIt) {
  open("");
  SDL_Event e{};
  e.type = SDL_DROPFILE;
  e.drop.file = SDL_strdup(lesson_.c_str());
  e.drop.windowID = SDL_GetWindowID(app_.display.window);
  ASSERT_EQ(SDL_PushEvent(&e), 1);
  ASSERT_TRUE(frames_until([&] { return app_.lesson_pane.run.has_value(); }, 10));
  EXPECT_EQ(app_.replay.session->source, "window-flow.toml");
  ASSERT_TRUE(app_.open_flight((dir_ / "flight.csv").string()));
  EXPECT_FALSE(app_.lesson_pane.run);
  EXPECT_FALSE(app_.replay.clock.limit());
  ASSERT_TRUE(frames_until([&] { return app_.replay.session->source == "flight.csv"; }, 600));
}

TEST_F(LessonWindow, AnAddedQuestionIsAppendedByteForByteAndCtrlZTakesItOut) {
  open(lesson_);
  app_.replay.clock.seek(62.0);
  session::NewQuestion q;
  q.at_s = 62.0;
  q.instrument = lesson::LessonInstrument{lesson::Dial::Vsi, lesson::Part::Main};
  ASSERT_TRUE(app_.add_question_here(q));
  const std::string after = read_text(lesson_);
  ASSERT_EQ(after.substr(0, std::string(kLesson).size()), kLesson);
  EXPECT_EQ(after.substr(std::string(kLesson).size()),
            "\n[[question]]\nat = \"1:02\"\nkind = \"reading\"\ninstrument = \"vsi\"\n");
  ASSERT_EQ(app_.lesson_pane.run->lesson().questions.size(), 3u);
  frames(2);
  EXPECT_EQ(app_.lesson_pane.asking, 2u);  // asked there and then
  app_.apply(key_action(SDLK_z, KMOD_CTRL));
  EXPECT_EQ(read_text(lesson_), kLesson);
  EXPECT_EQ(app_.lesson_pane.run->lesson().questions.size(), 2u);
  frames(2);
  EXPECT_FALSE(app_.lesson_pane.asking);
}

// Instructor > Add question here, as the dialog does it: opened at the replay's time with the
// replay paused, its refusals shown in it, a choice question written and confirmed with its
// key, asked in the running lesson, and Ctrl+Z after the dialog is closed.
TEST_F(LessonWindow, TheAddQuestionDialogWritesAChoiceQuestionAndCtrlZTakesItOut) {
  open(lesson_);
  frames(2);
  app_.replay.clock.seek(70.04);
  app_.ask_for_question(lesson::QuestionKind::Predict);
  EXPECT_FALSE(app_.replay.clock.playing());
  LessonPane::AuthorBox& box = app_.lesson_pane.author;
  EXPECT_DOUBLE_EQ(box.at_s, 70.0);
  EXPECT_EQ(box.when, "2:10");  // a minute on
  frames(3);
  EXPECT_TRUE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId));
  std::string why;
  const double duration_s = app_.lesson_pane.run->duration_s();
  box.when = "1:05";
  EXPECT_FALSE(question_of_box(box, duration_s, &why));
  EXPECT_NE(why.find("must be after"), std::string::npos) << why;
  box.when = "soon";
  EXPECT_FALSE(question_of_box(box, duration_s, &why));
  EXPECT_NE(why.find("is not a time"), std::string::npos) << why;
  box.when = "130";  // seconds, as the file takes them
  const std::optional<session::NewQuestion> predict = question_of_box(box, duration_s, &why);
  ASSERT_TRUE(predict) << why;
  EXPECT_EQ(predict->when_s, 130.0);
  box.kind = int(lesson::QuestionKind::Choice);
  box.ask = "Which gyro spins on air?";
  box.choices = {"the turn coordinator's", ""};
  box.points = "2";
  frames(2);  // the choice fields drawn
  EXPECT_FALSE(question_of_box(box, duration_s, &why));
  EXPECT_EQ(why, "Choice 2 is empty.");
  box.choices[1] = "the attitude indicator's";
  EXPECT_FALSE(question_of_box(box, duration_s, &why));
  EXPECT_EQ(why, "Mark the right choice.");
  box.right = 2;
  box.points = "two";
  EXPECT_FALSE(question_of_box(box, duration_s, &why));
  box.points = "2";
  const std::optional<session::NewQuestion> q = question_of_box(box, duration_s, &why);
  ASSERT_TRUE(q) << why;
  ASSERT_TRUE(app_.add_question_here(*q));
  EXPECT_EQ(read_text(lesson_),
            std::string(kLesson) +
                "\n[[question]]\nat = \"1:10\"\nkind = \"choice\"\nask = \"Which gyro spins on air?\"\n"
                "choices = [\"the turn coordinator's\", \"the attitude indicator's\"]\nanswer = 2\n"
                "points = 2\n");
  EXPECT_EQ(box.added, "Question 3 added at 1:10: the right answer is 2, \"the attitude indicator's\"");
  frames(3);  // the confirmation drawn; the question asked behind it
  EXPECT_EQ(app_.lesson_pane.asking, 2u);
  EXPECT_TRUE(ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) << "the confirmation stays up";
  EXPECT_TRUE(box.shown);
  SDL_Event esc{};
  esc.type = SDL_KEYDOWN;
  esc.key.keysym.sym = SDLK_ESCAPE;
  esc.key.keysym.scancode = SDL_SCANCODE_ESCAPE;
  esc.key.windowID = SDL_GetWindowID(app_.display.window);
  ASSERT_EQ(SDL_PushEvent(&esc), 1);
  ASSERT_TRUE(frames_until([] { return !ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId); }, 10));
  app_.apply(key_action(SDLK_z, KMOD_CTRL));
  EXPECT_EQ(read_text(lesson_), kLesson);
  EXPECT_EQ(app_.lesson_pane.run->lesson().questions.size(), 2u);
}

TEST_F(LessonWindow, TheInstructorCoversAnyReplayAndReadoutsSwitchOutsideLessons) {
  open("");
  frames(2);
  EXPECT_TRUE(app_.panel_data().readouts);
  app_.lesson_pane.readouts = false;  // View > Read-outs
  EXPECT_FALSE(app_.panel_data().readouts);
  const gauges::Slot* vsi = nullptr;
  for (const gauges::Slot& s : app_.display.panel_layout.slots)
    if (s.id == InstrumentId::Vsi) vsi = &s;
  ASSERT_TRUE(vsi);
  SDL_Event e{};
  e.type = SDL_MOUSEBUTTONDOWN;
  e.button.button = SDL_BUTTON_RIGHT;
  e.button.x = int(vsi->centre.x);
  e.button.y = int(vsi->centre.y);
  e.button.windowID = SDL_GetWindowID(app_.display.window);
  ASSERT_EQ(SDL_PushEvent(&e), 1);
  frames(2);
  EXPECT_TRUE(gauges::is_covered(app_.panel_data(), InstrumentId::Vsi));
  app_.toggle_cover(InstrumentId::Vsi);
  EXPECT_FALSE(gauges::is_covered(app_.panel_data(), InstrumentId::Vsi));
}

TEST(LessonBox, TheQuestionBoxLeavesTheAskedInstrumentClear) {
  const gauges::PanelLayout layout = gauges::layout_panel(ImVec2(0, 20), ImVec2(1400, 800), 3);
  const ImVec2 size(420, 130);
  for (const gauges::Slot& s : layout.slots) {
    const ImVec2 p = place_over_panel(layout, {s.id}, size);
    const bool apart =
        p.x + size.x <= s.box_min.x || p.x >= s.box_max.x || p.y + size.y <= s.box_min.y || p.y >= s.box_max.y;
    EXPECT_TRUE(apart) << gauges::instrument_name(s.id);
    EXPECT_GE(p.x, layout.min.x);
    EXPECT_LE(p.y + size.y, layout.max.y + 0.5f);
  }
}

TEST(LessonMenu, TheBundledLessonsAreListed) {
  ScopedEnv data("GYROPANEL_DATA_DIR", GYROPANEL_SOURCE_DIR);
  const std::vector<std::string> paths = bundled_lesson_paths();
  std::size_t on_disk = 0;
  for (const auto& e : fs::directory_iterator(fs::path(GYROPANEL_SOURCE_DIR) / "lessons"))
    on_disk += e.path().extension() == ".toml";
  EXPECT_EQ(paths.size(), on_disk);
  EXPECT_GE(paths.size(), 8u);
  EXPECT_TRUE(std::is_sorted(paths.begin(), paths.end()));
}

}  // namespace
}  // namespace gyropanel::window
