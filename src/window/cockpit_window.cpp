// The cockpit window: SDL2 window and renderer, Dear ImGui on top, the panel drawn by the same
// code as `gyropanel render`. Replay is paced against the wall clock.
#include "gyropanel/window/cockpit_window.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

#include <imgui_impl_sdl.h>
#include <imgui_impl_sdlrenderer.h>

#include "gyropanel/cli/exit_codes.hpp"
#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/window/app_entry.hpp"
#include "gyropanel/window/editor_panel.hpp"

namespace gyropanel::window {

namespace {

// Taken during static initialisation, i.e. just before main(): the start of "time to first frame".
const auto kProcessStart = std::chrono::steady_clock::now();

double ms_since_start() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - kProcessStart).count();
}

bool tracing_startup() { return std::getenv("GYROPANEL_TRACE_STARTUP") != nullptr; }

void mark(const char* what) {
  if (tracing_startup()) std::fprintf(stderr, "gyropanel: %7.1f ms  %s\n", ms_since_start(), what);
}

// A GPU the kernel knows about. Without one, OpenGL is a software rasteriser (llvmpipe) that
// takes a few hundred milliseconds to start and draws no faster than SDL's own software
// renderer, so that one is used instead (with no hidden GL context behind its window surface).
bool has_gpu() {
  std::error_code ec;
  if (std::filesystem::exists("/dev/nvidiactl", ec)) return true;
  for (const auto& e : std::filesystem::directory_iterator("/dev/dri", ec)) {
    (void)e;
    return true;
  }
  return false;
}

SDL_Renderer* create_renderer(SDL_Window* window) {
  const char* choice = std::getenv("GYROPANEL_RENDERER");  // "software" or "accelerated"
  const bool software =
      choice && *choice ? std::strcmp(choice, "software") == 0 : (!has_gpu() && !std::getenv("SDL_RENDER_DRIVER"));
  if (software) {
    SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    if (SDL_Renderer* r = SDL_CreateRenderer(window, -1, SDL_RENDERER_SOFTWARE)) return r;
  }
  if (SDL_Renderer* r = SDL_CreateRenderer(window, -1, SDL_RENDERER_ACCELERATED | SDL_RENDERER_PRESENTVSYNC)) return r;
  return SDL_CreateRenderer(window, -1, SDL_RENDERER_SOFTWARE);
}

int no_display(const std::string& why) {
  std::fprintf(stderr,
               "gyropanel: no display available (%s); use the headless commands: "
               "gyropanel simulate|converge|trace|check|render --help\n",
               why.c_str());
  return cli::kExitUsage;
}

bool env_set(const char* name) {
  const char* v = std::getenv(name);
  return v && *v;
}

// The window's DPI may have changed (moved to another display): the style is rescaled now, the
// fonts at the next prepare(), which drops every cached face for one redraw at the new size.
void rescale_for_display(Cockpit& app) {
  const float s = display_scale(app.display.window);
  if (s == app.display.ui_scale) return;
  ImGui::GetStyle().ScaleAllSizes(s / app.display.ui_scale);
  app.display.ui_scale = s;
}

}  // namespace

float display_scale(SDL_Window* window) {
  if (const char* env = std::getenv("GYROPANEL_UI_SCALE"); env && *env) {
    const float s = float(std::atof(env));
    if (s >= 0.5f && s <= 4.0f) return s;
  }
  float ddpi = 0;
  const int display = window ? SDL_GetWindowDisplayIndex(window) : 0;
  if (SDL_GetDisplayDPI(display < 0 ? 0 : display, &ddpi, nullptr, nullptr) == 0 && ddpi > 0)
    return std::clamp(ddpi / 96.0f, 1.0f, 3.0f);
  return 1.0f;
}

namespace {

// `gyropanel LESSON.toml`: the lesson over the built-in flight (the table the editor holds).
bool open_first_lesson(Cockpit& app, const std::string& path) {
  if (app.open_lesson(path)) return true;
  for (const auto& l : app.dialogs.error.lines) std::fprintf(stderr, "%s\n", l.c_str());
  return false;
}

// A right-click on a dial covers or uncovers it (Instructor > Cover), unless a widget has it.
void handle_right_click(Cockpit& app, const SDL_Event& e) {
  if (e.button.button != SDL_BUTTON_RIGHT || ImGui::GetIO().WantCaptureMouse) return;
  if (ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) return;
  app.cover_at(float(e.button.x), float(e.button.y));
}

}  // namespace

int load_first_flight(Cockpit& app, const std::string& flight) {
  std::optional<AircraftProfile> profile;
  if (app.replay.aircraft_path.empty()) {
    profile = default_aircraft_profile();
  } else {
    auto r = find_aircraft_profile(app.replay.aircraft_path).read;  // a bundled name or a file
    for (const auto& d : r.diagnostics) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
    if (!r.ok) return cli::kExitBadInput;
    profile = std::move(r.profile);
  }
  EditorSession::Config config;
  config.profile = std::move(*profile);
  config.profile_given = !app.replay.aircraft_path.empty();
  config.sim = app.replay.sim;
  config.instruments = app.replay.instruments;
  app.editor_pane.editor = std::make_unique<EditorSession>(std::move(config));
  const bool track = !flight.empty() && is_track_file(flight);            // imported, as when dropped
  const bool lesson = !flight.empty() && lesson::is_lesson_path(flight);  // the built-in flight under it
  // A track: flight 1 flies while it is fitted, once the window is open (as a drop); one that
  // cannot be read stops here with its FILE:LINE errors.
  if (track) app.dialogs.error.lines = track_read_errors(flight);
  if (!app.dialogs.error.lines.empty()) {
    for (const auto& l : app.dialogs.error.lines) std::fprintf(stderr, "gyropanel: %s\n", l.c_str());
    return cli::kExitBadInput;
  }
  const bool opened =
      flight.empty() || lesson || track ? app.open_flight(kBuiltinFlight, false, true) : app.open_flight(flight, true);
  if (!opened) {
    for (const auto& l : app.dialogs.error.lines) std::fprintf(stderr, "gyropanel: %s\n", l.c_str());
    return cli::kExitBadInput;
  }
  for (const auto& d : app.editor_pane.editor->validation().diagnostics)
    std::fprintf(stderr, "%s\n", format_diagnostic(d.diagnostic).c_str());
  if (!app.editor_pane.editor->has_valid_plan()) return cli::kExitBadInput;  // the diagnostics are on stderr
  std::optional<SimResult> first;
  if (app.editor_pane.editor->wait_for_simulation(std::chrono::minutes(5)))
    first = app.editor_pane.editor->take_result();
  if (!first) {
    std::fprintf(stderr, "gyropanel: the flight could not be simulated\n");
    return cli::kExitBadInput;
  }
  app.replay.adopt(std::move(*first), app.editor_pane.editor->name());
  if (lesson && !open_first_lesson(app, flight)) return cli::kExitBadInput;
  app.dialogs.error.requested = false;
  app.editor_pane.status.clear();
  if (track) app.import_track(flight);  // fitted on the worker while the window opens
  mark("flight loaded and simulated");
  return cli::kExitOk;
}

int open_window(Cockpit& app, FrameLoop& loop) {
  loop.trace_startup = tracing_startup();
  SDL_SetHint(SDL_HINT_VIDEO_X11_NET_WM_BYPASS_COMPOSITOR, "0");
  // Closing the window asks about unsaved edits first; SDL_QUIT then only means a signal.
  SDL_SetHint(SDL_HINT_QUIT_ON_LAST_WINDOW_CLOSE, "0");
  // SDL 2.26 quietly falls back to its invisible "offscreen" driver when there is no display;
  // a window nobody can see is no use, so that counts as no display unless asked for.
  const bool explicit_driver = env_set("SDL_VIDEODRIVER");
  if (!explicit_driver && !env_set("DISPLAY") && !env_set("WAYLAND_DISPLAY"))
    return no_display("DISPLAY and WAYLAND_DISPLAY are not set");
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0) return no_display(SDL_GetError());
  mark("SDL video initialised");
  if (const char* driver = SDL_GetCurrentVideoDriver();
      !explicit_driver && driver && (std::strcmp(driver, "offscreen") == 0 || std::strcmp(driver, "dummy") == 0)) {
    SDL_Quit();
    return no_display(std::string("only SDL's ") + driver + " video driver works here");
  }
  // No SDL_WINDOW_ALLOW_HIGHDPI: one pixel per point, labels scaled by the display's DPI instead.
  Uint32 flags = SDL_WINDOW_RESIZABLE;
  if (app.prefs.settings.maximized) flags |= SDL_WINDOW_MAXIMIZED;
  app.display.window = SDL_CreateWindow("gyropanel", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                        app.prefs.settings.window_width, app.prefs.settings.window_height, flags);
  if (!app.display.window) {
    const int status = no_display(std::string("cannot open a window: ") + SDL_GetError());
    SDL_Quit();
    return status;
  }
  SDL_SetWindowMinimumSize(app.display.window, 480, 320);
  mark("window created");
  app.display.renderer = create_renderer(app.display.window);
  if (!app.display.renderer) {
    std::fprintf(stderr, "gyropanel: cannot create a renderer: %s\n", SDL_GetError());
    SDL_DestroyWindow(app.display.window);
    app.display.window = nullptr;
    SDL_Quit();
    return cli::kExitBadInput;
  }
  mark("renderer created");
  SDL_RendererInfo info{};
  SDL_GetRendererInfo(app.display.renderer, &info);
  // The software renderer may report vsync without waiting for it.
  loop.vsync = (info.flags & SDL_RENDERER_PRESENTVSYNC) && !(info.flags & SDL_RENDERER_SOFTWARE);
  loop.renderer_name = info.name ? info.name : "?";
  app.display.software_renderer = (info.flags & SDL_RENDERER_SOFTWARE) != 0;
  app.display.shown_title = app.editor_pane.editor->window_title();
  SDL_SetWindowTitle(app.display.window, app.display.shown_title.c_str());
  app.dialogs.recovery_offers = app.editor_pane.editor->recoverable();  // a crashed session's unsaved edits
  if (app.pane_tab_request.empty()) app.pane_tab_request = app.prefs.settings.side_pane_tab;  // an import asks for Path

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is ours; nothing written to the working directory
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForSDLRenderer(app.display.window);
  ImGui_ImplSDLRenderer_Init(app.display.renderer);
  app.display.painter = std::make_unique<render::PanelPainter>(app.display.renderer);
  app.display.ui_scale = display_scale(app.display.window);
  ImGui::GetStyle().ScaleAllSizes(app.display.ui_scale);

  loop.freq = double(SDL_GetPerformanceFrequency());
  loop.last = SDL_GetPerformanceCounter();
  loop.next_frame = double(loop.last) / loop.freq;
  loop.loop_start = loop.next_frame;
  return cli::kExitOk;
}

void handle_event(Cockpit& app, FrameLoop& loop, const SDL_Event& e) {
  ImGui_ImplSDL2_ProcessEvent(&e);
  if (e.type == SDL_MOUSEMOTION && e.motion.windowID == SDL_GetWindowID(app.display.window)) {
    loop.motion_pos = ImVec2(float(e.motion.x), float(e.motion.y));
    loop.motion_this_frame = true;
  }
  if (fly_device_event(app, e)) return;  // a gamepad plugged in or out
  switch (e.type) {
    case SDL_QUIT:  // SIGTERM, SIGINT: quit at once; unsaved edits go to the recovery file
      app.signalled = true;
      app.editor_pane.editor->write_recovery_now();
      app.quit = true;
      break;
    case SDL_WINDOWEVENT:
      if (e.window.event == SDL_WINDOWEVENT_CLOSE) app.request_quit();
      if (e.window.event == SDL_WINDOWEVENT_MINIMIZED) loop.minimized = true;
      if (e.window.event == SDL_WINDOWEVENT_RESTORED || e.window.event == SDL_WINDOWEVENT_SHOWN ||
          e.window.event == SDL_WINDOWEVENT_EXPOSED || e.window.event == SDL_WINDOWEVENT_MAXIMIZED)
        loop.minimized = false;
      if (e.window.event == SDL_WINDOWEVENT_DISPLAY_CHANGED) rescale_for_display(app);
      break;
    case SDL_MOUSEWHEEL:  // a knob under the pointer; the pane's lists and views scroll themselves
      if (!ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId) && e.wheel.y != 0) {
        const int notches = e.wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -e.wheel.y : e.wheel.y;
        app.wheel_at(float(e.wheel.mouseX), float(e.wheel.mouseY), notches);
      }
      break;
    case SDL_MOUSEBUTTONDOWN: handle_right_click(app, e); break;
    case SDL_DROPFILE:  // the event owns the path; the caller frees it
      if (e.drop.file)
        app.guarded({is_track_file(e.drop.file) ? Cockpit::Step::Import : Cockpit::Step::Open, e.drop.file});
      break;
    case SDL_KEYDOWN:
      if (ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) {  // the dialog has the keys
        if (e.key.keysym.sym == SDLK_ESCAPE) app.dialogs.key_escape = true;
        if (e.key.keysym.sym == SDLK_RETURN || e.key.keysym.sym == SDLK_KP_ENTER) app.dialogs.key_enter = true;
        break;
      }
      if (!ImGui::GetIO().WantTextInput && fly_key(app, e.key.keysym.sym, e.key.keysym.mod)) break;  // fly mode
      if (!ImGui::GetIO().WantTextInput || acts_while_typing(e.key.keysym.sym, e.key.keysym.mod))
        app.apply(key_action(e.key.keysym.sym, e.key.keysym.mod));
      break;
    default: break;
  }
}

namespace {

// The releases held back from the last frame, then every event waiting.
void poll_events(Cockpit& app, FrameLoop& loop) {
  loop.motion_this_frame = false;
  std::vector<SDL_Event> releases;
  releases.swap(loop.deferred_releases);
  for (const SDL_Event& r : releases) handle_event(app, loop, r);
  std::vector<SDL_Scancode> pressed;  // pressed in this frame
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    if (e.type == SDL_KEYUP && std::find(pressed.begin(), pressed.end(), e.key.keysym.scancode) != pressed.end()) {
      loop.deferred_releases.push_back(e);
      continue;
    }
    if (e.type == SDL_KEYDOWN) pressed.push_back(e.key.keysym.scancode);
    handle_event(app, loop, e);
    if (e.type == SDL_DROPFILE) SDL_free(e.drop.file);
  }
}

// The frame's own time (events, update, drawing; not the pacing), kept in the loop.
void time_frame(FrameLoop& loop, Uint64 started) {
  loop.frame_ms = double(SDL_GetPerformanceCounter() - started) * 1000.0 / loop.freq;
  loop.worst_frame_ms = std::max(loop.worst_frame_ms, loop.frame_ms);
}

// At 60 frames per second (a no-op when vsync already holds us back).
void pace(const Cockpit& app, FrameLoop& loop) {
  if (app.replay.clock.as_fast_as_possible()) return;
  constexpr double kFramePeriod = 1.0 / 60.0;
  loop.next_frame += kFramePeriod;
  const double t = double(SDL_GetPerformanceCounter()) / loop.freq;
  if (loop.next_frame > t)
    SDL_Delay(Uint32((loop.next_frame - t) * 1000.0));
  else if (t - loop.next_frame > kFramePeriod)
    loop.next_frame = t;  // behind: don't try to catch up
}

}  // namespace

void run_frame(Cockpit& app, FrameLoop& loop) {
  const Uint64 started = SDL_GetPerformanceCounter();
  poll_events(app, loop);
  const Uint64 now = SDL_GetPerformanceCounter();
  const double dt = double(now - loop.last) / loop.freq;
  loop.last = now;
  app.update_editor();  // recovery file, the file on disk, new trajectories, the title
  app.update_import();  // a track fitted on the worker: its table opened
  app.replay.clock.advance(dt);
  app.update_lesson();  // held at an unanswered question; the debrief at the end
  fly_frame(app, dt);
  if (app.quit) return;
  if (loop.minimized || (SDL_GetWindowFlags(app.display.window) & SDL_WINDOW_MINIMIZED)) {
    time_frame(loop, started);
    SDL_WaitEventTimeout(nullptr, 100);  // nothing to draw: sleep until something happens
    return;
  }

  int w = 0, h = 0;
  SDL_GetRendererOutputSize(app.display.renderer, &w, &h);
  int ww = 0, wh = 0;
  SDL_GetWindowSize(app.display.window, &ww, &wh);
  ImGuiIO& io = ImGui::GetIO();
  io.FontGlobalScale = 1.0f;
  if (w != loop.last_w || h != loop.last_h) {
    app.display.painter->cache().clear();  // new size: the faces are drawn again, once
    loop.last_w = w;
    loop.last_h = h;
  }
  const float top = app.menu_height(), bottom = app.controls_height();
  const float pane = app.side_pane_width(float(ww));
  const gauges::PanelLayout layout = gauges::layout_panel(
      ImVec2(0, top), ImVec2(std::max(40.0f, float(ww) - pane), std::max(top + 10.0f, float(wh) - bottom)),
      int(app.replay.session->profile().tanks.size()));
  app.display.painter->prepare(layout, app.display.ui_px(), true);
  app.display.panel_layout = layout;
  if (loop.frames == 0) mark("fonts baked");

  ImGui_ImplSDLRenderer_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  if (loop.motion_this_frame) loop.backend_pos_at_motion = io.MousePos;
  if (loop.motion_pos && io.MousePos.x == loop.backend_pos_at_motion.x && io.MousePos.y == loop.backend_pos_at_motion.y)
    io.MousePos = *loop.motion_pos;  // the backend has not caught up with the pointer
  else
    loop.motion_pos.reset();  // it has: trust it (also outside the window)
  ImGui::NewFrame();
  app.draw_ui();
  draw_fly_ui(app);
  app.dialogs.key_escape = app.dialogs.key_enter = false;
  // The editor's profile, not the trajectory's copy of it: the faces are cached by the
  // profile's address, and a new trajectory (every edit, a failure) would draw them all again.
  app.display.painter->paint(ImGui::GetBackgroundDrawList(), layout,
                             app.fly.active() ? fly_panel_data(app) : app.panel_data(), app.prefs.units,
                             &app.editor_pane.editor->profile());
  ImGui::Render();
  const ImU32 bg = gauges::colour::kPanel;
  SDL_SetRenderDrawColor(app.display.renderer, bg & 0xFF, (bg >> 8) & 0xFF, (bg >> 16) & 0xFF, 255);
  SDL_RenderClear(app.display.renderer);
  ImGui_ImplSDLRenderer_RenderDrawData(ImGui::GetDrawData());
  SDL_RenderPresent(app.display.renderer);
  if (++loop.frames == 1 && loop.trace_startup)
    std::fprintf(stderr, "gyropanel: first frame after %.1f ms (renderer %s%s)\n", ms_since_start(),
                 loop.renderer_name.c_str(), loop.vsync ? ", vsync" : "");
  time_frame(loop, started);
  pace(app, loop);
}

void close_window(Cockpit& app, FrameLoop& loop) {
  app.stop_import();  // a fit still running stops at its next check; the worker joins with the app
  if (loop.trace_startup) {
    const double secs = double(SDL_GetPerformanceCounter()) / loop.freq - loop.loop_start;
    std::fprintf(stderr, "gyropanel: %lld frames in %.2f s (%.1f per second)\n", loop.frames, secs,
                 secs > 0 ? double(loop.frames) / secs : 0.0);
  }
  // Remember the window and the layout.
  const Uint32 wf = SDL_GetWindowFlags(app.display.window);
  app.prefs.settings.maximized = wf & SDL_WINDOW_MAXIMIZED;
  if (!app.display.fullscreen && !app.prefs.settings.maximized)
    SDL_GetWindowSize(app.display.window, &app.prefs.settings.window_width, &app.prefs.settings.window_height);
  app.prefs.settings.loop = app.replay.clock.loop();
  if (!app.replay.clock.as_fast_as_possible()) app.prefs.settings.speed = app.replay.clock.speed();
  std::string error;
  if (!save_settings(app.prefs.settings_file, app.prefs.settings, &error))
    std::fprintf(stderr, "gyropanel: settings not saved: %s\n", error.c_str());

  if (!app.signalled) app.editor_pane.editor->close_cleanly();  // quit normally: no recovery file left

  app.display.painter.reset();
  ImGui_ImplSDLRenderer_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
  SDL_DestroyRenderer(app.display.renderer);
  SDL_DestroyWindow(app.display.window);
  app.display.renderer = nullptr;
  app.display.window = nullptr;
  SDL_Quit();
}

namespace {

int cockpit_main(Cockpit& app, const std::string& flight) {
  if (const int status = load_first_flight(app, flight); status != cli::kExitOk) return status;
  FrameLoop loop;
  if (const int status = open_window(app, loop); status != cli::kExitOk) return status;
  while (!app.quit) run_frame(app, loop);
  close_window(app, loop);
  return cli::kExitOk;
}

}  // namespace

int run_cockpit(const cli::CockpitRequest& request) {
  Cockpit app;
  app.prefs.settings_file = settings_path();
  app.prefs.settings = load_settings(app.prefs.settings_file);
  app.replay.aircraft_path = request.aircraft_path;
  app.replay.sim = request.sim;
  app.replay.instruments = InstrumentSetup{request.instruments, request.settings, {}};
  app.prefs.units = (request.units.empty() ? app.prefs.settings.units : request.units) == "si"
                        ? gauges::UnitSystem::Si
                        : gauges::UnitSystem::Aviation;
  app.prefs.settings.units = gauges::unit_system_name(app.prefs.units);
  app.replay.clock.set_loop(app.prefs.settings.loop);
  app.replay.clock.set_speed(app.prefs.settings.speed);
  return cockpit_main(app, request.flight);
}

}  // namespace gyropanel::window
