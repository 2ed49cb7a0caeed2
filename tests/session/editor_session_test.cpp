// The editor without a window: edits re-simulate in the background and the replay keeps its
// time; an invalid edit keeps the last valid flight; the unsaved mark; saving; a file changed
// on disk; recovery after a crash; a 1000-maneuver table.
#include "gyropanel/session/editor_session.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "gyropanel/model/aircraft_profile.hpp"
#include "gyropanel/model/diagnostic.hpp"
#include "gyropanel/model/table_reader.hpp"
#include "support/editor_session_fixture.hpp"
#include "support/test_support.hpp"

namespace gyropanel::session {
namespace {

namespace fs = std::filesystem;
using test::read_bytes;
using test::write_bytes;
using namespace std::chrono_literals;

class EditorSessionTest : public test::EditorSessionFixture {
 protected:
  EditorSessionTest() : EditorSessionFixture("editor", 1000) {}

  // Waits for the background simulation and hands its result to the "cockpit".
  static SimResult next_result(EditorSession& ed) {
    std::optional<SimResult> r = wait_and_take(ed);
    EXPECT_TRUE(r.has_value());
    return r ? std::move(*r) : SimResult{};
  }
};

TEST_F(EditorSessionTest, EditResimulatesInTheBackgroundAndTheReplayKeepsItsTime) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  std::optional<FlightSession> session;
  ReplayClock clock;
  SimResult first = next_result(ed);
  EXPECT_EQ(first.tag, EditorSession::kNewTable);
  adopt_result(std::move(first), session, clock, ed.name());
  ASSERT_TRUE(session);
  const auto before = session->trajectory;
  const double duration = session->duration_s();
  clock.seek(600.0);
  clock.play();

  // Row 1 is maneuver 1: 100 km/h -> 200 km/h.
  ASSERT_TRUE(ed.set_cell(1, 1, "200"));
  SimResult edited = next_result(ed);
  EXPECT_EQ(edited.tag, EditorSession::kEdit);
  EXPECT_EQ(edited.steps_per_maneuver, 1000);
  EXPECT_FALSE(edited.preview);  // 7001 samples: one pass
  adopt_result(std::move(edited), session, clock, ed.name());
  EXPECT_NE(session->trajectory, before);
  EXPECT_DOUBLE_EQ(session->plan().maneuvers[1].v_hor_mps, 200.0 / 3.6);
  EXPECT_NE(session->trajectory->summary().final_position.x, before->summary().final_position.x);
  EXPECT_DOUBLE_EQ(clock.time(), 600.0);  // the replay kept its place
  EXPECT_TRUE(clock.playing());
  EXPECT_DOUBLE_EQ(session->duration_s(), duration);

  // A shorter flight: the time is clamped to its end.
  clock.seek(2500.0);
  ASSERT_TRUE(ed.set_cell(7, 4, "0.5"));  // maneuver 7: 18.75 min -> 0.5 min
  SimResult shorter = next_result(ed);
  adopt_result(std::move(shorter), session, clock, ed.name());
  EXPECT_NEAR(session->duration_s(), 1674.0, 1e-6);
  EXPECT_DOUBLE_EQ(clock.time(), session->duration_s());
}

TEST_F(EditorSessionTest, TheViewsDataComesWithTheTrajectoryOnceAskedFor) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  SimResult plain = next_result(ed);
  EXPECT_FALSE(plain.views);  // nobody looks at a view yet: not built
  // What a view layer would derive: here the sample count and the trajectory it came from.
  struct Derived : TrajectoryViews {
    std::size_t samples = 0;
    const Trajectory* from = nullptr;
  };
  std::atomic<int> built{0};
  ed.want_view_data([&built](const Trajectory& t) {
    ++built;
    auto d = std::make_shared<Derived>();
    d->samples = t.samples().size();
    d->from = &t;
    return std::shared_ptr<const TrajectoryViews>(std::move(d));
  });  // a view tab is shown: the table is simulated again for it
  SimResult with = next_result(ed);
  ASSERT_TRUE(with.views);
  EXPECT_EQ(with.tag, EditorSession::kEdit);  // the replay keeps its time
  const auto& d = static_cast<const Derived&>(*with.views);
  EXPECT_EQ(d.samples, with.trajectory->samples().size());
  EXPECT_EQ(d.from, with.trajectory.get());
  ASSERT_TRUE(ed.set_cell(1, 1, "150"));  // and from now on with every edit
  SimResult edited = next_result(ed);
  ASSERT_TRUE(edited.views);
  EXPECT_EQ(static_cast<const Derived&>(*edited.views).from, edited.trajectory.get());
  EXPECT_EQ(built.load(), 2);
}

TEST_F(EditorSessionTest, OnlyTheNewestEditsResultArrives) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  (void)next_result(ed);
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(ed.set_cell(1, 1, std::to_string(150 + i)));
  SimResult r = next_result(ed);
  EXPECT_DOUBLE_EQ(r.trajectory->plan().maneuvers[1].v_hor_mps, 169.0 / 3.6);
  EXPECT_FALSE(ed.take_result());            // once
  EXPECT_EQ(ed.history().undo_count(), 1u);  // typing in one cell is one undo step
}

// The simulation of an edit is held inside its views' builder until a newer edit has been
// asked for: its result then comes after the newer request, and must never be handed over.
TEST_F(EditorSessionTest, AResultOvertakenByANewerEditIsDroppedAndNeverHandedOver) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  (void)next_result(ed);
  struct Views : TrajectoryViews {
    const Trajectory* from = nullptr;
  };
  std::mutex m;
  std::condition_variable cv;
  bool held = false, released = false;
  ed.want_view_data([&](const Trajectory& t) {
    std::unique_lock lock(m);
    if (!held) {  // the first build waits for the newer edit
      held = true;
      cv.notify_all();
      cv.wait(lock, [&] { return released; });
    }
    auto v = std::make_shared<Views>();
    v->from = &t;
    return std::shared_ptr<const TrajectoryViews>(std::move(v));
  });
  {
    std::unique_lock lock(m);
    ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return held; }));
  }
  ASSERT_TRUE(ed.set_cell(1, 1, "150"));  // while the first is held
  EXPECT_FALSE(ed.take_result());         // the held one's trajectory is out of date already
  {
    std::lock_guard lock(m);
    released = true;
  }
  cv.notify_all();
  SimResult r = next_result(ed);
  EXPECT_DOUBLE_EQ(r.trajectory->plan().maneuvers[1].v_hor_mps, 150.0 / 3.6);
  ASSERT_TRUE(r.views);
  EXPECT_EQ(static_cast<const Views&>(*r.views).from, r.trajectory.get());
  EXPECT_EQ(ed.dropped_results(), 1u);  // the held one, once it had finished
  EXPECT_FALSE(ed.take_result());
}

TEST_F(EditorSessionTest, AnInvalidCellIsMarkedAndTheFlightKeepsTheLastValidTable) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  (void)next_result(ed);
  ASSERT_TRUE(ed.set_cell(2, 1, "12km"));
  const Validation& v = ed.validation();
  EXPECT_FALSE(v.ok);
  ASSERT_EQ(v.diagnostics.size(), 1u);
  EXPECT_EQ(v.diagnostics[0].place, ProblemPlace::Row);
  EXPECT_EQ(v.diagnostics[0].row, 2u);
  EXPECT_EQ(v.diagnostics[0].column, 1u);
  // The message `gyropanel check` gives for the saved file.
  const TableReadResult cli = read_table_text(ed.doc().serialize(), flight_);
  ASSERT_EQ(cli.diagnostics.size(), 1u);
  EXPECT_EQ(format_diagnostic(v.diagnostics[0].diagnostic), format_diagnostic(cli.diagnostics[0]));
  EXPECT_NE(v.diagnostics[0].diagnostic.message.find("12km"), std::string::npos);

  // No simulation for it: the cockpit keeps flying the last valid trajectory.
  EXPECT_FALSE(ed.simulating());
  EXPECT_FALSE(ed.take_result());
  EXPECT_TRUE(ed.has_valid_plan());
  EXPECT_DOUBLE_EQ(ed.doc().last_valid_plan()->maneuvers[2].v_hor_mps, 120.0 / 3.6);

  ASSERT_TRUE(ed.set_cell(2, 1, "125"));  // fixed: it flies the table again
  EXPECT_TRUE(ed.validation().ok);
  SimResult r = next_result(ed);
  EXPECT_DOUBLE_EQ(r.trajectory->plan().maneuvers[2].v_hor_mps, 125.0 / 3.6);
}

TEST_F(EditorSessionTest, TitleMarksUnsavedChangesAndUndoClearsIt) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  EXPECT_EQ(ed.window_title(), "gyropanel - flight1.csv");
  EXPECT_FALSE(ed.dirty());
  ASSERT_TRUE(ed.set_cell(1, 3, "-10"));
  EXPECT_TRUE(ed.dirty());
  EXPECT_EQ(ed.window_title(), "gyropanel - flight1.csv *");
  ASSERT_TRUE(ed.undo());
  EXPECT_FALSE(ed.dirty());
  EXPECT_EQ(ed.doc().cell_text(1, 3), "-5");
  ASSERT_TRUE(ed.redo());
  EXPECT_TRUE(ed.dirty());
  EXPECT_EQ(ed.doc().cell_text(1, 3), "-10");

  ASSERT_TRUE(ed.open_builtin("flights/flight1.csv"));
  EXPECT_EQ(ed.window_title(), "gyropanel - flight1.csv (built-in)");
  EXPECT_FALSE(ed.has_file());
  ed.new_from_template();
  EXPECT_EQ(ed.window_title(), "gyropanel - untitled.csv *");  // never saved
}

TEST_F(EditorSessionTest, RowAndColumnEditsAreUndoable) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  const std::string original = ed.doc().serialize();
  const std::size_t rows = ed.doc().row_count();
  const std::uint64_t epoch = ed.epoch();
  ASSERT_TRUE(ed.insert_row(3));
  ASSERT_TRUE(ed.duplicate_row(1));
  ASSERT_TRUE(ed.move_row(2, 4));
  ASSERT_TRUE(ed.delete_row(5));
  ASSERT_TRUE(ed.add_column(ColumnKind::RollDeg));
  ASSERT_TRUE(ed.set_note(2, "steep turn"));
  EXPECT_GT(ed.epoch(), epoch);  // a cell being typed in is dropped
  EXPECT_EQ(ed.doc().row_count(), rows + 1);
  EXPECT_TRUE(ed.doc().find_column(ColumnKind::RollDeg));
  EXPECT_TRUE(ed.doc().find_column(ColumnKind::Note));
  EXPECT_TRUE(ed.validation().ok);
  const std::size_t roll = *ed.doc().find_column(ColumnKind::RollDeg);
  ASSERT_TRUE(ed.remove_column(roll));
  while (ed.undo()) {
  }
  EXPECT_EQ(ed.doc().serialize(), original);
  EXPECT_FALSE(ed.dirty());
}

TEST_F(EditorSessionTest, SaveWritesTheTableAndAnUneditedFileStaysByteForByte) {
  const std::string original = read_bytes(flight_);
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  SaveResult r = ed.save();
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(read_bytes(flight_), original);  // comments, column order, every byte

  ASSERT_TRUE(ed.set_cell(3, 2, "15"));
  ASSERT_TRUE(ed.dirty());
  r = ed.save();
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(ed.dirty());
  EXPECT_EQ(read_bytes(flight_), ed.doc().serialize());
  EXPECT_EQ(read_bytes(flight_ + ".bak"), original);
  EXPECT_NE(read_bytes(flight_).find("\n3,100,15,-135,3.25\n"), std::string::npos);
  EXPECT_EQ(read_bytes(flight_).rfind("# Flight 1", 0), 0u);
  // Our own save is not an outside change.
  ed.poll_disk_now();
  ed.poll_disk_now();
  EXPECT_EQ(ed.disk_notice(), EditorSession::DiskNotice::None);
  EXPECT_FALSE(ed.take_reloaded());
}

TEST_F(EditorSessionTest, AReadOnlyFileGivesAClearMessageAndKeepsTheEdits) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  const std::string original = read_bytes(flight_);
  ASSERT_TRUE(ed.set_cell(1, 1, "111"));
  ASSERT_EQ(::chmod(flight_.c_str(), 0444), 0);
  const SaveResult r = ed.save();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, SaveError::ReadOnlyFile);
  EXPECT_NE(r.message.find("read-only"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("your edits are kept"), std::string::npos) << r.message;
  EXPECT_TRUE(ed.dirty());
  EXPECT_EQ(ed.doc().cell_text(1, 1), "111");
  EXPECT_EQ(read_bytes(flight_), original);
  // Save As elsewhere works and the table follows its new file.
  const std::string other = (dir_ / "copy.csv").string();
  ASSERT_TRUE(ed.save_as(other).ok);
  EXPECT_FALSE(ed.dirty());
  EXPECT_EQ(ed.doc().file_path(), other);
  EXPECT_EQ(ed.name(), "copy.csv");
}

TEST_F(EditorSessionTest, TheBuiltInFlightIsSavedWithSaveAs) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open_builtin("flights/flight1.csv"));
  ASSERT_TRUE(ed.set_cell(1, 1, "101"));
  SaveResult r = ed.save();
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("Save As"), std::string::npos) << r.message;
  const std::string path = (dir_ / "mine.csv").string();
  r = ed.save_as(path);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(ed.is_builtin());
  EXPECT_TRUE(ed.has_file());
  EXPECT_EQ(ed.window_title(), "gyropanel - mine.csv");
  EXPECT_NE(read_bytes(path).find("\n1,101,0,-5,2.50\n"), std::string::npos);
}

TEST_F(EditorSessionTest, AFileChangedOnDiskIsReloadedWhenThereAreNoEdits) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  (void)next_result(ed);
  std::string text = read_bytes(flight_);
  text.replace(text.find("\n2,120,"), 7, "\n2,130,");
  write_bytes(flight_, text);  // an instructor saved it from a spreadsheet
  for (int i = 0; i < 3 && !ed.take_reloaded(); ++i) ed.poll_disk_now();
  EXPECT_EQ(ed.doc().cell_text(2, 1), "130");
  EXPECT_FALSE(ed.dirty());
  EXPECT_EQ(ed.disk_notice(), EditorSession::DiskNotice::None);
  SimResult r = next_result(ed);
  EXPECT_EQ(r.tag, EditorSession::kEdit);  // the replay keeps its time
  EXPECT_DOUBLE_EQ(r.trajectory->plan().maneuvers[2].v_hor_mps, 130.0 / 3.6);
}

TEST_F(EditorSessionTest, AFileChangedOnDiskAsksFirstWhenThereAreEdits) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  ASSERT_TRUE(ed.set_cell(1, 1, "90"));
  std::string text = read_bytes(flight_);
  text.replace(text.find("\n2,120,"), 7, "\n2,130,");
  write_bytes(flight_, text);
  for (int i = 0; i < 3 && ed.disk_notice() == EditorSession::DiskNotice::None; ++i) ed.poll_disk_now();
  EXPECT_EQ(ed.disk_notice(), EditorSession::DiskNotice::ChangedWhileDirty);
  EXPECT_FALSE(ed.take_reloaded());
  EXPECT_EQ(ed.doc().cell_text(1, 1), "90");  // nothing dropped without asking
  EXPECT_EQ(ed.doc().cell_text(2, 1), "120");

  ed.keep_edits();  // "keep mine": a later save replaces the file
  EXPECT_EQ(ed.disk_notice(), EditorSession::DiskNotice::None);
  EXPECT_TRUE(ed.dirty());
  ed.poll_disk_now();
  ed.poll_disk_now();
  EXPECT_EQ(ed.disk_notice(), EditorSession::DiskNotice::None);

  text.replace(text.find("\n2,130,"), 7, "\n2,140,");
  write_bytes(flight_, text);
  for (int i = 0; i < 3 && ed.disk_notice() == EditorSession::DiskNotice::None; ++i) ed.poll_disk_now();
  ASSERT_EQ(ed.disk_notice(), EditorSession::DiskNotice::ChangedWhileDirty);
  ASSERT_TRUE(ed.reload_from_disk());  // "reload": the edits go
  EXPECT_EQ(ed.doc().cell_text(1, 1), "100");
  EXPECT_EQ(ed.doc().cell_text(2, 1), "140");
  EXPECT_FALSE(ed.dirty());
  EXPECT_EQ(ed.disk_notice(), EditorSession::DiskNotice::None);
}

TEST_F(EditorSessionTest, ADeletedFileIsToldAndSaveWritesItAgain) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  fs::remove(flight_);
  for (int i = 0; i < 3 && ed.disk_notice() == EditorSession::DiskNotice::None; ++i) ed.poll_disk_now();
  EXPECT_EQ(ed.disk_notice(), EditorSession::DiskNotice::Removed);
  EXPECT_TRUE(ed.dirty());  // the table is only in the editor now
  ASSERT_TRUE(ed.save().ok);
  EXPECT_TRUE(fs::exists(flight_));
  EXPECT_EQ(ed.disk_notice(), EditorSession::DiskNotice::None);
}

// What Excel's "Unicode Text" writes: UTF-16 little-endian with a byte-order mark.
std::string as_utf16le(const std::string& ascii) {
  std::string out = "\xFF\xFE";
  for (char c : ascii) out += std::string{c, '\0'};
  return out;
}

TEST_F(EditorSessionTest, TheBuiltInFlightsMessagesNameIt) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open_builtin("flights/flight1.csv"));
  ASSERT_TRUE(ed.set_cell(2, 4, "-2"));
  ASSERT_FALSE(ed.validation().ok);
  EXPECT_EQ(format_diagnostic(ed.validation().diagnostics.front().diagnostic),
            "flights/flight1.csv:6:16: error: duration_min must be > 0, got -2");
}

TEST_F(EditorSessionTest, AFileThatIsNotTextIsNotOpenedAndTheMessageSaysWhy) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  const std::string utf16 = (dir_ / "unicode.csv").string();
  write_bytes(utf16, as_utf16le(read_bytes(flight_)));
  const EditorSession::OpenResult r = ed.open(utf16);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, utf16 + ": error: file looks like UTF-16 (byte-order mark FF FE); save it as UTF-8");
  const std::string png = (dir_ / "picture.png").string();
  write_bytes(png, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  // "\r\n" and "\x1a\n" end lines 1 and 2.
  EXPECT_EQ(ed.open(png).message, png + ":3:1: error: file is binary (NUL byte at line 3)");
  EXPECT_EQ(ed.doc().file_path(), flight_);  // the table open before stays
  EXPECT_FALSE(ed.dirty());
}

TEST_F(EditorSessionTest, AFileSavedOnDiskAsUtf16IsNotLoadedAndSaveWritesTheTableBack) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  const std::string before = read_bytes(flight_);
  write_bytes(flight_, as_utf16le(before));  // the spreadsheet saved it as "Unicode Text"
  for (int i = 0; i < 3 && ed.disk_notice() == EditorSession::DiskNotice::None; ++i) ed.poll_disk_now();
  ASSERT_EQ(ed.disk_notice(), EditorSession::DiskNotice::NotText);
  EXPECT_EQ(ed.disk_problem(), flight_ + ": error: file looks like UTF-16 (byte-order mark FF FE); save it as UTF-8");
  EXPECT_EQ(ed.doc().cell_text(2, 1), "120");  // the table stays
  EXPECT_TRUE(ed.dirty());                     // and differs from the file now
  ed.dismiss_notice();
  ed.poll_disk_now();
  EXPECT_EQ(ed.disk_notice(), EditorSession::DiskNotice::None);  // told once
  ASSERT_TRUE(ed.save().ok);
  EXPECT_EQ(read_bytes(flight_), before);
}

TEST_F(EditorSessionTest, TickWritesTheRecoveryFileWhileThereAreUnsavedEdits) {
  EditorSession ed(config());
  ASSERT_TRUE(ed.open(flight_).ok);
  ed.tick(EditorSession::Clock::now());
  EXPECT_FALSE(fs::exists(ed.recovery().session_file()));
  ASSERT_TRUE(ed.set_cell(1, 1, "77"));
  ed.tick(EditorSession::Clock::now());
  ASSERT_TRUE(fs::exists(ed.recovery().session_file()));
  ASSERT_TRUE(ed.save().ok);
  EXPECT_FALSE(fs::exists(ed.recovery().session_file()));
}

TEST_F(EditorSessionTest, RecoveryIsOfferedAfterACrash) {
  const char c = test::run_in_child_then_kill([&](const test::CrashHere& crash_here) {
    EditorSession ed(config());
    if (!ed.open(flight_).ok || !ed.set_cell(1, 1, "155") || !ed.set_note(3, "crashed here")) crash_here('f');
    ed.tick(EditorSession::Clock::now());
    crash_here(fs::exists(ed.recovery().session_file()) ? 'w' : 'f');
  });
  ASSERT_EQ(c, 'w');

  EditorSession next(config());  // the next start
  const std::vector<RecoveryEntry> found = next.recoverable();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].document_path, flight_);
  next.restore(found[0]);
  EXPECT_TRUE(next.dirty());
  EXPECT_EQ(next.doc().cell_text(1, 1), "155");
  EXPECT_EQ(next.window_title(), "gyropanel - flight1.csv *");
  EXPECT_FALSE(fs::exists(found[0].recovery_file));         // taken over ...
  EXPECT_TRUE(fs::exists(next.recovery().session_file()));  // ... by this session's own
  SimResult r = next_result(next);
  EXPECT_DOUBLE_EQ(r.trajectory->plan().maneuvers[1].v_hor_mps, 155.0 / 3.6);
  ASSERT_TRUE(next.save().ok);
  EXPECT_NE(read_bytes(flight_).find("crashed here"), std::string::npos);
}

TEST_F(EditorSessionTest, AQuitWithoutCloseLeavesRecoveryAndACleanQuitDoesNot) {
  {
    EditorSession ed(config());
    ASSERT_TRUE(ed.open(flight_).ok);
    ASSERT_TRUE(ed.set_cell(1, 1, "160"));
    ASSERT_TRUE(ed.write_recovery_now());  // SIGTERM: written, not asked
  }
  {
    EditorSession next(config());
    const auto found = next.recoverable();
    ASSERT_EQ(found.size(), 1u);
    EditorSession::decline(found[0]);
    EXPECT_TRUE(next.recoverable().empty());
    ASSERT_TRUE(next.open(flight_).ok);
    ASSERT_TRUE(next.set_cell(1, 1, "161"));
    next.tick(EditorSession::Clock::now());
    next.close_cleanly();  // quit, choosing not to save
  }
  EditorSession last(config());
  EXPECT_TRUE(last.recoverable().empty());
}

TEST(StepBudget, BigTablesSimulateWithFewerSteps) {
  EXPECT_EQ(steps_within_budget(7, 10000), 10000);
  EXPECT_EQ(steps_within_budget(1000, 10000), 1999);  // 1000 x 1999 + 1 <= 2 000 000
  EXPECT_EQ(steps_within_budget(1000, 500), 500);
  EXPECT_EQ(steps_within_budget(5'000'000, 10000), 1);
  EXPECT_EQ(steps_within_budget(0, 10000), 10000);
  EXPECT_EQ(steps_within_budget(1000, 10000, kPreviewMaxSamples), 49);
}

TEST_F(EditorSessionTest, ANewTablesPreviewRestartsTheReplayAndItsFullResultKeepsTheTime) {
  std::string text = "v_hor_kmh,v_vert_kmh,heading_deg,duration_min\n0,0,0,0\n";
  for (int i = 1; i <= 300; ++i) text += "200,0," + std::to_string(i) + ",1\n";
  const std::string big = (dir_ / "big.csv").string();
  write_bytes(big, text);
  EditorSession::Config c = config();
  c.sim.steps_per_maneuver = 10000;
  EditorSession ed(c);
  ASSERT_TRUE(ed.open(big).ok);
  std::optional<SimResult> first;
  for (int i = 0; i < 5000 && !(first = ed.take_result()); ++i) std::this_thread::sleep_for(1ms);
  ASSERT_TRUE(first);
  ASSERT_TRUE(first->preview);
  EXPECT_EQ(first->tag, EditorSession::kNewTable);
  SimResult full = next_result(ed);
  EXPECT_FALSE(full.preview);
  EXPECT_EQ(full.tag, EditorSession::kEdit);  // the replay already restarted at the preview
  EXPECT_EQ(full.steps_per_maneuver, 6666);
}

// Behaviour only; the times are in bench/editor_bench.
TEST_F(EditorSessionTest, AThousandManeuverTableGetsACoarseTrajectoryFirstThenTheFullOne) {
  std::string text = "maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note\n0,0,0,0,0,start\n";
  for (int i = 1; i <= 1000; ++i)
    text += std::to_string(i) + ",180," + (i % 2 ? "3" : "-3") + "," + std::to_string(i * 3) + ",0.5,turn\n";
  const std::string big = (dir_ / "big.csv").string();
  write_bytes(big, text);
  EditorSession::Config c = config();
  c.sim.steps_per_maneuver = 10000;
  EditorSession ed(c);
  ASSERT_TRUE(ed.open(big).ok);
  EXPECT_EQ(ed.steps_used(), 1999);
  (void)next_result(ed);
  ASSERT_TRUE(ed.set_cell(500, 1, "170"));
  // First a coarse trajectory (what the panel shows within a frame or two) ...
  std::optional<SimResult> preview;
  for (int i = 0; i < 20000 && !(preview = ed.take_result()); ++i) std::this_thread::sleep_for(1ms);
  ASSERT_TRUE(preview);
  EXPECT_TRUE(preview->preview);
  EXPECT_EQ(preview->tag, EditorSession::kEdit);
  EXPECT_EQ(preview->steps_per_maneuver, 49);  // 1000 x 49 + 1 <= 50 000
  EXPECT_DOUBLE_EQ(preview->trajectory->plan().maneuvers[500].v_hor_mps, 170.0 / 3.6);
  // The preview's instruments are the ideal ones (the real ones step through the whole flight).
  ASSERT_TRUE(preview->instruments);
  EXPECT_EQ(preview->instruments->mode(), InstrumentMode::Ideal);
  // ... then the full one, with the real instruments asked for.
  SimResult r = next_result(ed);
  EXPECT_FALSE(r.preview);
  ASSERT_TRUE(r.instruments);
  EXPECT_EQ(r.instruments->mode(), InstrumentMode::Real);
  EXPECT_EQ(r.tag, EditorSession::kEdit);
  EXPECT_EQ(r.steps_per_maneuver, 1999);
  // A grid of 1000 x 1999 steps keeps every second step of each maneuver and its last
  // (Trajectory's kept-sample budget): 1000 x 1000 + 1 points.
  EXPECT_EQ(r.trajectory->sample_stride(), 2);
  EXPECT_EQ(r.trajectory->samples().size(), 1000u * 1000u + 1u);
  EXPECT_EQ(r.sample_times.size(), r.trajectory->samples().size());
  EXPECT_DOUBLE_EQ(r.trajectory->plan().maneuvers[500].v_hor_mps, 170.0 / 3.6);
}

}  // namespace
}  // namespace gyropanel::session
