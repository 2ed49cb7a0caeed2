#pragma once
// A recorded track imported off the frame thread: the fit of a glider's track takes seconds,
// and the window goes on drawing (and replaying the flight on show) while it runs. One import
// at a time on session::BackgroundWorker; start() refuses a second while one runs. The frame
// thread polls take() and applies the result; cancel() (the window closing) stops the fit at
// its next check (interop/fit_cancel.hpp) and the result says Cancelled.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>

#include "gyropanel/interop/track.hpp"
#include "gyropanel/interop/track_import.hpp"
#include "gyropanel/session/background_worker.hpp"

namespace gyropanel::window {

struct TrackImportRequest {
  std::string path;  // the track file
  interop::TrackFormat format = interop::TrackFormat::Gpx;
  std::string track_setting;  // the table's `#! track` (the track's absolute path)
  std::string table_name;     // the new table's name (the track's name with .csv)
};

struct TrackImportDone {
  TrackImportRequest request;
  interop::TrackImport result;
  bool cancelled() const { return result.failure == interop::TrackImport::Failure::Cancelled; }
};

class TrackImportJob {
 public:
  using Clock = std::chrono::steady_clock;

  TrackImportJob() = default;
  ~TrackImportJob() = default;  // the worker stops the fit (its stop flag) and joins
  TrackImportJob(const TrackImportJob&) = delete;
  TrackImportJob& operator=(const TrackImportJob&) = delete;

  // Starts the import; false (nothing started) while one runs or its result waits to be taken.
  bool start(TrackImportRequest request);
  // True from start() until take() has handed the result out.
  bool running() const;
  // The running import's track path ("" when none).
  std::string path() const;
  // Seconds since start() (0 when none runs), for the status line.
  double elapsed_s() const;
  // The result once the worker is done, once; never waits.
  std::optional<TrackImportDone> take();
  // Asks the running import to stop; its result (Cancelled) still comes through take().
  void cancel();
  // Blocks until the result is ready (or taken); false on timeout. For the tests.
  bool wait(std::chrono::milliseconds timeout) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  bool running_ = false;
  std::optional<TrackImportDone> done_;
  TrackImportRequest request_;
  Clock::time_point started_{};
  session::BackgroundWorker worker_;  // last: its thread stops before the rest goes
};

}  // namespace gyropanel::window
