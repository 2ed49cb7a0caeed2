// A lesson's panel drawn headless: its covers over their dials between from..to, the digital
// read-outs off, the real instruments' windows kept; and `render LESSON.toml` as a person runs it.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>

#include "gyropanel/cli/lesson_inputs.hpp"
#include "gyropanel/render/lesson_panel.hpp"
#include "gyropanel/render/panel_painter.hpp"
#include "gyropanel/session/flight_session.hpp"
#include "support/probe_support.hpp"
#include "support/run_process.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::test {
namespace {

using gauges::InstrumentId;
using render::Image;

// The attitude indicator covered from 1:00 to 2:00 of the standard-rate turn's flight (the
// climb: wings level, nose up).
std::string write_lesson(const TempDir& dir) {
  const std::string path = dir / "covered.toml";
  std::ofstream(path, std::ios::binary) << "title = \"Covered\"\nflight = \"" << flight_path("standard-rate-360.csv")
                                        << "\"\n[[cover]]\ninstruments = [\"attitude\"]\nfrom = \"1:00\"\n"
                                           "to = \"2:00\"\n[[question]]\nat = \"1:30\"\nkind = \"reading\"\n"
                                           "instrument = \"altimeter\"\n";
  return path;
}

// The panel (or one instrument) of the lesson at t, as render draws it; with as_lesson off,
// the same flight's panel as a table's.
Image render_lesson(const std::string& lesson_path, double t_s, std::optional<InstrumentId> one, bool as_lesson = true,
                    int w = 400, int h = 400) {
  std::optional<cli::FlightInputs> read = cli::load_flight_or_lesson(lesson_path, "");
  EXPECT_TRUE(read && read->lesson);
  if (!read || !read->lesson) return {};
  std::string error;
  auto session = session::make_session(std::move(read->inputs.plan), std::move(read->inputs.profile), SimOptions{},
                                       read->lesson->flight_path, &error, {read->lesson->mode, {}, {}});
  EXPECT_TRUE(session) << error;
  if (!session) return {};
  gauges::PanelData data = gauges::panel_data_at(*session->instruments, t_s);
  if (as_lesson) render::apply_lesson_panel(data, *read->lesson, t_s);
  const ImVec2 max{float(w), float(h)};
  const int tanks = int(session->profile().tanks.size());
  const gauges::PanelLayout layout =
      one ? gauges::layout_single(*one, ImVec2(0, 0), max, tanks) : gauges::layout_panel(ImVec2(0, 0), max, tanks);
  render::OffscreenRenderer r(w, h);
  r.render(layout, data, gauges::UnitSystem::Aviation, &session->profile());
  return r.read();
}

bool near(int a, int b) { return std::abs(a - b) <= 10; }
bool is_cover(Image::Rgb p) { return near(p.r, 196) && near(p.g, 78) && near(p.b, 40); }
// The attitude sphere's own sky and ground (the cover's rubber is near the ground's hue).
bool is_sky_colour(Image::Rgb p) { return near(p.r, 40) && near(p.g, 120) && near(p.b, 215); }
bool is_ground_colour(Image::Rgb p) { return near(p.r, 140) && near(p.g, 90) && near(p.b, 40); }
bool is_readout(Image::Rgb p) { return p.r > 235 && p.g > 200 && p.g < 240 && p.b > 90 && p.b < 150; }

// Pixels of a kind in a disc of the given radius round (cx, cy), and the disc's pixel count.
std::pair<int, int> count_in_disc(const Image& img, float cx, float cy, float r, bool (*pred)(Image::Rgb)) {
  int hits = 0, all = 0;
  for (int y = int(cy - r); y <= int(cy + r); ++y)
    for (int x = int(cx - r); x <= int(cx + r); ++x) {
      if ((float(x) - cx) * (float(x) - cx) + (float(y) - cy) * (float(y) - cy) > r * r) continue;
      ++all;
      hits += pred(img.at(x, y)) ? 1 : 0;
    }
  return {hits, all};
}

int count_in_box(const Image& img, ImVec2 min, ImVec2 max, bool (*pred)(Image::Rgb)) {
  int n = 0;
  for (int y = int(min.y); y < int(max.y); ++y)
    for (int x = int(min.x); x < int(max.x); ++x) n += pred(img.at(x, y)) ? 1 : 0;
  return n;
}

TEST(LessonRender, ACoveredDialIsUnderItsCoverOnlyBetweenFromAndTo) {
  TempDir dir("lesson-render");
  const std::string lesson = write_lesson(dir);
  const Dial d = dial_of(InstrumentId::Attitude);
  const Image covered = render_lesson(lesson, 90.0, InstrumentId::Attitude);
  ASSERT_GT(covered.width, 0);
  // The cover hides the dial: most of its disc is the cover's rubber, no sky, no ground.
  const auto [cover_px, disc_px] = count_in_disc(covered, d.cx, d.cy, 0.9f * d.r, is_cover);
  EXPECT_GT(cover_px, disc_px * 8 / 10);
  EXPECT_EQ(count_in_disc(covered, d.cx, d.cy, 0.9f * d.r, is_sky_colour).first, 0);
  EXPECT_EQ(count_in_disc(covered, d.cx, d.cy, 0.9f * d.r, is_ground_colour).first, 0);
  // Before from and after to: the dial itself, its sphere a good part sky and a good part
  // ground, and no cover.
  const float rs = gauges::attitude_sphere_radius(d.r);
  for (double t_s : {30.0, 150.0}) {
    const Image open = render_lesson(lesson, t_s, InstrumentId::Attitude);
    const auto [sky_px, sphere_px] = count_in_disc(open, d.cx, d.cy, rs, is_sky_colour);
    EXPECT_EQ(count_in_disc(open, d.cx, d.cy, d.r, is_cover).first, 0) << t_s;
    EXPECT_GT(sky_px, sphere_px / 4) << t_s;
    EXPECT_GT(count_in_disc(open, d.cx, d.cy, rs, is_ground_colour).first, sphere_px / 4) << t_s;
  }
}

TEST(LessonRender, OnThePanelOnlyTheCoveredInstrumentIsCovered) {
  TempDir dir("lesson-render-panel");
  const int w = 1280, h = 800;
  const Image img = render_lesson(write_lesson(dir), 90.0, std::nullopt, true, w, h);
  ASSERT_GT(img.width, 0);
  const gauges::PanelLayout layout = gauges::layout_panel(ImVec2(0, 0), ImVec2(float(w), float(h)), 3);
  for (const gauges::Slot& s : layout.slots) {
    if (gauges::is_bar(s.id)) {
      EXPECT_EQ(count_in_box(img, s.min, s.max, is_cover), 0) << gauges::instrument_name(s.id);
      continue;
    }
    const auto [cover_px, disc_px] = count_in_disc(img, s.centre.x, s.centre.y, 0.9f * s.radius, is_cover);
    if (s.id == InstrumentId::Attitude)
      EXPECT_GT(cover_px, disc_px * 8 / 10);
    else
      EXPECT_EQ(cover_px, 0) << gauges::instrument_name(s.id);
  }
}

TEST(LessonRender, TheReadOutsAreOffAndTheWindowsStay) {
  TempDir dir("lesson-render-readouts");
  const std::string lesson = write_lesson(dir);
  const Dial d = dial_of(InstrumentId::Altimeter);
  // The altimeter's read-out box ("1640 ft") under the centre, and its Kollsman window at 3 o'clock.
  const ImVec2 readout_min(d.cx - 0.35f * d.r, d.cy + 0.34f * d.r), readout_max(d.cx + 0.35f * d.r, d.cy + 0.50f * d.r);
  const ImVec2 window_min(d.cx + 0.40f * d.r, d.cy - 0.06f * d.r), window_max(d.cx + 0.64f * d.r, d.cy + 0.06f * d.r);
  const Image table = render_lesson(lesson, 90.0, InstrumentId::Altimeter, false);
  const Image trainee = render_lesson(lesson, 90.0, InstrumentId::Altimeter);
  EXPECT_GT(count_in_box(table, readout_min, readout_max, is_readout), 30);
  EXPECT_EQ(count_in_box(trainee, readout_min, readout_max, is_readout), 0);
  EXPECT_GT(count_in_box(table, window_min, window_max, is_readout), 10);
  EXPECT_EQ(count_in_box(trainee, window_min, window_max, is_readout),
            count_in_box(table, window_min, window_max, is_readout));
}

TEST(LessonRender, ThePanelDataFlagsDrawACoverAndHideTheReadOuts) {
  gauges::PanelData plain, lesson;
  lesson.covered[std::size_t(InstrumentId::Airspeed)] = true;
  lesson.readouts = false;
  const Dial d = dial_of(InstrumentId::Airspeed);
  const Image a = render_instrument(InstrumentId::Airspeed, plain, 400);
  const Image b = render_instrument(InstrumentId::Airspeed, lesson, 400, "airspeed-covered");
  EXPECT_EQ(count_in_disc(a, d.cx, d.cy, d.r, is_cover).first, 0);
  const auto [cover_px, disc_px] = count_in_disc(b, d.cx, d.cy, 0.9f * d.r, is_cover);
  EXPECT_GT(cover_px, disc_px * 8 / 10);
  gauges::PanelData no_readouts;
  no_readouts.readouts = false;
  const Image c = render_instrument(InstrumentId::Airspeed, no_readouts, 400);
  const ImVec2 min(d.cx - 0.3f * d.r, d.cy + 0.35f * d.r), max(d.cx + 0.3f * d.r, d.cy + 0.49f * d.r);
  EXPECT_GT(count_in_box(a, min, max, is_readout), 30);
  EXPECT_EQ(count_in_box(c, min, max, is_readout), 0);
}

TEST(LessonRender, TheLessonsFailuresAreInForce) {
  TempDir dir("lesson-render-failure");
  const std::string lesson = dir / "failure.toml";
  std::ofstream(lesson, std::ios::binary) << "title = \"Power\"\nflight = \"" << flight_path("standard-rate-360.csv")
                                          << "\"\n[[fail]]\nsystem = \"electrical\"\nat = \"1:00\"\n";
  // The turn coordinator's OFF flag (render_probe_test's FlagProbe) once the power has gone.
  const Dial d = dial_of(InstrumentId::TurnSlip);
  const int x = int(d.cx - 0.53f * d.r), y = int(d.cy + 0.18f * d.r);
  EXPECT_FALSE(is_red(render_lesson(lesson, 30.0, InstrumentId::TurnSlip).at(x, y)));
  EXPECT_TRUE(is_red(render_lesson(lesson, 90.0, InstrumentId::TurnSlip).at(x, y)));
}

TEST(LessonRender, RenderOfALessonWritesItsPanelAndABadLessonIsALocatedError) {
  TempDir dir("lesson-render-command");
  const std::string lesson = write_lesson(dir);
  const std::string out = dir / "lesson.png";
  ProcessResult r = run_gyropanel("render " + quoted(lesson) + " --at 1:30 --out " + quoted(out) + " --size 640x400");
  ASSERT_EQ(r.exit_status, 0) << r.all();
  EXPECT_EQ(png_size(out), std::make_pair(640, 400));
  r = run_gyropanel("render " + quoted(lesson) + " --at 1:30 --instrument attitude --out " + quoted(out) +
                    " --size 200x200");
  ASSERT_EQ(r.exit_status, 0) << r.all();
  EXPECT_EQ(png_size(out), std::make_pair(200, 200));
  const std::string bad = dir / "bad.toml";
  std::ofstream(bad, std::ios::binary) << "title = \"t\"\nflight = \"nowhere.csv\"\n";
  const std::string never = dir / "never.png";
  r = run_gyropanel("render " + quoted(bad) + " --at 1:30 --out " + quoted(never));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("bad.toml:2:10: error: the lesson's flight "), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(never));
}

}  // namespace
}  // namespace gyropanel::test
