#pragma once
// The cockpit window's life in pieces — load, open, handle an event, draw a frame, close — so
// that `gyropanel` runs them in a loop and tests drive the very same code through SDL's dummy
// video driver (no display): a dropped file, a DPI change, a resize.
#include <optional>
#include <string>
#include <vector>

#include <SDL.h>
#include <imgui.h>

#include "gyropanel/window/cockpit.hpp"

namespace gyropanel::window {

// What the frame loop carries from one frame to the next.
struct FrameLoop {
  double freq = 1.0;        // performance counter ticks per second
  Uint64 last = 0;          // the counter at the previous frame
  double next_frame = 0.0;  // when the next frame is due (seconds of the counter)
  double loop_start = 0.0;
  bool minimized = false;
  bool vsync = false;
  bool trace_startup = false;
  std::string renderer_name;
  int last_w = 0, last_h = 0;  // the renderer's output size the faces were drawn for
  long long frames = 0;        // drawn so far (0: the first is still to come)
  // The frame timer: the last frame's own time (events, update, drawing, not the wait for the
  // next one), and the longest since the window opened.
  double frame_ms = 0.0;
  double worst_frame_ms = 0.0;
  // The pointer as the motion events give it. ImGui's SDL backend reads SDL's global mouse
  // state, which SDL 2.26 on X11 refreshes from XInput2 raw events only: pointer motion
  // injected with XTest (VNC, xdotool) is not seen until the next button press, so a click
  // right after a move lands where the pointer was before (a tab that does not switch).
  // So the last motion event's position is used until the backend's own value moves on.
  std::optional<ImVec2> motion_pos;  // the newest motion event's position
  bool motion_this_frame = false;
  ImVec2 backend_pos_at_motion{0, 0};  // what the backend said when that event came
  // Key releases held back for the next frame: ImGui 1.86 reads keys as down or up once a
  // frame, so a key pressed and released between two frames (a quick tap, xdotool, a slow
  // frame) would never be seen down: no Enter in a text box, no Tab completion.
  std::vector<SDL_Event> deferred_releases;
};

// The UI scale of the window's display: GYROPANEL_UI_SCALE when set (0.5 … 4), else its DPI
// over 96, clamped to 1 … 3.
float display_scale(SDL_Window* window);

// Reads the aircraft profile, opens `flight` (empty: the built-in flight 1) and simulates it,
// all before any window, so a bad table is reported the same way everywhere. Returns an exit
// status; anything but 0 has been explained on stderr.
int load_first_flight(Cockpit& app, const std::string& flight);

// SDL video, the window, its renderer and Dear ImGui. Returns an exit status; 2 (with one line
// pointing to the headless commands) when there is no display.
int open_window(Cockpit& app, FrameLoop& loop);

// One SDL event: quit, close, minimise, display change (a new DPI), a dropped file, keys.
void handle_event(Cockpit& app, FrameLoop& loop, const SDL_Event& e);

// Every pending event, then one frame drawn and paced to 60 per second (or, while the window
// is minimised, a short sleep instead). A key released in the same frame it was pressed is
// released at the start of the next one.
void run_frame(Cockpit& app, FrameLoop& loop);

// Saves the settings (window size, layout, units, replay) and shuts ImGui and SDL down.
void close_window(Cockpit& app, FrameLoop& loop);

}  // namespace gyropanel::window
