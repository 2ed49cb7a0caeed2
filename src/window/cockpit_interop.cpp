// The cockpit's side of interop: File > Export, a recorded track dropped on the window, and
// the recorded fixes the Path tab draws over an imported flight.
#include <imgui.h>

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "gyropanel/document/atomic_file.hpp"
#include "gyropanel/interop/export_build.hpp"
#include "gyropanel/interop/recorded_track.hpp"
#include "gyropanel/interop/track_import.hpp"
#include "gyropanel/window/cockpit.hpp"
#include "gyropanel/window/editor_panel.hpp"
#include "gyropanel/window/path_box.hpp"

namespace gyropanel::window {

namespace fs = std::filesystem;

namespace {

constexpr double kExportEvery_s = 1.0;  // as `gyropanel export` without --every
constexpr const char* kExportPopup = "Export the flight";

std::string base_name(const std::string& path) { return fs::path(path).filename().string(); }

std::string absolute_path(const std::string& path) {
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return (abs.empty() ? fs::path(path) : abs).generic_string();
}

// "442 fixes read (gpx), 19 maneuvers, max deviation 24.9 m horizontal, 6.3 m vertical": one
// line that fits over the panel (what was dropped is said only when something was).
std::string import_summary(const interop::TrackImport& r, interop::TrackFormat format) {
  char buf[256];
  const int dropped = r.dropped.total();
  std::snprintf(buf, sizeof buf,
                "%zu fixes read (%s%s), %d maneuvers, max deviation %.1f m horizontal, %.1f m vertical", r.fixes_read,
                interop::track_format_name(format),
                dropped ? (", " + std::to_string(dropped) + " dropped").c_str() : "", r.plan.maneuver_count(),
                r.deviation.max_horizontal_m, r.deviation.max_vertical_m);
  return buf;
}

std::vector<std::string> import_errors(const std::string& path, const interop::TrackImport& r) {
  std::vector<std::string> lines;
  for (const Diagnostic& d : r.diagnostics)
    if (d.severity == Severity::Error) lines.push_back(format_diagnostic(d));
  if (r.failure == interop::TrackImport::Failure::TooFewFixes) lines.push_back(interop::too_few_fixes_text(path, r));
  if (r.failure == interop::TrackImport::Failure::NoReadBack) lines.push_back("the fitted table does not read back");
  return lines;
}

}  // namespace

bool is_track_file(const std::string& path) { return interop::track_format_of_file(path).has_value(); }

std::string refused_save_over_track(const std::string& path) {
  const std::optional<interop::TrackFormat> format = interop::track_format_of_file(path);
  if (!format) return {};
  std::string upper = interop::track_format_name(*format);
  for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
  return base_name(path) + " is a recorded track (" + upper +
         "), not a maneuver table: the table is not saved over it. Save it as a new .csv file.";
}

std::string table_path_beside(const std::string& track_path) {
  fs::path table = fs::path(track_path).replace_extension(".csv");
  if (table == fs::path(track_path))  // a track that is a CSV of fixes: not over it
    table.replace_filename(table.stem().string() + "-table.csv");
  return table.string();
}

bool Cockpit::import_track(const std::string& path) {
  const std::optional<interop::TrackFormat> format = interop::track_format_of_file(path);
  if (!format) {
    dialogs.show_error("Cannot import " + path,
                       {"not a track file (GPX, IGC, KML, ACMI, or a CSV whose header names latitude and longitude)"});
    return false;
  }
  if (importing.job.running()) {  // one at a time: the user drops the second again when it is done
    editor_pane.set_status("Still importing " + base_name(importing.job.path()) + ": " + base_name(path) +
                           " is not imported; open it again once this import is done");
    return false;
  }
  const std::string table_name = fs::path(table_path_beside(path)).filename().string();
  importing.ready.reset();
  importing.revision = editor_pane.editor->doc().revision();
  importing.shown_s = -1;
  importing.job.start({path, *format, absolute_path(path), table_name});
  update_import();  // the status line says it at once
  return true;
}

void Cockpit::update_import() {
  std::optional<TrackImportDone> done = importing.job.take();
  if (!done) {
    if (!importing.job.running()) return;
    const long seconds = long(importing.job.elapsed_s());
    if (seconds == importing.shown_s) return;  // a knob's answer stays until the next second
    importing.shown_s = seconds;
    editor_pane.set_status("Importing " + base_name(importing.job.path()) + "... " + std::to_string(seconds) +
                           " s (the flight on show goes on)");
    return;
  }
  if (done->cancelled()) {
    editor_pane.set_status("The import of " + base_name(done->request.path) + " was stopped");
    return;
  }
  // Edits made while the fit ran are not dropped without the question any open asks.
  const EditorSession& ed = *editor_pane.editor;
  if (done->result.ok() && ed.dirty() && ed.doc().revision() != importing.revision) {
    const std::string path = done->request.path;
    editor_pane.set_status(base_name(path) +
                           " is fitted: its table opens once the edits made meanwhile are saved "
                           "or discarded");
    importing.ready = std::move(done);
    guarded({Step::ApplyImport, path});
    return;
  }
  apply_import(std::move(*done));
}

bool Cockpit::apply_import(TrackImportDone done) {
  const std::string& path = done.request.path;
  const interop::TrackImport& r = done.result;
  if (!r.ok()) {
    dialogs.show_error("Cannot import " + path, import_errors(path, r));
    editor_pane.set_status("");
    return false;
  }
  close_lesson();  // a lesson opened while the fit ran ends, as any other flight opened ends it
  editor_pane.editor->set_pilot_actions({});  // the knobs belong to the flight flown before
  editor_pane.editor->new_from_text(r.table_text, done.request.table_name);
  editor_pane.table_ui.reset();
  prefs.settings.show_side_pane = true;
  pane_tab_request = "Path";  // the fitted path over the fixes
  editor_pane.set_status("Imported " + base_name(path) + ": " + import_summary(r, done.request.format) +
                         " (Save As keeps it)");
  return true;
}

std::vector<std::string> track_read_errors(const std::string& path) {
  const std::optional<interop::TrackFormat> format = interop::track_format_of_file(path);
  if (!format) return {path + ": error: not a track file"};
  const std::atomic<bool> stop_before_the_fit{true};
  const interop::TrackImport r = interop::import_track(path, *format, interop::FitTolerance{}, path, path, "", {},
                                                       std::nullopt, {}, &stop_before_the_fit);
  return r.failure == interop::TrackImport::Failure::Cancelled ? std::vector<std::string>{} : import_errors(path, r);
}

bool Cockpit::export_flight(const std::string& path) {
  const std::string format = interop::export_format_of_path(path);
  std::string& error = dialogs.export_box.error;
  if (format.empty() || format == "csv") {
    error = format.empty() ? "End the name with .kml, .gpx, .igc or .acmi: the extension is the format."
                           : "CSV is exported by the command line: gyropanel export FLIGHT --format csv --out FILE";
    return false;
  }
  if (!replay.session || replay.session->preview) {
    error = "The flight is still being simulated; export it in a moment.";
    return false;
  }
  const FlightSession& s = *replay.session;
  const FlightSettings settings = replay.instruments.settings.applied_to(s.plan().settings);
  const std::vector<double> times = interop::export_sample_times(format, settings, s.duration_s(), kExportEvery_s);
  const std::optional<std::string> text =
      interop::export_text(format, interop::build_export_flight(*s.trajectory, *s.instruments, settings, times));
  SaveOptions options;
  options.keep_backup = false;  // an export is made again from the table, not edited
  const SaveResult saved = save_file_atomically(path, *text, options);
  if (!saved.ok) {
    error = saved.message;
    editor_pane.set_status(saved.message);
    return false;
  }
  error.clear();
  editor_pane.set_status("Exported " + editor_pane.editor->name() + " to " + saved.saved_path + " (" +
                         std::to_string(times.size()) + " samples)");
  return true;
}

const std::vector<Vec3>* Cockpit::recorded_fixes() {
  if (!replay.session) return nullptr;
  const FlightSettings& settings = replay.session->plan().settings;
  const std::string table_path = editor_pane.editor->doc().file_path();
  const std::string track = interop::recorded_track_path(settings, table_path);
  char origin[96];
  std::snprintf(origin, sizeof origin, "|%.9f|%.9f|%.3f", settings.environment.origin_lat_deg,
                settings.environment.origin_lon_deg, settings.environment.field_elevation_m);
  const std::string key = track + origin;
  if (key != analysis.recorded_key) {  // a new flight or track setting: read it once
    analysis.recorded_key = key;
    analysis.recorded.reset();
    analysis.recorded_note.clear();
    std::string why;
    if (!track.empty()) analysis.recorded = interop::recorded_fixes_in_frame(settings, table_path, &why);
    if (!track.empty() && !analysis.recorded) analysis.recorded_note = "The recorded track is not drawn: " + why;
  }
  return analysis.recorded ? &*analysis.recorded : nullptr;
}

// ---------------------------------------------------------------- the Export dialog

namespace {

std::string default_export_path(const EditorSession& ed) {
  if (ed.has_file()) return fs::path(ed.doc().file_path()).replace_extension(".kml").string();
  std::error_code ec;
  const fs::path dir = fs::current_path(ec);  // a folder removed under us: a bare name
  return (dir / fs::path(ed.name().substr(0, ed.name().find(' ')))).replace_extension(".kml").string();
}

}  // namespace

void export_dialog(Cockpit& app) {
  Dialogs::ExportBox& box = app.dialogs.export_box;
  if (box.requested && !ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) {
    box.requested = false;
    box.path = default_export_path(*app.editor_pane.editor);
    box.confirm.clear();
    box.error.clear();
    app.dialogs.open.completion = {};
    ImGui::OpenPopup(kExportPopup);
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.35f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(kExportPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("Export the flight as replayed to (.kml, .gpx, .igc or .acmi):");
  bool go = path_box(box.path, app.dialogs.open.completion, 8, kExportFileTypes);
  std::error_code ec;
  const bool exists = !box.path.empty() && fs::exists(box.path, ec);
  if (exists && box.confirm == box.path)
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "%s exists: Export again to replace it.", box.path.c_str());
  if (!box.error.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 36.0f);
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", box.error.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::Separator();
  if (ImGui::Button("Export")) go = true;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || app.dialogs.escape_pressed();
  if (go && !box.path.empty()) {
    if (exists && box.confirm != box.path && !interop::export_format_of_path(box.path).empty())
      box.confirm = box.path;  // ask once
    else if (app.export_flight(box.path))
      ImGui::CloseCurrentPopup();
  }
  if (cancel) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

}  // namespace gyropanel::window
