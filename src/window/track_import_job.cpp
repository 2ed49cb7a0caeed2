// A recorded track imported off the frame thread (track_import_job.hpp).
#include "gyropanel/window/track_import_job.hpp"

namespace gyropanel::window {

bool TrackImportJob::start(TrackImportRequest request) {
  {
    std::lock_guard lock(mutex_);
    if (running_) return false;
    running_ = true;
    done_.reset();
    request_ = request;
    started_ = Clock::now();
  }
  worker_.submit([this, request = std::move(request)](const std::atomic<bool>& stop) {
    TrackImportDone done{
        request, interop::import_track(request.path, request.format, interop::FitTolerance{}, request.track_setting,
                                       request.table_name, "the gyropanel window", {}, std::nullopt, {}, &stop)};
    {
      std::lock_guard lock(mutex_);
      done_ = std::move(done);
    }
    cv_.notify_all();
  });
  return true;
}

bool TrackImportJob::running() const {
  std::lock_guard lock(mutex_);
  return running_;
}

std::string TrackImportJob::path() const {
  std::lock_guard lock(mutex_);
  return running_ ? request_.path : std::string();
}

double TrackImportJob::elapsed_s() const {
  std::lock_guard lock(mutex_);
  if (!running_) return 0.0;
  return std::chrono::duration<double>(Clock::now() - started_).count();
}

std::optional<TrackImportDone> TrackImportJob::take() {
  std::lock_guard lock(mutex_);
  if (!done_) return std::nullopt;
  std::optional<TrackImportDone> out = std::move(done_);
  done_.reset();
  running_ = false;
  return out;
}

void TrackImportJob::cancel() {
  if (!worker_.cancel()) return;  // the running fit sees its stop flag
  std::lock_guard lock(mutex_);   // it had not started: it never will, and says so
  done_ = TrackImportDone{request_, {}};
  done_->result.failure = interop::TrackImport::Failure::Cancelled;
  cv_.notify_all();
}

bool TrackImportJob::wait(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] { return done_.has_value() || !running_; });
}

}  // namespace gyropanel::window
