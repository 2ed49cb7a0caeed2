// `gyropanel render` as a person runs it: exit statuses, messages, the files it writes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "test_support.hpp"

namespace gyropanel::test {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

Result run(const std::string& args) {
  Result r;
  const std::string cmd = exe_path() + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), int(buf.size()), p)) r.output += buf.data();
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// Width and height from a PNG's IHDR chunk.
std::pair<int, int> png_size(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char h[24] = {};
  f.read(reinterpret_cast<char*>(h), 24);
  if (!f || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return {0, 0};
  const auto be = [&](int i) { return (h[i] << 24) | (h[i + 1] << 16) | (h[i + 2] << 8) | h[i + 3]; };
  return {be(16), be(20)};
}

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/gyropanel-render-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string flight1() const { return flight_path("flight1.csv"); }
  std::string dir_;
};

TEST_F(RenderCommand, PanelAtATimeWithoutADisplay) {
  const std::string out = dir_ + "/panel.png";
  const Result r = run("render " + flight1() + " --at 12:30 --out " + out + " --size 640x400");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(png_size(out), std::make_pair(640, 400));
}

TEST_F(RenderCommand, OneInstrumentFillsTheImage) {
  for (const char* name : {"compass", "attitude", "turn-slip", "rpm", "altimeter", "vsi", "airspeed", "mach",
                           "fuel", "temperature", "pressure"}) {
    const std::string out = dir_ + "/" + name + ".png";
    const Result r = run("render " + flight1() + " --at 300 --instrument " + name + " --out " + out + " --size 200x200");
    ASSERT_EQ(r.status, 0) << name << ": " << r.output;
    EXPECT_EQ(png_size(out), std::make_pair(200, 200)) << name;
  }
}

TEST_F(RenderCommand, FramesMakeANumberedSequence) {
  const std::string out = dir_ + "/frames";
  const Result r = run("render " + flight1() + " --frames 0:20:5 --out " + out + "/ --size 160x100");
  ASSERT_EQ(r.status, 0) << r.output;
  for (int i = 0; i < 5; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%05d.png", i);
    EXPECT_EQ(png_size(out + name), std::make_pair(160, 100)) << name;
  }
  EXPECT_FALSE(fs::exists(out + "/frame_00005.png"));
}

TEST_F(RenderCommand, BadTimeOrSizeIsAUsageError) {
  const std::string out = dir_ + "/x.png";
  Result r = run("render " + flight1() + " --at 1:75 --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--at"), std::string::npos) << r.output;
  r = run("render " + flight1() + " --at 10 --size big --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
  r = run("render " + flight1() + " --at 99:00 --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("past the end"), std::string::npos) << r.output;
  r = run("render " + flight1() + " --at 10 --instrument radar --out " + out);
  EXPECT_EQ(r.status, 2);
  r = run("render " + flight1() + " --out " + out);  // no time at all
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RenderCommand, BadTableGivesTheDiagnosticsAndStatus1) {
  const std::string table = dir_ + "/bad.csv";
  std::ofstream(table) << "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0,0\n1,abc,0,0,1\n";
  const Result r = run("render " + table + " --at 10 --out " + dir_ + "/x.png");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("bad.csv:3"), std::string::npos) << r.output;
}

TEST_F(RenderCommand, NoDisplayGuiSaysSoAndExits2) {
  const Result r = run("--help >/dev/null; env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER " + exe_path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no display available"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("render"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace gyropanel::test
