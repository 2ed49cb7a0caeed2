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

bool same_action(const PilotAction& a, const PilotAction& b) {
  return a.t_s == b.t_s && a.kind == b.kind && (a.value == b.value || (std::isnan(a.value) && std::isnan(b.value)));
}

// The same actions in time order (the instruments keep them sorted, the editor as given).
bool same_actions(std::vector<PilotAction> a, std::vector<PilotAction> b) {
  const auto by_time = [](const PilotAction& x, const PilotAction& y) { return x.t_s < y.t_s; };
  std::stable_sort(a.begin(), a.end(), by_time);
  std::stable_sort(b.begin(), b.end(), by_time);
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), same_action);
}

// The panel's instruments with `actions`. Stepping the real ones again to the end of the
// flight takes up to a second on a long flight, so that happens on the recompute's worker;
// the ideal ones only keep the list.
void give_actions(Cockpit& app, std::vector<PilotAction> actions) {
  RealInstruments& instruments = *app.replay.session->instruments;
  if (instruments.mode() != InstrumentMode::Real) {
    app.replay.recompute.cancel();
    instruments.set_pilot_actions(std::move(actions));
    return;
  }
  app.replay.recompute.request(instruments, std::move(actions));
}

// Adds `action` to the flight's actions (replacing the same knob's at the same time), for the
// instruments on the panel and for the simulations to come.
void pilot_action(Cockpit& app, PilotAction action) {
  if (!app.replay.session || !app.replay.session->instruments) return;
  std::vector<PilotAction> actions = app.replay.pilot_actions();
  std::erase_if(actions, [&](const PilotAction& a) { return a.t_s == action.t_s && same_knob(a.kind, action.kind); });
  actions.push_back(action);
  app.editor_pane.editor->set_pilot_actions(actions);
  give_actions(app, std::move(actions));
}

RealReadings readings_now(Cockpit& app) {
  return app.replay.session->instruments->readings_at(app.replay.clock.time());
}

// The newest action of the knob `is_kind` at or before t among the wanted ones, while they are
// being recomputed: the Kollsman window and the cage follow from their last action alone
// (the instruments apply an action at its time exactly), so the next turn needs no readings.
template <class IsKind>
const PilotAction* last_wanted(const Cockpit& app, double t_s, IsKind is_kind) {
  if (!app.replay.recompute.pending()) return nullptr;
  const PilotAction* last = nullptr;
  for (const PilotAction& a : app.replay.recompute.wanted_actions())
    if (a.t_s <= t_s && is_kind(a) && (!last || a.t_s >= last->t_s)) last = &a;
  return last;
}

double kollsman_now_hpa(Cockpit& app) {
  const PilotAction* a = last_wanted(app, app.replay.clock.time(), [](const PilotAction& p) {
    return p.kind == PilotAction::Kind::SetKollsman && std::isfinite(p.value);
  });
  return a ? a->value : readings_now(app).kollsman_hpa;
}

bool attitude_caged_now(Cockpit& app) {
  const PilotAction* a = last_wanted(app, app.replay.clock.time(), [](const PilotAction& p) {
    return p.kind == PilotAction::Kind::CageAttitude || p.kind == PilotAction::Kind::UncageAttitude;
  });
  return a ? a->kind == PilotAction::Kind::CageAttitude : readings_now(app).ai_caged;
}

// A heading indicator turn at t_s, read from the panel's instruments (exact: they have every
// action wanted before it).
void turn_heading_indicator_at(Cockpit& app, double t_s, int notches) {
  if (notches == 0) {
    pilot_action(app, {t_s, PilotAction::Kind::SetHeadingIndicator});  // NaN: to the compass
    app.editor_pane.set_status("Heading indicator set to the compass");
    return;
  }
  const double now_deg = app.replay.session->instruments->readings_at(t_s).heading_ind_deg;
  const double deg = std::fmod(now_deg + notches + 360.0, 360.0);
  pilot_action(app, {t_s, PilotAction::Kind::SetHeadingIndicator, deg});
  char buf[64];
  std::snprintf(buf, sizeof buf, "Heading indicator set to %03.0f", std::round(deg));
  app.editor_pane.set_status(buf);
}

// The heading indicator reads a dynamic state: while a recompute is on its way, a turn waits
// for it (as does whatever is done to the heading indicator after it, so it stays in order).
// Setting it to the compass reads nothing.
void heading_turn(Cockpit& app, int notches) {
  if (!app.replay.session) return;
  const double t_s = app.replay.clock.time();
  const bool reads_the_dial = notches != 0 && app.replay.recompute.pending();
  if (reads_the_dial || !app.replay.heading_turns.empty()) {
    app.replay.heading_turns.push_back({t_s, notches});
    return;
  }
  turn_heading_indicator_at(app, t_s, notches);
}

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
  if (!replay.session || notches == 0 || knobs_held_by_lesson()) return;
  const double hpa = std::clamp(std::round(kollsman_now_hpa(*this)) + notches, kKollsmanMinHpa, kKollsmanMaxHpa);
  pilot_action(*this, {replay.clock.time(), PilotAction::Kind::SetKollsman, hpa});
  editor_pane.set_status("Altimeter set to " + hpa_text(hpa) + " hPa");
}

void Cockpit::toggle_attitude_cage() {
  if (!replay.session || knobs_held_by_lesson()) return;
  const bool caged = attitude_caged_now(*this);
  pilot_action(*this,
               {replay.clock.time(), caged ? PilotAction::Kind::UncageAttitude : PilotAction::Kind::CageAttitude});
  editor_pane.set_status(caged ? "Attitude indicator uncaged" : "Attitude indicator caged");
}

void Cockpit::set_heading_indicator_to_compass() {
  if (!knobs_held_by_lesson()) heading_turn(*this, 0);
}

void Cockpit::turn_heading_indicator(int notches) {
  if (notches != 0 && !knobs_held_by_lesson()) heading_turn(*this, notches);
}

void Cockpit::instruments_replaced(bool same_table) {
  replay.recompute.cancel();  // it was for the trajectory before
  if (!same_table) {
    replay.heading_turns.clear();  // turned on the flight before
    return;
  }
  // A simulation asked for before the last knob brings instruments without it.
  const std::vector<PilotAction>& wanted = editor_pane.editor->instrument_setup().actions;
  if (!same_actions(wanted, replay.session->instruments->pilot_actions())) give_actions(*this, wanted);
}

const std::vector<PilotAction>& Replay::pilot_actions() const {
  return recompute.pending() ? recompute.wanted_actions() : session->instruments->pilot_actions();
}

void Cockpit::update_instruments() {
  if (!replay.session || !replay.session->instruments) return;
  if (std::optional<session::InstrumentRecompute::Result> r = replay.recompute.take()) {
    // Made for a trajectory the panel no longer flies: the new one came with its own.
    if (&r->instruments->trajectory() == replay.session->trajectory.get()) {
      replay.session->instruments = std::move(r->instruments);
      replay.instruments_stepped_on = r->computed_on;
      replay.slowest_recompute_ms = std::max(replay.slowest_recompute_ms, r->compute_ms);
    }
  }
  if (replay.recompute.pending() || replay.heading_turns.empty()) return;
  const Replay::HeadingTurn turn = replay.heading_turns.front();
  replay.heading_turns.erase(replay.heading_turns.begin());
  turn_heading_indicator_at(*this, turn.t_s, turn.notches);
}

void Cockpit::toggle_instrument_mode() {
  if (knobs_held_by_lesson()) return;
  EditorSession& ed = *editor_pane.editor;
  const bool real = ed.instrument_setup().mode == InstrumentMode::Real;
  ed.set_instrument_mode(real ? InstrumentMode::Ideal : InstrumentMode::Real);
  editor_pane.set_status(real ? "Ideal instruments (the seed's readings)" : "Real instruments");
}

void Cockpit::fail_now(FailureKind kind) {
  if (knobs_held_by_lesson()) return;
  const double t_s = std::round(replay.clock.time() * 10.0) / 10.0;  // the line reads "vacuum@612.3"
  if (!edit_failures(*this, [&](std::vector<Failure>& f) { f.push_back({kind, t_s}); })) return;
  char buf[96];
  std::snprintf(buf, sizeof buf, "Failure: %s from %.1f s", failure_name(kind), t_s);
  editor_pane.set_status(buf);
}

void Cockpit::clear_failures() {
  if (knobs_held_by_lesson()) return;
  if (edit_failures(*this, [](std::vector<Failure>& f) { f.clear(); })) editor_pane.set_status("Failures cleared");
}

bool Cockpit::wheel_at(float x, float y, int notches) {
  for (const gauges::Slot& slot : display.panel_layout.slots) {
    if (is_bar(slot.id) || distance(slot.centre, x, y) > slot.radius) continue;
    if (slot.id == gauges::InstrumentId::Altimeter)
      turn_kollsman(notches);
    else if (slot.id == gauges::InstrumentId::HeadingIndicator)
      turn_heading_indicator(notches);
    else
      return false;
    return true;
  }
  return false;
}

}  // namespace gyropanel::window
