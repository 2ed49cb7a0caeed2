#include "gyropanel/session/editor_session.hpp"

#include <algorithm>
#include <filesystem>

#include "gyropanel/model/embedded.hpp"
#include "gyropanel/model/table_reader.hpp"

namespace gyropanel::session {

namespace {

std::string base_name(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

EditorSession::EditorSession(Config config)
    : config_(std::move(config)),
      store_(config_.recovery_dir.empty() ? RecoveryStore::default_dir() : config_.recovery_dir,
             config_.recovery_interval),
      watch_(std::string(), config_.watch_settle_polls) {}

EditorSession::~EditorSession() = default;

// ---------------------------------------------------------------- opening

EditorSession::OpenResult EditorSession::open(const std::string& path) {
  std::error_code ec;
  const auto builtin = embedded_file(path);
  if (builtin && !std::filesystem::exists(path, ec)) {
    loaded(TableDocument::from_text(*builtin), path, true, true);
    watch_.stop();
    return {true, {}};
  }
  ReadResult r = read_whole_file(path, kMaxTableFileBytes);
  if (!r.ok) return {false, r.message};
  // Not text: its "cells" would be garbage, and saving them would ruin the file.
  if (const std::optional<Diagnostic> d = find_not_text(r.bytes, path)) return {false, format_diagnostic(*d)};
  loaded(TableDocument::from_text(r.bytes, path), {}, true, true);
  watch_.watch(path);
  return {true, {}};
}

bool EditorSession::open_builtin(const std::string& name) {
  const auto text = embedded_file(name);
  if (!text) return false;
  loaded(TableDocument::from_text(*text), name, true, true);
  watch_.stop();
  return true;
}

void EditorSession::new_from_template() {
  loaded(TableDocument::new_from_template(), {}, false, true);
  watch_.stop();
}

void EditorSession::new_from_text(std::string_view text, std::string unsaved_name) {
  loaded(TableDocument::from_text(text), {}, false, true);
  doc_.set_unsaved_name(std::move(unsaved_name));
  watch_.stop();
}

void EditorSession::loaded(TableDocument doc, std::string builtin_name, bool saved, bool fresh) {
  doc_ = std::move(doc);
  history_.clear(saved);
  builtin_name_ = std::move(builtin_name);
  doc_.set_unsaved_name(builtin_name_);  // a built-in flight's messages say which one
  ++epoch_;
  notice_ = DiskNotice::None;
  last_poll_.reset();
  if (fresh) fresh_table_ = true;
  simulated_revision_ = ~std::uint64_t(0);
  resimulate(kEdit);
}

std::vector<RecoveryEntry> EditorSession::recoverable() const { return store_.find_recoverable(); }

void EditorSession::restore(const RecoveryEntry& entry) {
  loaded(TableDocument::from_text(entry.text, entry.document_path), {}, false, true);
  store_.write_now(doc_);  // ours first: a crash now still leaves the edits somewhere
  RecoveryStore::remove(entry);
  if (entry.document_path.empty())
    watch_.stop();
  else
    watch_.watch(entry.document_path);
}

// ---------------------------------------------------------------- the table

std::string EditorSession::name() const {
  if (is_builtin()) return base_name(builtin_name_) + " (built-in)";
  return base_name(doc_.display_name());  // the file, else "untitled.csv" or an import's name
}

std::string EditorSession::window_title() const {
  // ASCII: SDL puts the title through the C locale on X11, which garbles a dash or a bullet.
  return "gyropanel - " + name() + (dirty() ? " *" : "");
}

// ---------------------------------------------------------------- edits

bool EditorSession::edited(Change undo, EditHistory::Merge merge, bool structural) {
  if (undo.empty()) return false;
  history_.record(std::move(undo), merge);
  if (structural) ++epoch_;
  resimulate(kEdit);
  return true;
}

bool EditorSession::set_cell(std::size_t row, std::size_t column, std::string text) {
  return edited(doc_.set_cell(row, column, std::move(text)), EditHistory::Merge::Typing, false);
}

bool EditorSession::set_note(std::size_t row, std::string text) {
  const std::size_t columns = doc_.column_count();
  Change c = doc_.set_note(row, std::move(text));
  return edited(std::move(c), EditHistory::Merge::Typing, doc_.column_count() != columns);
}

bool EditorSession::rename_column(std::size_t column, std::string name) {
  return edited(doc_.rename_column(column, std::move(name)), EditHistory::Merge::No, true);
}
bool EditorSession::insert_row(std::size_t at) { return edited(doc_.insert_row(at), EditHistory::Merge::No, true); }
bool EditorSession::duplicate_row(std::size_t row) {
  return edited(doc_.duplicate_row(row), EditHistory::Merge::No, true);
}
bool EditorSession::delete_row(std::size_t row) { return edited(doc_.delete_row(row), EditHistory::Merge::No, true); }
bool EditorSession::move_row(std::size_t from, std::size_t to) {
  return edited(doc_.move_row(from, to), EditHistory::Merge::No, true);
}
bool EditorSession::add_column(ColumnKind kind) { return edited(doc_.add_column(kind), EditHistory::Merge::No, true); }
bool EditorSession::remove_column(std::size_t column) {
  return edited(doc_.remove_column(column), EditHistory::Merge::No, true);
}
bool EditorSession::fit_row_to_header(std::size_t row) {
  return edited(doc_.fit_row_to_header(row), EditHistory::Merge::No, true);
}

bool EditorSession::set_settings(const FlightSettings& settings) {
  return edited(doc_.set_settings(settings), EditHistory::Merge::No, true);
}

bool EditorSession::undo() {
  if (!history_.undo(doc_)) return false;
  ++epoch_;
  resimulate(kEdit);
  return true;
}

bool EditorSession::redo() {
  if (!history_.redo(doc_)) return false;
  ++epoch_;
  resimulate(kEdit);
  return true;
}

// ---------------------------------------------------------------- saving

SaveResult EditorSession::save() {
  if (!has_file()) {
    SaveResult r;
    r.error = SaveError::Other;
    r.message = name() + " has no file yet: use Save As to choose where to save it";
    return r;
  }
  const std::string bytes = doc_.serialize();
  SaveResult r = save_file_atomically(doc_.file_path(), bytes);
  if (r.ok) {
    history_.mark_saved();
    watch_.acknowledge(r.stamp, bytes);
    store_.discard();
    notice_ = DiskNotice::None;
  }
  return r;
}

SaveResult EditorSession::save_as(const std::string& path) {
  const std::string bytes = doc_.serialize();
  SaveResult r = save_file_atomically(path, bytes);
  if (!r.ok) return r;  // the table keeps its old file (or none)
  doc_.set_file_path(path);
  builtin_name_.clear();
  history_.mark_saved();
  watch_.watch(path);
  watch_.acknowledge(r.stamp, bytes);
  store_.discard();
  notice_ = DiskNotice::None;
  last_poll_.reset();
  return r;
}

// ---------------------------------------------------------------- every frame

void EditorSession::tick(Clock::time_point now) {
  store_.maybe_write(now, doc_, history_.dirty());
  if (!has_file() || notice_ == DiskNotice::ChangedWhileDirty) return;
  if (last_poll_ && now - *last_poll_ < config_.watch_interval) return;
  last_poll_ = now;
  poll_disk_now();
}

void EditorSession::poll_disk_now() {
  if (!has_file()) return;
  switch (watch_.poll()) {
    case DiskChange::None: break;
    case DiskChange::Modified:
      if (!dirty()) {
        if (reload_from_disk()) reloaded_ = true;
      } else {
        notice_ = DiskNotice::ChangedWhileDirty;
      }
      break;
    case DiskChange::Removed:
      notice_ = DiskNotice::Removed;
      history_.mark_unsaved();  // the table is no longer on disk: Save writes it again
      break;
  }
}

bool EditorSession::reload_from_disk() {
  const std::string path = doc_.file_path();
  if (path.empty()) return false;
  ReadResult r = read_whole_file(path, kMaxTableFileBytes);
  if (!r.ok) {
    notice_ = DiskNotice::Removed;
    return false;
  }
  if (const std::optional<Diagnostic> d = find_not_text(r.bytes, path)) {
    disk_problem_ = format_diagnostic(*d);
    notice_ = DiskNotice::NotText;
    watch_.acknowledge_disk();  // told once; a later change is looked at again
    history_.mark_unsaved();    // the file no longer holds this table: Save writes it again
    return false;
  }
  loaded(TableDocument::from_text(r.bytes, path), {}, true, false);  // the replay keeps its time
  watch_.acknowledge_disk();
  return true;
}

void EditorSession::keep_edits() {
  watch_.acknowledge_disk();
  history_.mark_unsaved();  // undoing back to what was saved no longer matches the disk
  notice_ = DiskNotice::None;
}

// ---------------------------------------------------------------- simulation

void EditorSession::update_profile(const FlightSettings& settings) {
  profile_ = &config_.profile;
  if (config_.profile_given || settings.aircraft.empty()) return;
  auto it = profiles_.find(settings.aircraft);
  if (it == profiles_.end()) {
    // The table's check has found the name or the file; a file that does not read as a
    // profile leaves the flight on Config::profile.
    AircraftLookup found =
        find_aircraft_profile(settings.aircraft, std::filesystem::path(doc_.file_path()).parent_path().string());
    it = profiles_.emplace(settings.aircraft, found.read.ok ? std::move(found.read.profile) : config_.profile).first;
  }
  profile_ = &it->second;
}

void EditorSession::resimulate(int reason) {
  if (doc_.revision() == simulated_revision_) return;
  simulated_revision_ = doc_.revision();
  if (!doc_.validate().ok) return;  // the flight keeps the last valid table
  const std::optional<FlightPlan>& plan = doc_.last_valid_plan();
  if (!plan) return;
  SimJob job;
  job.plan = *plan;
  job.plan.name = name();
  update_profile(plan->settings);
  job.profile = *profile_;
  job.options = config_.sim;
  job.steps_requested = config_.sim.steps_per_maneuver;
  job.options.steps_per_maneuver =
      steps_within_budget(job.plan.maneuver_count(), config_.sim.steps_per_maneuver, config_.max_samples);
  const long long preview =
      steps_within_budget(job.plan.maneuver_count(), config_.sim.steps_per_maneuver, config_.preview_samples);
  const long long full_samples = (long long)job.plan.maneuver_count() * job.options.steps_per_maneuver + 1;
  if (full_samples > 2 * config_.preview_samples && preview < job.options.steps_per_maneuver)
    job.preview_steps = int(preview);
  job.instruments = config_.instruments;
  apply_path_settings(job.plan, job.instruments);  // the command line's --wind is kept
  job.with_views = views_builder_;
  job.tag = fresh_table_ ? kNewTable : reason;
  steps_used_ = job.options.steps_per_maneuver;
  sim_.request(std::move(job));
}

void EditorSession::want_view_data(ViewsBuilder builder) {
  if (views_builder_) return;
  views_builder_ = std::move(builder);
  if (!last_.views) {  // simulate the table again (keeping the replay's time) for them
    simulated_revision_ = ~std::uint64_t(0);
    resimulate(kEdit);
  }
}

std::optional<SimResult> EditorSession::take_result() {
  std::optional<SimResult> r = sim_.take();
  if (!r) return r;
  // The full result after its preview: the replay already restarted for this table.
  if (r->generation == taken_generation_) r->tag = kEdit;
  taken_generation_ = r->generation;
  if (r->tag == kNewTable) fresh_table_ = false;
  std::vector<double> times = std::move(r->sample_times);
  last_ = *r;
  r->sample_times = std::move(times);
  return r;
}

// ---------------------------------------------------------------- ending

void EditorSession::close_cleanly() { store_.discard(); }

bool EditorSession::write_recovery_now() {
  if (!dirty()) {
    store_.discard();
    return false;
  }
  return store_.write_now(doc_);
}

void EditorSession::set_instrument_mode(InstrumentMode mode) {
  if (config_.instruments.mode == mode) return;
  config_.instruments.mode = mode;
  simulated_revision_ = ~std::uint64_t(0);  // the same table, simulated again for the new mode
  resimulate(kEdit);
}

void adopt_result(SimResult&& result, std::optional<FlightSession>& session, ReplayClock& clock,
                  const std::string& source) {
  if (session && session->trajectory == result.trajectory) {  // its views' data, later
    if (result.views) session->views = std::move(result.views);
    return;
  }
  const bool keep_time = session && result.tag == EditorSession::kEdit;
  const double t = clock.time();
  if (!session) session.emplace();
  session->source = source;
  session->trajectory = std::move(result.trajectory);
  session->instruments = std::move(result.instruments);
  // Views coming for this trajectory: the previous ones stay on screen until they arrive.
  if (result.views || !result.views_pending) session->views = std::move(result.views);
  session->preview = result.preview;
  clock.reset(session->duration_s(), std::move(result.sample_times));
  if (keep_time) clock.seek(std::min(t, clock.duration()));
}

}  // namespace gyropanel::session
