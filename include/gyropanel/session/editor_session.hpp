#pragma once
// The instructor's table editor without a window: the open table (TableDocument) with its
// undo history, its recovery file, the watch on its file and the background re-simulation.
// The ImGui panel (editor_panel.cpp) and the cockpit call these operations; the tests drive
// them directly (tests/session/editor_session_test.cpp). No SDL, no ImGui.
//
//   EditorSession ed(config);
//   ed.open("flights/flight3.csv");
//   ed.set_cell(2, 1, "140");            // every edit: undo step, validation, re-simulation
//   every frame: ed.tick(now); if (auto r = ed.take_result()) ...swap the trajectory...
//   ed.save();                           // or save_as(path) for the built-in or a new flight
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gyropanel/document/atomic_file.hpp"
#include "gyropanel/document/edit_history.hpp"
#include "gyropanel/document/file_watch.hpp"
#include "gyropanel/document/recovery.hpp"
#include "gyropanel/document/table_document.hpp"
#include "gyropanel/session/background_sim.hpp"
#include "gyropanel/session/flight_session.hpp"
#include "gyropanel/session/replay_clock.hpp"

namespace gyropanel::session {

class EditorSession {
 public:
  using Clock = std::chrono::steady_clock;

  struct Config {
    AircraftProfile profile;      // --aircraft's, or the trainer for tables without an aircraft setting
    bool profile_given = false;   // --aircraft given: it wins over the tables' '#! aircraft' settings
    SimOptions sim;               // n_p asked for (--steps) and the integrator
    InstrumentSetup instruments;  // the instrument model, the options' settings, the knobs
    std::string recovery_dir;     // "": RecoveryStore::default_dir()
    std::chrono::milliseconds recovery_interval = RecoveryStore::kDefaultInterval;
    std::chrono::milliseconds watch_interval{1000};  // how often the file is looked at
    int watch_settle_polls = 1;
    long long max_samples = kEditorMaxSamples;
    long long preview_samples = kPreviewMaxSamples;  // bigger: a coarse trajectory first
  };

  // Why a trajectory was simulated, as SimResult::tag: a new table starts the replay at 0,
  // an edit or a reload keeps the replay's time.
  enum Reason : int { kNewTable = 0, kEdit = 1 };

  explicit EditorSession(Config config);
  // Ends like a crash would: a recovery file not discarded stays for the next start. Call
  // close_cleanly() on a normal quit.
  ~EditorSession();
  EditorSession(const EditorSession&) = delete;
  EditorSession& operator=(const EditorSession&) = delete;

  // ------------------------------------------------------------ opening
  struct OpenResult {
    bool ok = false;
    std::string message;  // why it could not be read; "" when ok
  };
  // A file: read_whole_file -> TableDocument::from_text -> history.clear -> watch. A path that
  // is no file but a bundled name ("flights/flight1.csv") opens the built-in table, which has
  // no file (saving it is Save As). A table with errors opens too (see validation()); a file
  // that is not text (binary, UTF-16) does not, and the message says why.
  OpenResult open(const std::string& path);
  // A bundled table ("flights/flight1.csv") whatever the working directory holds.
  bool open_builtin(const std::string& name);
  void new_from_template();
  // A table made here (an imported track's fit): new and unsaved, named `unsaved_name`
  // ("KPVU_takeoff.csv") until Save As gives it a file.
  void new_from_text(std::string_view text, std::string unsaved_name);

  // Recovery files left by a crashed session (newest first).
  std::vector<RecoveryEntry> recoverable() const;
  // from_text -> history.clear(false) -> our own recovery file written -> the old one removed.
  void restore(const RecoveryEntry& entry);
  static void decline(const RecoveryEntry& entry) { RecoveryStore::remove(entry); }

  // ------------------------------------------------------------ the table
  const TableDocument& doc() const { return doc_; }
  const Validation& validation() const { return doc_.validate(); }
  bool has_valid_plan() const { return doc_.last_valid_plan().has_value(); }
  // False from opening a table until its first trajectory is taken: until then the cockpit
  // still flies the table before it (for good, while the new one has errors).
  bool has_flown() const { return !fresh_table_; }
  bool dirty() const { return history_.dirty(); }
  bool has_file() const { return !doc_.file_path().empty(); }  // false: Save is Save As
  bool is_builtin() const { return !builtin_name_.empty(); }
  // "flight3.csv", "flight1.csv (built-in)", "untitled.csv".
  std::string name() const;
  // "gyropanel - flight3.csv *" while there are unsaved changes.
  std::string window_title() const;
  // Bumped whenever the table changes other than by typing in a cell (undo, redo, open,
  // reload, row and column edits): the panel drops a cell being typed in.
  std::uint64_t epoch() const { return epoch_; }

  // ------------------------------------------------------------ edits (true: it changed)
  // Typing: consecutive edits of one cell are one undo step until end_typing().
  bool set_cell(std::size_t row, std::size_t column, std::string text);
  void end_typing() { history_.end_typing(); }
  bool set_note(std::size_t row, std::string text);
  bool rename_column(std::size_t column, std::string name);
  bool insert_row(std::size_t at);
  bool duplicate_row(std::size_t row);
  bool delete_row(std::size_t row);
  bool move_row(std::size_t from, std::size_t to);
  bool add_column(ColumnKind kind);
  bool remove_column(std::size_t column);
  bool fit_row_to_header(std::size_t row);
  // The `#!` setting lines above the header, rewritten as one undo step (the document's
  // settings(): what they hold now).
  bool set_settings(const FlightSettings& settings);
  bool undo();
  bool redo();
  const EditHistory& history() const { return history_; }

  // ------------------------------------------------------------ saving
  // The table to its file. Without a file, a failed result asking for Save As.
  SaveResult save();
  // To another file, which becomes the table's file (and is watched) when saved.
  SaveResult save_as(const std::string& path);

  // ------------------------------------------------------------ every frame
  // Writes the recovery file when due, looks at the file on disk once a watch_interval.
  void tick(Clock::time_point now);

  enum class DiskNotice {
    None,
    ChangedWhileDirty,  // ask: reload (dropping the edits) or keep them
    Removed,            // tell: the table stays and Save writes it again
    NotText,            // tell why (disk_problem()): the table stays and Save writes it again
  };
  DiskNotice disk_notice() const { return notice_; }
  // With NotText: the file, the line and the problem ("flight.csv: error: file looks like UTF-16 …").
  const std::string& disk_problem() const { return disk_problem_; }
  // The instructor chose to reload (or tick() did, with no unsaved edits). A file that is no
  // longer text (saved as UTF-16 from a spreadsheet) is not loaded: NotText says why.
  bool reload_from_disk();
  void keep_edits();  // the instructor chose to keep the edits
  void dismiss_notice() { notice_ = DiskNotice::None; }
  // Set when tick() reloaded a changed file by itself (no unsaved edits); cleared on read.
  bool take_reloaded() { return std::exchange(reloaded_, false); }
  // Looks at the file now rather than at the next interval (tests, focus gained).
  void poll_disk_now();

  // ------------------------------------------------------------ simulation
  // The result of the newest simulation, once. Results of tables edited again since are
  // dropped.
  std::optional<SimResult> take_result();
  bool simulating() const { return sim_.busy(); }
  bool wait_for_simulation(std::chrono::milliseconds timeout) const { return sim_.wait(timeout); }
  // Simulations whose results were thrown away because a newer edit came first.
  std::uint64_t dropped_results() const { return sim_.dropped(); }
  // n_p of the newest request (lowered for big tables) and what was asked.
  int steps_used() const { return steps_used_; }
  int steps_requested() const { return config_.sim.steps_per_maneuver; }
  // The newest result taken (its sample_times moved out): n_p, timings, the trajectory.
  const SimResult* last_result() const { return last_.trajectory ? &last_ : nullptr; }
  // The aircraft the table flies: Config::profile, or the table's `#! aircraft` setting's
  // (resolved relative to the table's folder, read once per value) unless
  // Config::profile_given. One object per value, kept for the session: the panel caches faces
  // by the profile's address.
  const AircraftProfile& profile() const { return *profile_; }
  // How the instruments are run. A new mode simulates the table again (the replay keeps its
  // time); the pilot's actions are kept for the next simulations only (the caller gives them
  // to the live instruments itself, which recompute from the action's time).
  const InstrumentSetup& instrument_setup() const { return config_.instruments; }
  void set_instrument_mode(InstrumentMode mode);
  void set_pilot_actions(std::vector<PilotAction> actions) { config_.instruments.actions = std::move(actions); }
  // From now on every simulation also builds the analysis views' data with `builder` (the
  // pane shows a view); the current table is simulated again for it when its result has none.
  void want_view_data(ViewsBuilder builder);
  bool view_data_wanted() const { return bool(views_builder_); }

  // ------------------------------------------------------------ ending
  // A normal quit (saved, or the instructor chose not to): the recovery file is removed.
  void close_cleanly();
  // SIGTERM: quitting without asking, the edits written to the recovery file first.
  bool write_recovery_now();
  const RecoveryStore& recovery() const { return store_; }

 private:
  // Any new table: the history starts again (saved or not); fresh: the replay restarts.
  void loaded(TableDocument doc, std::string builtin_name, bool saved, bool fresh);
  bool edited(Change undo, EditHistory::Merge merge, bool structural);
  void resimulate(int reason);

  Config config_;
  std::map<std::string, AircraftProfile> profiles_;  // by `#! aircraft` value
  const AircraftProfile* profile_ = &config_.profile;
  void update_profile(const FlightSettings& settings);
  TableDocument doc_;
  EditHistory history_;
  RecoveryStore store_;
  FileWatch watch_;
  BackgroundSimulator sim_;
  std::string builtin_name_;  // "flights/flight1.csv" when the built-in table is open
  std::uint64_t epoch_ = 0;
  std::uint64_t simulated_revision_ = ~std::uint64_t(0);
  bool fresh_table_ = true;  // no trajectory yet for this table: the replay restarts
  int steps_used_ = 0;
  SimResult last_;
  std::uint64_t taken_generation_ = 0;
  ViewsBuilder views_builder_;  // set once a view is shown
  DiskNotice notice_ = DiskNotice::None;
  std::string disk_problem_;  // why the file on disk is not text (NotText)
  bool reloaded_ = false;
  std::optional<Clock::time_point> last_poll_;
};

// Puts a new trajectory into the cockpit's session. A new table starts the replay at 0; an
// edit or a reload keeps the replay's time (clamped to the new flight's end) and whether it
// plays. A result for the trajectory already there only brings its views' data.
void adopt_result(SimResult&& result, std::optional<FlightSession>& session, ReplayClock& clock,
                  const std::string& source);

}  // namespace gyropanel::session
