// `gyropanel render` as a person runs it: exit statuses, messages, the files it writes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "support/run_process.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::test {
namespace {

namespace fs = std::filesystem;

class RenderCommand : public ::testing::Test {
 protected:
  std::string flight1() const { return flight_path("flight1.csv"); }
  test::TempDir tmp_{"render"};
  std::string dir_ = tmp_.path().string();
};

TEST_F(RenderCommand, DrawsThePanelAtATimeWithoutADisplay) {
  const std::string out = dir_ + "/panel.png";
  const ProcessResult r = run_gyropanel("render " + flight1() + " --at 12:30 --out " + out + " --size 640x400");
  ASSERT_EQ(r.exit_status, 0) << r.all();
  EXPECT_EQ(png_size(out), std::make_pair(640, 400));
}

TEST_F(RenderCommand, OneInstrumentFillsTheImage) {
  for (const char* name : {"compass", "attitude", "turn-slip", "rpm", "altimeter", "vsi", "airspeed", "mach", "fuel",
                           "temperature", "pressure"}) {
    const std::string out = dir_ + "/" + name + ".png";
    const ProcessResult r =
        run_gyropanel("render " + flight1() + " --at 300 --instrument " + name + " --out " + out + " --size 200x200");
    ASSERT_EQ(r.exit_status, 0) << name << ": " << r.all();
    EXPECT_EQ(png_size(out), std::make_pair(200, 200)) << name;
  }
}

// RK4's final positions at these n_p agree to rounding: the view once looped for ever on them.
TEST_F(RenderCommand, AConvergenceStudyWhoseRowsAgreeToRoundingDraws) {
  const std::string out = dir_ + "/rk4.png";
  const ProcessResult r = run_gyropanel("render " + flight1() + " --view convergence --integrator rk4 " +
                                        "--steps-list 20000,40000,80000 --size 640x400 --out " + out);
  ASSERT_EQ(r.exit_status, 0) << r.all();
  EXPECT_EQ(png_size(out), std::make_pair(640, 400));
}

// The shared libraries a run of gyropanel loads, as the dynamic loader reports them.
std::string libraries_loaded_by(const std::string& args, const std::string& dir) {
  const std::string log = dir + "/ld.log";
  const std::string cmd = "LD_DEBUG=libs '" + exe_path() + "' " + args + " </dev/null >/dev/null 2>'" + log + "'";
  EXPECT_EQ(std::system(cmd.c_str()) == -1, false);
  return read_bytes(log);
}

// The headless commands never load SDL (nor the display and sound libraries behind it); the
// renderer does, from the module it loads when asked.
TEST_F(RenderCommand, OnlyTheCommandsThatDrawLoadSdl) {
  for (const std::string& args :
       std::vector<std::string>{"--version", "check " + flight1(), "simulate " + flight1(),
                                "trace " + flight1() + " --every 600", "converge " + flight1() + " --steps 1..30"}) {
    const std::string libs = libraries_loaded_by(args, dir_);
    ASSERT_NE(libs.find("libc.so"), std::string::npos) << args << ": no loader log";
    EXPECT_EQ(libs.find("libSDL2"), std::string::npos) << args;
    EXPECT_EQ(libs.find("gyropanel-gui"), std::string::npos) << args;
  }
  const std::string libs =
      libraries_loaded_by("render " + flight1() + " --at 60 --size 64x64 --out " + dir_ + "/p.png", dir_);
  EXPECT_NE(libs.find("gyropanel-gui.so"), std::string::npos);
  EXPECT_NE(libs.find("libSDL2"), std::string::npos);
}

TEST_F(RenderCommand, FramesMakeANumberedSequence) {
  const std::string out = dir_ + "/frames";
  const ProcessResult r = run_gyropanel("render " + flight1() + " --frames 0:20:5 --out " + out + "/ --size 160x100");
  ASSERT_EQ(r.exit_status, 0) << r.all();
  for (int i = 0; i < 5; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%05d.png", i);
    EXPECT_EQ(png_size(out + name), std::make_pair(160, 100)) << name;
  }
  EXPECT_FALSE(fs::exists(out + "/frame_00005.png"));
}

TEST_F(RenderCommand, BadTimeOrSizeIsAUsageError) {
  const std::string out = dir_ + "/x.png";
  ProcessResult r = run_gyropanel("render " + flight1() + " --at 1:75 --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.all().find("--at"), std::string::npos) << r.all();
  r = run_gyropanel("render " + flight1() + " --at 10 --size big --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.all().find("--size"), std::string::npos) << r.all();
  r = run_gyropanel("render " + flight1() + " --at 99:00 --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.all().find("past the end"), std::string::npos) << r.all();
  r = run_gyropanel("render " + flight1() + " --at 10 --instrument radar --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  r = run_gyropanel("render " + flight1() + " --out " + out);  // no time at all
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RenderCommand, BadTableGivesTheDiagnosticsAndStatus1) {
  const std::string table = dir_ + "/bad.csv";
  std::ofstream(table) << "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0,0\n1,abc,0,0,1\n";
  const ProcessResult r = run_gyropanel("render " + table + " --at 10 --out " + dir_ + "/x.png");
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.all().find("bad.csv:3"), std::string::npos) << r.all();
}

TEST_F(RenderCommand, NoDisplayGuiSaysSoAndExits2) {
  const ProcessResult r =
      run_gyropanel("--help >/dev/null; env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER " + exe_path());
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.all().find("no display available"), std::string::npos) << r.all();
  EXPECT_NE(r.all().find("render"), std::string::npos) << r.all();
}

}  // namespace
}  // namespace gyropanel::test
