// The pilot's knobs on the panel (the altimeter's Kollsman knob, the attitude indicator's cage
// knob, the heading indicator's knob), the instrument model, and the instructor's failures.
// A knob is a PilotAction at the replay's time: the live instruments recompute from it at
// once and the editor keeps it for every later simulation of the table. Failures are setting
// lines of the table, so they are saved with the flight and undone like any edit.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "gyropanel/window/cockpit.hpp"

namespace gyropanel::window {

namespace {

// The altimeter's setting window runs over this range (the usual 28.00 ... 31.00 inHg).
constexpr double kKollsmanMinHpa = 948.0;
constexpr double kKollsmanMaxHpa = 1050.0;

bool same_knob(PilotAction::Kind a, PilotAction::Kind b) {
  using K = PilotAction::Kind;
  const auto cage = [](K k) { return k == K::CageAttitude || k == K::UncageAttitude; };
  return a == b || (cage(a) && cage(b));  // caging and uncaging at one time: the last one counts
}

std::string hpa_text(double hpa) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", hpa);
  return buf;
}

// Adds `action` to the flight's actions (replacing the same knob's at the same time), for the
// instruments on the panel now and for the simulations to come.
void pilot_action(Cockpit& app, PilotAction action) {
  if (!app.replay.session || !app.replay.session->instruments) return;
  std::vector<PilotAction> actions = app.replay.session->instruments->pilot_actions();
  std::erase_if(actions, [&](const PilotAction& a) { return a.t_s == action.t_s && same_knob(a.kind, action.kind); });
  actions.push_back(action);
  app.replay.session->instruments->set_pilot_actions(actions);
  app.editor_pane.editor->set_pilot_actions(std::move(actions));
}

RealReadings readings_now(Cockpit& app) { return app.replay.session->instruments->readings_at(app.replay.clock.time()); }

// The table's settings with their failures changed by `edit`, as one undoable edit.
template <class Edit>
bool edit_failures(Cockpit& app, Edit edit) {
  EditorSession& ed = *app.editor_pane.editor;
  FlightSettings settings = ed.doc().settings();
  edit(settings.environment.failures);
  return ed.set_settings(settings);
}

double distance(ImVec2 a, float x, float y) { return std::hypot(double(a.x - x), double(a.y - y)); }

}  // namespace

void Cockpit::turn_kollsman(int notches) {
  if (!replay.session || notches == 0) return;
  const double now_hpa = readings_now(*this).kollsman_hpa;
  const double hpa = std::clamp(std::round(now_hpa) + notches, kKollsmanMinHpa, kKollsmanMaxHpa);
  pilot_action(*this, {replay.clock.time(), PilotAction::Kind::SetKollsman, hpa});
  editor_pane.set_status("Altimeter set to " + hpa_text(hpa) + " hPa");
}

void Cockpit::toggle_attitude_cage() {
  if (!replay.session) return;
  const bool caged = readings_now(*this).ai_caged;
  pilot_action(*this, {replay.clock.time(), caged ? PilotAction::Kind::UncageAttitude : PilotAction::Kind::CageAttitude});
  editor_pane.set_status(caged ? "Attitude indicator uncaged" : "Attitude indicator caged");
}

void Cockpit::set_heading_indicator_to_compass() {
  if (!replay.session) return;
  pilot_action(*this, {replay.clock.time(), PilotAction::Kind::SetHeadingIndicator});  // NaN: to the compass
  editor_pane.set_status("Heading indicator set to the compass");
}

void Cockpit::turn_heading_indicator(int notches) {
  if (!replay.session || notches == 0) return;
  const double deg = std::fmod(readings_now(*this).heading_ind_deg + notches + 360.0, 360.0);
  pilot_action(*this, {replay.clock.time(), PilotAction::Kind::SetHeadingIndicator, deg});
  char buf[64];
  std::snprintf(buf, sizeof buf, "Heading indicator set to %03.0f", std::round(deg));
  editor_pane.set_status(buf);
}

void Cockpit::toggle_instrument_mode() {
  EditorSession& ed = *editor_pane.editor;
  const bool real = ed.instrument_setup().mode == InstrumentMode::Real;
  ed.set_instrument_mode(real ? InstrumentMode::Ideal : InstrumentMode::Real);
  editor_pane.set_status(real ? "Ideal instruments (the seed's readings)" : "Real instruments");
}

void Cockpit::fail_now(FailureKind kind) {
  const double t_s = std::round(replay.clock.time() * 10.0) / 10.0;  // the line reads "vacuum@612.3"
  if (!edit_failures(*this, [&](std::vector<Failure>& f) { f.push_back({kind, t_s}); })) return;
  char buf[96];
  std::snprintf(buf, sizeof buf, "Failure: %s from %.1f s", failure_name(kind), t_s);
  editor_pane.set_status(buf);
}

void Cockpit::clear_failures() {
  if (edit_failures(*this, [](std::vector<Failure>& f) { f.clear(); })) editor_pane.set_status("Failures cleared");
}

bool Cockpit::wheel_at(float x, float y, int notches) {
  for (const gauges::Slot& slot : display.panel_layout.slots) {
    if (is_bar(slot.id) || distance(slot.centre, x, y) > slot.radius) continue;
    if (slot.id == gauges::InstrumentId::Altimeter) turn_kollsman(notches);
    else if (slot.id == gauges::InstrumentId::HeadingIndicator) turn_heading_indicator(notches);
    else return false;
    return true;
  }
  return false;
}

}  // namespace gyropanel::window
