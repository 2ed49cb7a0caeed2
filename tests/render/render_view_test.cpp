// `gyropanel render --view`: exit statuses and files as a person runs it, and pixel probes on
// the views drawn the same way in-process (the path in its plot, the replay cursor's column).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "gyropanel/interop/recorded_track.hpp"
#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/convergence.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "gyropanel/render/analysis_views.hpp"
#include "gyropanel/render/panel_painter.hpp"
#include "support/run_process.hpp"
#include "support/temp_dir.hpp"
#include "support/test_support.hpp"

namespace gyropanel::render {
namespace {

namespace fs = std::filesystem;
using test::png_size;
using test::ProcessResult;
using test::run_gyropanel;

class RenderView : public ::testing::Test {
 protected:
  std::string flight1() const { return test::flight_path("flight1.csv"); }
  test::TempDir tmp_{"render-view"};
  std::string dir_ = tmp_.path().string();
};

TEST_F(RenderView, EveryViewWritesAPngOfTheAskedSize) {
  for (const char* view : {"path", "speed", "displacement", "convergence"}) {
    const std::string out = dir_ + "/" + view + ".png";
    const ProcessResult r =
        run_gyropanel("render " + flight1() + " --view " + view + " --at 20:00 --size 800x500 --out " + out +
                      (std::string(view) == "convergence" ? " --steps-list 1:3000:40" : ""));
    ASSERT_EQ(r.exit_status, 0) << view << ": " << r.all();
    EXPECT_EQ(png_size(out), std::make_pair(800, 500)) << view;
    EXPECT_NE(r.all().find(view), std::string::npos) << r.all();
  }
  // Without --at: no cursor, still a picture.
  const ProcessResult r =
      run_gyropanel("render " + flight1() + " --view speed --out " + dir_ + "/nocursor.png --size 320x200");
  ASSERT_EQ(r.exit_status, 0) << r.all();
  EXPECT_EQ(png_size(dir_ + "/nocursor.png"), std::make_pair(320, 200));
}

TEST_F(RenderView, UsageErrorsExit2AndWriteNothing) {
  const std::string out = dir_ + "/x.png";
  ProcessResult r = run_gyropanel("render " + flight1() + " --view radar --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.all().find("path, speed, displacement, convergence"), std::string::npos) << r.all();
  r = run_gyropanel("render " + flight1() + " --view path --instrument compass --at 10 --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.all().find("--instrument"), std::string::npos) << r.all();
  r = run_gyropanel("render " + flight1() + " --view speed --frames 0:10:5 --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  r = run_gyropanel("render " + flight1() + " --view speed --at 99:00 --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.all().find("past the end"), std::string::npos) << r.all();
  r = run_gyropanel("render " + flight1() + " --view speed --steps-list 1:10:3 --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.all().find("--steps-list"), std::string::npos) << r.all();
  r = run_gyropanel("render " + flight1() + " --view convergence --steps-list banana --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  r = run_gyropanel("render " + flight1() + " --view path --size 10x10 --out " + out);
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RenderView, ABadTableOrAnUnwritableFileExit1) {
  const std::string table = dir_ + "/bad.csv";
  std::ofstream(table) << "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0,0\n1,abc,0,0,1\n";
  ProcessResult r = run_gyropanel("render " + table + " --view path --out " + dir_ + "/x.png");
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.all().find("bad.csv:3"), std::string::npos) << r.all();
  r = run_gyropanel("render " + flight1() + " --view path --out " + dir_ + "/no/such/dir/x.png");
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.all().find("cannot write"), std::string::npos) << r.all();
}

// ---------------------------------------------------------------- pixels, in-process

struct Flight {
  std::shared_ptr<const Trajectory> trajectory;
  ViewData data;
};

Flight flight(const std::string& name, int steps = 2000) {
  TableReadResult t = read_table_file(test::flight_path(name));
  EXPECT_TRUE(t.plan);
  t.plan->name = name;
  auto traj = std::make_shared<const Trajectory>(*t.plan, default_aircraft_profile(), SimOptions{steps});
  return {traj, make_view_data(*traj)};
}

// Renders a view as `render --view` does; `probe` runs inside the frame with the same style.
Image render(AnalysisView view, const Flight& f, std::optional<double> at_s, int w, int h,
             const std::function<void(const views::ViewStyle&)>& probe = {}, const ConvergenceStudy* study = nullptr) {
  OffscreenRenderer r(w, h);
  r.render_with(view_font_px(w, h), [&](ImDrawList* dl, ImFont* font) {
    const views::ViewStyle style{font, font ? font->FontSize : 13.0f};
    const CrispLines crisp(dl);
    draw_analysis_view(dl, ImVec2(0, 0), ImVec2(float(w), float(h)), view, *f.trajectory, f.data, at_s, study, style);
    if (probe) probe(style);
  });
  if (const char* dir = std::getenv("GYROPANEL_PROBE_PNG_DIR"))
    r.write_png(std::string(dir) + "/view-" + analysis_view_name(view) + ".png");
  return r.read();
}

bool is_path_colour(Image::Rgb p) { return p.r >= 235 && p.g >= 235 && p.b >= 235; }
bool is_cursor_colour(Image::Rgb p) { return p.r >= 235 && p.g >= 160 && p.g <= 215 && p.b <= 60; }

int count_in(const Image& img, ImVec2 min, ImVec2 max, const std::function<bool(Image::Rgb)>& pred) {
  int n = 0;
  for (int y = int(min.y); y < int(max.y); ++y)
    for (int x = int(min.x); x < int(max.x); ++x) n += pred(img.at(x, y)) ? 1 : 0;
  return n;
}

TEST(RenderViewPixels, ThePathIsDrawnInsideTheTopViewAndThe3dView) {
  const Flight f = flight("flight1.csv");
  const int w = 1280, h = 800;
  const views::PathViewLayout l = views::layout_path_view(ImVec2(0, 0), ImVec2(float(w), float(h)), views::kAllPanels);
  ASSERT_TRUE(l.top && l.three_d && l.side_north && l.side_east);
  views::PlotLayout top;
  const Image img = render(AnalysisView::Path, f, std::nullopt, w, h, [&](const views::ViewStyle& style) {
    top = views::layout_plot(views::top_view_spec(f.data.path), l.top->min, l.top->max, style);
  });
  // Flight 1 flies about 80 km: hundreds of path-coloured pixels in the top view and in 3D ...
  EXPECT_GT(count_in(img, l.top->min, l.top->max, is_path_colour), 400);
  EXPECT_GT(count_in(img, l.three_d->min, l.three_d->max, is_path_colour), 200);
  EXPECT_GT(count_in(img, l.side_north->min, l.side_north->max, is_path_colour), 200);
  // ... and where the aircraft was: around the top view's point of a few positions of the
  // flight (between the numbered markers) the path is within a pixel or two.
  for (double t_s : {100.0, 400.0, 900.0, 2000.0}) {
    const ImVec2 p = views::top_view_point(top, f.data.path, f.trajectory->state_at(t_s).position);
    EXPECT_GT(count_in(img, ImVec2(p.x - 2, p.y - 2), ImVec2(p.x + 3, p.y + 3), is_path_colour), 0) << t_s;
  }
  // Nothing path-coloured far outside the flight: the top view's corner away from the path.
  EXPECT_EQ(count_in(img, ImVec2(top.area_max.x - 60, top.area_max.y - 60), top.area_max, is_path_colour), 0);
}

TEST(RenderViewPixels, TheSpeedPlotsCursorColumnIsAtTheReplayTime) {
  const Flight f = flight("flight1.csv");
  const int w = 1280, h = 800;
  for (double t_s : {300.0, 1200.0, 2400.0}) {
    float expected_x = 0;
    views::PlotLayout layout;
    const Image img = render(AnalysisView::Speed, f, t_s, w, h, [&](const views::ViewStyle& style) {
      views::TimePlotInput in;
      in.series = &f.data.series;
      in.kind = views::TimePlotKind::Speed;
      in.replay_t_s = t_s;
      layout = views::layout_time_plots(ImVec2(0, 0), ImVec2(float(w), float(h)), in, views::TimePlotState{}, style)[0];
      expected_x = layout.x.px(t_s / 60.0);
    });
    // The column with the most cursor-coloured pixels inside the plot area.
    int best_x = -1, best = 0;
    for (int x = int(layout.area_min.x); x < int(layout.area_max.x); ++x) {
      const int n =
          count_in(img, ImVec2(float(x), layout.area_min.y), ImVec2(float(x + 1), layout.area_max.y), is_cursor_colour);
      if (n > best) best = n, best_x = x;
    }
    EXPECT_NEAR(best_x, expected_x, 2.0) << t_s;
    EXPECT_GT(best, int(0.8f * (layout.area_max.y - layout.area_min.y))) << t_s;  // a full-height line
  }
  // No --at: no cursor.
  const Image none = render(AnalysisView::Speed, f, std::nullopt, w, h);
  EXPECT_LT(count_in(none, ImVec2(0, 40), ImVec2(float(w), float(h)), is_cursor_colour), 40);
}

TEST(RenderViewPixels, ConvergenceHasItsThreePlotsAndTheExactReference) {
  const Flight f = flight("flight1.csv");
  std::string error;
  const ConvergenceStudy study =
      run_convergence(f.trajectory->plan(), Integrator::Euler, *parse_step_list("1:3000:30", error));
  const int w = 1000, h = 700;
  const Image img = render(AnalysisView::Convergence, f, std::nullopt, w, h, {}, &study);
  const auto gold = [](Image::Rgb p) { return p.r >= 230 && p.g >= 190 && p.g <= 235 && p.b >= 70 && p.b <= 150; };
  const auto north = [](Image::Rgb p) { return p.r >= 200 && p.g >= 70 && p.g <= 120 && p.b >= 50 && p.b <= 100; };
  const auto up = [](Image::Rgb p) { return p.r >= 60 && p.r <= 110 && p.g >= 130 && p.g <= 180 && p.b >= 220; };
  EXPECT_GT(count_in(img, ImVec2(0, 0), ImVec2(float(w), float(h)), gold), 100);               // dashed exact lines
  EXPECT_GT(count_in(img, ImVec2(0, 0), ImVec2(float(w), float(h) / 3), north), 100);          // x plot on top
  EXPECT_GT(count_in(img, ImVec2(0, 2 * float(h) / 3), ImVec2(float(w), float(h)), up), 100);  // z below
}

}  // namespace
}  // namespace gyropanel::render

namespace gyropanel::render {
namespace {

bool is_recorded_colour(Image::Rgb p) { return p.r >= 60 && p.r <= 110 && p.g >= 190 && p.b >= 210; }

// A straight 2.2 km track north from 0,0 and the table fitted to it, in `dir`.
std::string write_imported_flight(const std::string& dir, bool with_track_file) {
  if (with_track_file) {
    std::ofstream track(dir + "/track.csv");
    track << "time,lat,lon,alt\n";
    for (int i = 0; i <= 40; ++i) {  // 0.0005 deg of latitude (55 m) every 2 s: 100 km/h
      char time[32];
      std::snprintf(time, sizeof time, "2020-01-01T00:%02d:%02dZ", i * 2 / 60, i * 2 % 60);
      track << time << "," << 0.0005 * i << ",0,100\n";
    }
  }
  const std::string table = dir + "/imported.csv";
  std::ofstream(table) << "#! origin_lat_deg = 0\n#! origin_lon_deg = 0\n#! field_elevation_m = 100\n"
                          "#! track = track.csv\n"
                          "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n100,0,0,0\n100,0,0,1.3333333333\n";
  return table;
}

TEST_F(RenderView, AnImportedTablesRecordedFixesAreDrawnOverItsPath) {
  const std::string table = write_imported_flight(dir_, true);
  std::string why;
  TableReadResult t = read_table_file(table);
  ASSERT_TRUE(t.plan);
  const auto fixes = interop::recorded_fixes_in_frame(t.plan->settings, table, &why);
  ASSERT_TRUE(fixes) << why;
  ASSERT_EQ(fixes->size(), 41u);
  EXPECT_NEAR(fixes->back().x, 0.02 * 110574.3, 1.0);  // a degree of latitude at the equator is 110 574 m
  EXPECT_NEAR(fixes->back().y, 0.0, 1e-6);
  EXPECT_NEAR(fixes->back().z, 0.0, 1e-9);
  auto traj = std::make_shared<const Trajectory>(*t.plan, default_aircraft_profile(), SimOptions{});
  const ViewData data = make_view_data(*traj);
  const auto draw = [&](const std::vector<Vec3>* recorded) {
    OffscreenRenderer r(800, 500);
    r.render_with(view_font_px(800, 500), [&](ImDrawList* dl, ImFont* font) {
      const views::ViewStyle style{font, font ? font->FontSize : 13.0f};
      draw_analysis_view(dl, ImVec2(0, 0), ImVec2(800, 500), AnalysisView::Path, *traj, data, std::nullopt, nullptr,
                         style, recorded);
    });
    return r.read();
  };
  const auto count = [](const Image& img) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) n += is_recorded_colour(img.at(x, y)) ? 1 : 0;
    return n;
  };
  EXPECT_GT(count(draw(&*fixes)), 100);
  EXPECT_EQ(count(draw(nullptr)), 0);
}

TEST_F(RenderView, AMissingRecordedTrackIsAWarningAndThePathIsDrawn) {
  const std::string table = write_imported_flight(dir_, false);
  const ProcessResult r = run_gyropanel("render " + table + " --view path --out " + dir_ + "/p.png");
  EXPECT_EQ(r.exit_status, 0) << r.all();
  EXPECT_NE(r.err.find("warning: the recorded track is not drawn"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir_ + "/p.png"));
}

}  // namespace
}  // namespace gyropanel::render
