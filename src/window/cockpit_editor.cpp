// The cockpit's side of the table editor: opening through the editor, the question before
// unsaved edits would be dropped, Save and Save As, recovery at start, a file changed on disk,
// and the trajectories the background simulation sends back.
#include <SDL.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <utility>

#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/window/cockpit.hpp"
#include "gyropanel/window/editor_panel.hpp"
#include "gyropanel/window/path_box.hpp"

namespace gyropanel::window {

// ---------------------------------------------------------------- operations

bool Cockpit::open_flight(const std::string& path, bool remember, bool builtin) {
  if (!builtin && lesson::is_lesson_path(path)) {  // File > Open, a drop, the recent files
    if (!open_lesson(path)) return false;
    if (remember) add_recent_file(prefs.settings, path);
    return true;
  }
  close_lesson();  // another flight ends the lesson
  // A recorded track is imported, whichever way it was chosen, and never listed as a table
  // (a track listed by a version before this one leaves the list when chosen).
  if (!builtin && is_track_file(path)) {
    remove_recent_file(prefs.settings, path);
    return import_track(path);
  }
  // The knobs turned belong to the flight being flown: another table starts without them.
  std::vector<PilotAction> actions = editor_pane.editor->instrument_setup().actions;
  editor_pane.editor->set_pilot_actions({});
  const auto failed = [&](std::string title, std::vector<std::string> lines) {
    editor_pane.editor->set_pilot_actions(std::move(actions));
    dialogs.show_error(std::move(title), std::move(lines));
    return false;
  };
  if (builtin) {
    if (!editor_pane.editor->open_builtin(path))
      return failed("Cannot open " + path, {path + " is not a built-in flight"});
  } else {
    const EditorSession::OpenResult r = editor_pane.editor->open(path);
    if (!r.ok) return failed("Cannot open " + path, {r.message});
  }
  editor_pane.table_ui.reset();
  if (!editor_pane.editor->has_valid_plan()) {
    prefs.settings.show_side_pane = true;
    pane_tab_request = "Table";
    editor_pane.set_status(not_flown_note() + ": fix the table to fly it");
  } else {
    editor_pane.set_status("Opened " + editor_pane.editor->name());
  }
  if (remember && editor_pane.editor->has_file())
    add_recent_file(prefs.settings, editor_pane.editor->doc().file_path());
  return true;
}

std::string Cockpit::not_flown_note() const {
  const EditorSession& ed = *editor_pane.editor;
  if (ed.has_flown() || ed.has_valid_plan() || !replay.session) return {};
  int errors = 0;
  for (const CellDiagnostic& d : ed.validation().diagnostics) errors += d.diagnostic.severity == Severity::Error;
  return ed.name() + " is not flown (" + std::to_string(errors) + (errors == 1 ? " error" : " errors") +
         "); the panel flies " + replay.session->source;
}

void Cockpit::guarded(Pending p) {
  if (p.step == Step::None) return;
  if (editor_pane.editor && editor_pane.editor->dirty()) {
    dialogs.unsaved.pending = std::move(p);
    dialogs.unsaved.requested = true;
    return;
  }
  run(p);
}

void Cockpit::run(const Pending& p) {
  switch (p.step) {
    case Step::None: break;
    case Step::Quit:
      quit = true;
      stop_import();
      break;
    case Step::Open: open_flight(p.path, p.remember); break;
    case Step::OpenBuiltin: open_flight(p.path, false, true); break;
    case Step::Import: import_track(p.path); break;
    case Step::ApplyImport:
      if (importing.ready) apply_import(*std::exchange(importing.ready, std::nullopt));
      break;
    case Step::New:
      editor_pane.editor->new_from_template();
      editor_pane.table_ui.reset();
      prefs.settings.show_side_pane = true;
      pane_tab_request = "Table";
      editor_pane.set_status("A new flight from the template: edit it, then Save As");
      break;
  }
}

namespace {

// Saved with errors (nothing the instructor wrote is lost), but said: how many, and where the
// first one is, as the table's list shows it.
std::string errors_note(const EditorSession& ed) {
  int errors = 0;
  const Diagnostic* first = nullptr;
  for (const CellDiagnostic& d : ed.validation().diagnostics) {
    if (d.diagnostic.severity != Severity::Error) continue;
    ++errors;
    if (!first) first = &d.diagnostic;
  }
  if (!first) return {};
  std::string where = first->line > 0 ? "line " + std::to_string(first->line) : std::string("the file");
  if (first->line > 0 && first->column > 0) where += ", column " + std::to_string(first->column);
  return "; it has " + std::to_string(errors) + (errors == 1 ? " error" : " errors") + ", the first at " + where +
         ": " + first->message + (ed.has_valid_plan() ? " (the panel flies the last valid table)" : "");
}

}  // namespace

bool Cockpit::save(const Pending& then) {
  if (!editor_pane.editor->has_file()) {  // the built-in flight or a new one: choose a file
    dialogs.save_as.then = then;
    dialogs.save_as.requested = true;
    return false;
  }
  const std::string refused = refused_save_over_track(editor_pane.editor->doc().file_path());
  if (!refused.empty()) {  // a track opened as a table before: keep the recording
    dialogs.show_error("Cannot save " + editor_pane.editor->name(), {refused});
    editor_pane.set_status(refused);
    return false;
  }
  const SaveResult r = editor_pane.editor->save();
  if (!r.ok) {
    dialogs.show_error("Cannot save " + editor_pane.editor->name(), {r.message});
    editor_pane.set_status(r.message);
    return false;
  }
  const auto base = [](const std::string& p) { return std::filesystem::path(p).filename().string(); };
  editor_pane.set_status("Saved " + base(r.saved_path) +
                         (r.backup_path.empty() ? "" : " (the previous version is " + base(r.backup_path) + ")") +
                         errors_note(*editor_pane.editor));
  run(then);
  return true;
}

bool Cockpit::save_as(const std::string& path) {
  if (std::string refused = refused_save_over_track(path); !refused.empty()) {
    editor_pane.set_status(refused);
    dialogs.save_as.error = std::move(refused);
    return false;
  }
  const SaveResult r = editor_pane.editor->save_as(path);
  if (!r.ok) {
    dialogs.save_as.error = r.message;
    editor_pane.set_status(r.message);
    return false;
  }
  dialogs.save_as.error.clear();
  add_recent_file(prefs.settings, path);
  editor_pane.set_status("Saved " + r.saved_path + errors_note(*editor_pane.editor));
  const Pending then = std::exchange(dialogs.save_as.then, Pending{});
  run(then);
  return true;
}

void Cockpit::undo() {
  if (undo_lesson_edit()) return;  // in a lesson, the instructor's added question first
  const std::string label = editor_pane.editor->history().undo_label();
  if (editor_pane.editor->undo()) editor_pane.set_status("Undone: " + label);
}

void Cockpit::redo() {
  const std::string label = editor_pane.editor->history().redo_label();
  if (editor_pane.editor->redo()) editor_pane.set_status("Redone: " + label);
}

void EditorPane::set_status(std::string text) {
  status = std::move(text);
  status_until = (ImGui::GetCurrentContext() ? ImGui::GetTime() : 0.0) + 6.0;
}

void Replay::adopt(SimResult&& r, const std::string& flight_name) {
  const bool fresh = r.tag == EditorSession::kNewTable;
  adopt_result(std::move(r), session, clock, flight_name);
  if (fresh) clock.play();
}

void Cockpit::update_editor() {
  editor_pane.editor->tick(std::chrono::steady_clock::now());
  // In a lesson the panel flies the lesson's flight; the table's new trajectories wait for its end.
  if (std::optional<SimResult> r = lesson_pane.run ? std::nullopt : editor_pane.editor->take_result()) {
    const RealInstruments* before = replay.session ? replay.session->instruments.get() : nullptr;
    const bool same_table = r->tag == EditorSession::kEdit;
    replay.adopt(std::move(*r), editor_pane.editor->name());
    if (replay.session && replay.session->instruments.get() != before) instruments_replaced(same_table);
  }
  update_instruments();
  if (editor_pane.editor->take_reloaded())
    editor_pane.set_status(editor_pane.editor->name() + " was changed on disk: reloaded");
  const std::string note = not_flown_note();
  if (lesson_pane.run)
    display.set_title("gyropanel - lesson: " + lesson_pane.run->lesson().title);
  else
    display.set_title(editor_pane.editor->window_title() + (note.empty() ? "" : " - " + note));
}

float Cockpit::side_pane_width(float ww) const {
  if (!prefs.settings.show_side_pane) return 0.0f;
  const float splitter = std::round(8.0f * display.ui_scale);
  const float w = std::clamp(float(prefs.settings.side_pane_width), 260.0f, std::max(260.0f, ww - 240.0f));
  return std::min(w + splitter, ww - 40.0f);
}

bool Dialogs::escape_pressed() {
  if (ImGui::IsWindowAppearing()) return false;  // the key that opened this dialog
  const bool pressed = key_escape || ImGui::IsKeyPressed(SDL_SCANCODE_ESCAPE, false);
  if (pressed) key_escape = false;
  return pressed;
}

bool Dialogs::enter_pressed() {
  if (ImGui::IsWindowAppearing()) return false;
  const bool pressed =
      key_enter || ImGui::IsKeyPressed(SDL_SCANCODE_RETURN, false) || ImGui::IsKeyPressed(SDL_SCANCODE_KP_ENTER, false);
  if (pressed) key_enter = false;
  return pressed;
}

void Dialogs::show_error(std::string title, std::vector<std::string> lines) {
  error.title = std::move(title);
  error.lines = std::move(lines);
  error.requested = true;
}

// ---------------------------------------------------------------- dialogs

namespace {

constexpr const char* kUnsavedPopup = "Unsaved changes";
constexpr const char* kSaveAsPopup = "Save the table as";
constexpr const char* kRecoveryPopup = "Restore unsaved edits?";
constexpr const char* kDiskPopup = "The file changed on disk";
constexpr const char* kRemovedPopup = "The file is gone";
constexpr const char* kNotTextPopup = "The file is no longer text";

bool any_popup() { return ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId); }

void centre_next(float y = 0.4f) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * y), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
}

std::string doing(const Cockpit::Pending& p) {
  switch (p.step) {
    case Cockpit::Step::Quit: return "before quitting";
    case Cockpit::Step::Open:
    case Cockpit::Step::OpenBuiltin: return "before opening " + p.path;
    case Cockpit::Step::New: return "before starting a new flight";
    case Cockpit::Step::Import: return "before importing " + p.path;
    case Cockpit::Step::ApplyImport: return "before opening the table imported from " + p.path;
    case Cockpit::Step::None: break;
  }
  return "";
}

void unsaved_dialog(Cockpit& app) {
  if (app.dialogs.unsaved.requested && !any_popup()) {
    app.dialogs.unsaved.requested = false;
    ImGui::OpenPopup(kUnsavedPopup);
  }
  centre_next();
  if (!ImGui::BeginPopupModal(kUnsavedPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s has unsaved changes.", app.editor_pane.editor->name().c_str());
  ImGui::Text("Save them %s?", doing(app.dialogs.unsaved.pending).c_str());
  ImGui::Separator();
  const Cockpit::Pending p = app.dialogs.unsaved.pending;
  if (ImGui::Button("Save") || app.dialogs.enter_pressed()) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    app.save(p);  // then runs p; without a file it asks where first
    return;
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard")) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    app.run(p);
    return;
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || app.dialogs.escape_pressed()) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

std::string default_save_path(const EditorSession& ed) {
  if (ed.has_file() && refused_save_over_track(ed.doc().file_path()).empty()) return ed.doc().file_path();
  const std::string& track = ed.doc().settings().track;  // an import's: the track's absolute path
  if (!ed.has_file() && std::filesystem::path(track).is_absolute()) return table_path_beside(track);
  if (ed.has_file()) return table_path_beside(ed.doc().file_path());
  std::error_code ec;
  std::string dir = std::filesystem::current_path(ec).string();
  std::string name = ed.name().substr(0, ed.name().find(' '));  // "flight1.csv", "untitled.csv", an import's
  return (dir.empty() ? "" : dir + "/") + name;
}

void save_as_dialog(Cockpit& app) {
  if (app.dialogs.save_as.requested && !any_popup()) {
    app.dialogs.save_as.requested = false;
    app.dialogs.save_as.path = default_save_path(*app.editor_pane.editor);
    app.dialogs.save_as.confirm.clear();
    app.dialogs.open.completion = {};
    app.dialogs.save_as.error.clear();
    ImGui::OpenPopup(kSaveAsPopup);
  }
  centre_next(0.35f);
  if (!ImGui::BeginPopupModal(kSaveAsPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("Save the table to (Tab completes):");
  bool go = path_box(app.dialogs.save_as.path, app.dialogs.open.completion, 8, kTableFileTypes);
  std::error_code ec;
  const bool exists = !app.dialogs.save_as.path.empty() && std::filesystem::exists(app.dialogs.save_as.path, ec) &&
                      app.dialogs.save_as.path != app.editor_pane.editor->doc().file_path();
  if (exists && app.dialogs.save_as.confirm == app.dialogs.save_as.path)
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "%s exists: Save again to replace it (it is kept as .bak).",
                       app.dialogs.save_as.path.c_str());
  if (!app.dialogs.save_as.error.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 36.0f);
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", app.dialogs.save_as.error.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::Separator();
  if (ImGui::Button("Save")) go = true;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || app.dialogs.escape_pressed();
  if (go && !app.dialogs.save_as.path.empty()) {
    if (exists && app.dialogs.save_as.confirm != app.dialogs.save_as.path &&
        refused_save_over_track(app.dialogs.save_as.path).empty()) {  // a track: refused at once, not asked
      app.dialogs.save_as.confirm = app.dialogs.save_as.path;         // ask once
    } else if (app.save_as(app.dialogs.save_as.path)) {
      ImGui::CloseCurrentPopup();
    }
  }
  if (cancel) {
    app.dialogs.save_as.then = {};
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

std::string local_time(std::int64_t unix_ns) {
  const std::time_t t = std::time_t(unix_ns / 1'000'000'000);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  return buf;
}

void recovery_dialog(Cockpit& app) {
  if (app.dialogs.recovery_offers.empty()) return;
  if (!ImGui::IsPopupOpen(kRecoveryPopup)) {
    if (any_popup()) return;
    ImGui::OpenPopup(kRecoveryPopup);
  }
  centre_next();
  if (!ImGui::BeginPopupModal(kRecoveryPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const RecoveryEntry& e = app.dialogs.recovery_offers.front();
  ImGui::TextUnformatted("gyropanel did not quit normally last time.");
  if (e.document_path.empty())
    ImGui::Text("A new flight that was never saved was being edited.");
  else
    ImGui::Text("%s had unsaved edits.", e.document_path.c_str());
  ImGui::Text("They were written aside at %s.", local_time(e.written_unix_ns).c_str());
  if (app.dialogs.recovery_offers.size() > 1)
    ImGui::TextDisabled("(%zu more after this one)", app.dialogs.recovery_offers.size() - 1);
  ImGui::Separator();
  if (ImGui::Button("Restore")) {
    app.editor_pane.editor->restore(e);
    app.editor_pane.table_ui.reset();
    app.prefs.settings.show_side_pane = true;
    app.pane_tab_request = "Table";
    app.editor_pane.set_status("Restored the unsaved edits of " + app.editor_pane.editor->name() +
                               ": save them to keep them");
    // The others stay on disk for the next start: restoring another would drop these edits.
    app.dialogs.recovery_offers.clear();
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard")) {
    EditorSession::decline(e);
    app.dialogs.recovery_offers.erase(app.dialogs.recovery_offers.begin());
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void disk_dialogs(Cockpit& app) {
  EditorSession& ed = *app.editor_pane.editor;
  const EditorSession::DiskNotice n = ed.disk_notice();
  const char* id = n == EditorSession::DiskNotice::ChangedWhileDirty ? kDiskPopup
                   : n == EditorSession::DiskNotice::Removed         ? kRemovedPopup
                   : n == EditorSession::DiskNotice::NotText         ? kNotTextPopup
                                                                     : nullptr;
  if (id && !ImGui::IsPopupOpen(id) && !any_popup()) ImGui::OpenPopup(id);
  centre_next();
  if (ImGui::BeginPopupModal(kDiskPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s was changed on disk by another program,", ed.doc().file_path().c_str());
    ImGui::TextUnformatted("and the table here has unsaved edits.");
    ImGui::Separator();
    if (ImGui::Button("Reload the file (drop my edits)")) {
      if (ed.reload_from_disk()) app.editor_pane.set_status("Reloaded " + ed.name());
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Keep my edits") || app.dialogs.escape_pressed()) {
      ed.keep_edits();
      app.editor_pane.set_status("Kept your edits: saving replaces the file on disk");
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  centre_next();
  if (ImGui::BeginPopupModal(kRemovedPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s was deleted or renamed.", ed.doc().file_path().c_str());
    ImGui::TextUnformatted("The table stays in the editor; Save writes the file again.");
    if (ImGui::Button("OK") || app.dialogs.escape_pressed() || app.dialogs.enter_pressed()) {
      ed.dismiss_notice();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  centre_next();
  if (ImGui::BeginPopupModal(kNotTextPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s was changed on disk, and it is no longer a text table:", ed.doc().file_path().c_str());
    ImGui::TextUnformatted(ed.disk_problem().c_str());
    ImGui::TextUnformatted("The table stays in the editor; Save writes it back as UTF-8 text.");
    if (ImGui::Button("OK") || app.dialogs.escape_pressed() || app.dialogs.enter_pressed()) {
      ed.dismiss_notice();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace

void draw_editor_dialogs(Cockpit& app) {
  recovery_dialog(app);
  unsaved_dialog(app);
  save_as_dialog(app);
  disk_dialogs(app);
}

}  // namespace gyropanel::window
