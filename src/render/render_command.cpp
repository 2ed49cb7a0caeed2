// gyropanel render: the panel (or one instrument) at a time, or a PNG sequence, or one analysis
// view (--view), drawn by the same code as the window through SDL's software renderer. No
// display needed.
#include "gyropanel/render/render_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "gyropanel/cli/cli.hpp"
#include "gyropanel/cli/exit_codes.hpp"
#include "gyropanel/cli/lesson_inputs.hpp"
#include "gyropanel/interop/recorded_track.hpp"
#include "gyropanel/model/convergence.hpp"
#include "gyropanel/render/analysis_views.hpp"
#include "gyropanel/render/lesson_panel.hpp"
#include "gyropanel/render/panel_painter.hpp"
#include "gyropanel/session/flight_session.hpp"

namespace gyropanel::render {

namespace {

using cli::RenderRequest;

int usage_error(const std::string& message) {
  std::fprintf(stderr, "gyropanel render: %s\n", message.c_str());
  return cli::kExitUsage;
}

// The request's options, checked before the (possibly long) simulation.
struct RenderOptions {
  int width = 0, height = 0;
  std::optional<gauges::InstrumentId> instrument;
  std::optional<AnalysisView> view;
  std::optional<std::vector<int>> steps_list;
  std::optional<double> at_s;
  std::optional<session::FrameRange> frames;
  gauges::UnitSystem units = gauges::UnitSystem::Aviation;
  gauges::CompassFace compass_face = gauges::CompassFace::Automatic;
  const lesson::Lesson* lesson = nullptr;  // a lesson's panel: its covers, no read-outs
  std::string table_path;                  // the flight table (a lesson's own flight)
};

// Each check returns the exit status of a usage error, or nothing when the options are good.
std::optional<int> check_instrument(const RenderRequest& a, RenderOptions& o) {
  if (a.instrument.empty()) return std::nullopt;
  o.instrument = gauges::parse_instrument(a.instrument);
  if (o.instrument) return std::nullopt;
  std::string names;
  for (const auto& n : gauges::instrument_names()) names += (names.empty() ? "" : ", ") + n;
  return usage_error("--instrument '" + a.instrument + "' is not one of: " + names);
}

std::optional<int> check_view(const RenderRequest& a, RenderOptions& o) {
  if (!a.view.empty()) {
    o.view = parse_analysis_view(a.view);
    if (!o.view) return usage_error("--view '" + a.view + "' is not one of: path, speed, displacement, convergence");
    if (!a.instrument.empty() || !a.frames.empty())
      return usage_error("--view draws one analysis view: give it without --instrument and --frames");
  }
  if (!a.steps_list.empty()) {
    if (o.view != AnalysisView::Convergence) return usage_error("--steps-list goes with --view convergence");
    std::string error;
    o.steps_list = parse_step_list(a.steps_list, error);
    if (!o.steps_list) return usage_error("--steps-list: " + error);
  }
  return std::nullopt;
}

std::optional<int> check_time(const RenderRequest& a, RenderOptions& o) {
  if (o.view && a.at.empty()) return std::nullopt;  // a view needs no time: without --at it has no replay cursor
  if (!a.frames.empty()) {
    if (!a.at.empty()) return usage_error("give either --at or --frames, not both");
    o.frames = session::parse_frames(a.frames);
    if (!o.frames) return usage_error("--frames '" + a.frames + "' is not FROM:TO:STEP in seconds (e.g. 0:600:2)");
    return std::nullopt;
  }
  if (a.at.empty()) return usage_error("--at SECONDS|MM:SS (or --frames FROM:TO:STEP) is required");
  o.at_s = session::parse_time(a.at);
  if (!o.at_s) return usage_error("--at '" + a.at + "' is not a time: use SECONDS (90, 12.5) or MM:SS (1:30)");
  return std::nullopt;
}

std::optional<int> check_options(const RenderRequest& a, RenderOptions& o) {
  const auto size = session::parse_size(a.size);
  if (!size) return usage_error("--size '" + a.size + "' is not WxH (e.g. 1280x800, 16 to 16384 each)");
  o.width = size->first;
  o.height = size->second;
  if (auto bad = check_instrument(a, o)) return bad;
  if (auto bad = check_view(a, o)) return bad;
  if (auto bad = check_time(a, o)) return bad;
  o.units = a.units == "si" ? gauges::UnitSystem::Si : gauges::UnitSystem::Aviation;
  const auto face = gauges::parse_compass_face(a.compass_face);
  if (!face) return usage_error("--compass-face '" + a.compass_face + "' is not one of: auto, wet, seed");
  o.compass_face = *face;
  return std::nullopt;
}

// The times asked for must be in the flight.
std::optional<int> check_times_in_flight(const RenderRequest& a, const RenderOptions& o, double duration_s) {
  const auto past_end = [&](double t) { return t > duration_s + 1e-9; };
  if (o.at_s && past_end(*o.at_s))
    return usage_error("--at " + a.at + " is past the end of the flight (" + gauges::format_clock(duration_s) + " = " +
                       std::to_string(duration_s) + " s)");
  if (o.frames && past_end(o.frames->from_s))
    return usage_error("--frames starts past the end of the flight (" + std::to_string(duration_s) + " s)");
  return std::nullopt;
}

// The one renderer of a request, or null when SDL cannot make it (said on stderr).
std::unique_ptr<OffscreenRenderer> make_renderer(const RenderOptions& o) {
  try {
    return std::make_unique<OffscreenRenderer>(o.width, o.height);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gyropanel render: %s\n", e.what());
    return nullptr;
  }
}

bool write_png_or_say(const OffscreenRenderer& renderer, const std::string& path) {
  std::string err;
  if (renderer.write_png(path, &err)) return true;
  std::fprintf(stderr, "gyropanel render: cannot write %s: %s\n", path.c_str(), err.c_str());
  return false;
}

// --view: one analysis view, with the replay cursor at --at if given.
int render_view(const RenderRequest& a, const RenderOptions& o, const session::FlightSession& session) {
  const AnalysisView view = *o.view;
  // The view's data and the study are made before the renderer: a bad case costs nothing.
  const ViewData data = make_view_data(*session.trajectory);
  // An imported table's recorded fixes go over its path; a track that cannot be read is
  // said, and the fitted path drawn alone.
  std::optional<std::vector<Vec3>> recorded;
  if (view == AnalysisView::Path && !session.plan().settings.track.empty()) {
    std::string why;
    recorded = interop::recorded_fixes_in_frame(session.plan().settings, o.table_path, &why);
    if (!recorded)
      std::fprintf(stderr, "gyropanel render: warning: the recorded track is not drawn: %s\n", why.c_str());
  }
  std::optional<ConvergenceStudy> study;
  if (view == AnalysisView::Convergence)
    study = run_convergence(session.plan(), a.sim.integrator,
                            o.steps_list ? *o.steps_list : convergence_steps_for(session.plan(), a.sim.integrator));
  const std::unique_ptr<OffscreenRenderer> r = make_renderer(o);
  if (!r) return cli::kExitBadInput;
  const float w = float(o.width), h = float(o.height);
  r->render_with(view_font_px(o.width, o.height), [&](ImDrawList* dl, ImFont* font) {
    const views::ViewStyle style{font, font ? font->FontSize : 13.0f};
    const CrispLines crisp(dl);  // the software renderer: see analysis_views.hpp
    draw_analysis_view(dl, ImVec2(0, 0), ImVec2(w, h), view, *session.trajectory, data, o.at_s,
                       study ? &*study : nullptr, style, recorded ? &*recorded : nullptr);
  });
  if (!write_png_or_say(*r, a.out)) return cli::kExitBadInput;
  const bool timed = o.at_s && view != AnalysisView::Convergence;
  std::printf("%s: %dx%d, the %s view%s\n", a.out.c_str(), o.width, o.height, analysis_view_name(view),
              timed ? (" at " + gauges::format_clock(*o.at_s)).c_str() : "");
  return cli::kExitOk;
}

// The panel or one instrument laid out in the image, at --at or as the --frames sequence.
int render_layout(const RenderRequest& a, const RenderOptions& o, session::FlightSession& session,
                  const gauges::PanelLayout& layout) {
  const std::unique_ptr<OffscreenRenderer> renderer = make_renderer(o);
  if (!renderer) return cli::kExitBadInput;
  const auto render_one = [&](double t, const std::string& path) {
    gauges::PanelData data = gauges::panel_data_at(*session.instruments, t);
    data.compass_face = o.compass_face;
    if (o.lesson) apply_lesson_panel(data, *o.lesson, t);
    renderer->render(layout, data, o.units, &session.profile());
    return write_png_or_say(*renderer, path);
  };
  if (o.at_s) {
    if (!render_one(*o.at_s, a.out)) return cli::kExitBadInput;
    std::printf("%s: %dx%d at %s (t = %.3f s)\n", a.out.c_str(), o.width, o.height,
                gauges::format_clock(*o.at_s).c_str(), *o.at_s);
    return cli::kExitOk;
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) {
    std::fprintf(stderr, "gyropanel render: cannot create directory %s: %s\n", a.out.c_str(), ec.message().c_str());
    return cli::kExitBadInput;
  }
  const session::FrameRange& f = *o.frames;
  const double to = std::min(f.to_s, session.duration_s());
  const long long count = (long long)std::floor((to - f.from_s) / f.step_s + 1e-9) + 1;
  for (long long i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05lld.png", i);
    const std::string path = (std::filesystem::path(a.out) / name).string();
    if (!render_one(f.from_s + double(i) * f.step_s, path)) return cli::kExitBadInput;
  }
  std::printf(
      "%s: %lld frames %dx%d from %.3f s to %.3f s every %.3f s "
      "(ffmpeg -framerate 30 -i %s/frame_%%05d.png out.mp4)\n",
      a.out.c_str(), count, o.width, o.height, f.from_s, f.from_s + double(count - 1) * f.step_s, f.step_s,
      a.out.c_str());
  return cli::kExitOk;
}

ImVec2 image_max(const RenderOptions& o) { return ImVec2(float(o.width), float(o.height)); }

// The whole panel of the seed's Figure 10.
int render_panel(const RenderRequest& a, const RenderOptions& o, session::FlightSession& session) {
  const int tanks = int(session.profile().tanks.size());
  return render_layout(a, o, session, gauges::layout_panel(ImVec2(0, 0), image_max(o), tanks));
}

// --instrument: one instrument filling the image.
int render_instrument(const RenderRequest& a, const RenderOptions& o, session::FlightSession& session) {
  const int tanks = int(session.profile().tanks.size());
  return render_layout(a, o, session, gauges::layout_single(*o.instrument, ImVec2(0, 0), image_max(o), tanks));
}

}  // namespace

int run_render(const RenderRequest& a) {
  RenderOptions o;
  if (auto bad = check_options(a, o)) return *bad;
  std::optional<cli::FlightInputs> read = cli::load_flight_or_lesson(a.flight, a.aircraft_path);
  if (!read) return cli::kExitBadInput;
  o.lesson = read->lesson ? &*read->lesson : nullptr;
  o.table_path = read->lesson ? read->lesson->flight_path : a.flight;
  std::string error;
  const session::InstrumentSetup setup{cli::instrument_mode_for(a.instruments, *read), a.settings, {}};
  auto session = session::make_session(std::move(read->inputs.plan), std::move(read->inputs.profile), a.sim,
                                       o.table_path, &error, setup);
  if (!session) return usage_error(error);
  if (auto bad = check_times_in_flight(a, o, session->duration_s())) return *bad;
  if (o.view) return render_view(a, o, *session);
  if (o.instrument) return render_instrument(a, o, *session);
  return render_panel(a, o, *session);
}

}  // namespace gyropanel::render
