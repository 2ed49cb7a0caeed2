#pragma once
// Unsaved edits written aside every few seconds, so that a crash, a kill or a power cut
// loses at most those seconds: the next start finds them and offers to restore them.
//
// Each running session owns one recovery file, <dir>/<session>.recovery, holding the
// document's exact text, the file it belongs to and when it was written; it is written
// atomically (never half a file) and removed when the edits are saved, undone back to the
// saved state, or the app quits cleanly. A session also holds a lock on <session>.lock
// while it runs, so another running instance never offers its file; the operating system
// drops the lock when the process dies, however it dies.
//
//   RecoveryStore store(RecoveryStore::default_dir());
//   for (const RecoveryEntry& e : store.find_recoverable()) ...offer e...
//   every frame:  store.maybe_write(steady_clock::now(), doc, history.dirty());
//   after saving: store.discard();        on quitting: store.discard();
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gyropanel/document/table_document.hpp"

namespace gyropanel {

struct RecoveryEntry {
  std::string recovery_file;         // where it is kept
  std::string document_path;         // the file the edits belong to; "" for a never saved flight
  std::int64_t written_unix_ns = 0;  // when it was written (wall clock)
  std::string text;                  // the document, byte for byte (TableDocument::serialize)
};

class RecoveryStore {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kDefaultInterval{5000};

  // $XDG_STATE_HOME/gyropanel/recovery, else ~/.local/state/gyropanel/recovery.
  static std::string default_dir();

  // Starts a session in `dir` (created when needed, readable by the user only).
  explicit RecoveryStore(std::string dir, std::chrono::milliseconds interval = kDefaultInterval);
  ~RecoveryStore();  // ends the session; a file not discarded stays for the next start
  RecoveryStore(const RecoveryStore&) = delete;
  RecoveryStore& operator=(const RecoveryStore&) = delete;

  // Call often (every frame is fine). With unsaved edits, writes the document when
  // `interval` has passed since the last write (the first write is at once) and the text
  // changed; without them, removes this session's file. True when it wrote.
  bool maybe_write(Clock::time_point now, const TableDocument& doc, bool dirty);
  // Writes now, whatever the interval (e.g. before opening another file).
  bool write_now(const TableDocument& doc);
  // The edits are saved, or the app quits cleanly: removes this session's file.
  void discard();

  // Files left by sessions no longer running whose edits are not on disk already: the
  // file they belong to is older than them, missing, or was never saved. Newest first.
  // What dead sessions left of no use goes: recovery files of edits that are on disk
  // already, and lock files with no recovery file (older than kStartingLockAge).
  std::vector<RecoveryEntry> find_recoverable() const;
  static constexpr std::chrono::seconds kStartingLockAge{60};
  // Deletes a recovery file once restored (after this session wrote its own) or declined.
  static bool remove(const RecoveryEntry& entry);

  const std::string& dir() const { return dir_; }
  const std::string& session_file() const { return file_; }
  const std::string& last_error() const { return last_error_; }  // of the last write

 private:
  bool write(const TableDocument& doc);

  std::string dir_;
  std::chrono::milliseconds interval_;
  std::string session_;
  std::string file_;
  std::string lock_file_;
  int lock_fd_ = -1;
  std::optional<Clock::time_point> last_write_;
  std::optional<std::uint64_t> written_hash_;  // of what the file holds now
  std::string last_error_;
};

}  // namespace gyropanel
