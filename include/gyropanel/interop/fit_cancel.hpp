#pragma once
// A track import asked to stop: the window's import runs on a worker thread and is cancelled
// when the window closes. import_track installs the caller's flag for its thread (CancelScope)
// and the fit's long loops call throw_if_cancelled() at cheap points between attempts; the
// throw unwinds the fit without a flag passed through every fit function, and import_track
// catches it and reports TrackImport::Failure::Cancelled. Without a scope (the command line,
// the tests) the checks do nothing and the fit is the same.
#include <atomic>

namespace gyropanel::interop {

struct ImportCancelled {};  // what throw_if_cancelled throws

// While it lives, throw_if_cancelled() on this thread throws once *flag is set (nullptr: never).
class CancelScope {
 public:
  explicit CancelScope(const std::atomic<bool>* flag);
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  const std::atomic<bool>* previous_;
};

// Throws ImportCancelled when this thread's CancelScope flag is set.
void throw_if_cancelled();

}  // namespace gyropanel::interop
