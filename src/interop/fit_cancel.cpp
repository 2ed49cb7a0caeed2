// A track import asked to stop (fit_cancel.hpp).
#include "gyropanel/interop/fit_cancel.hpp"

namespace gyropanel::interop {
namespace {

thread_local const std::atomic<bool>* current_flag = nullptr;

}  // namespace

CancelScope::CancelScope(const std::atomic<bool>* flag) : previous_(current_flag) { current_flag = flag; }

CancelScope::~CancelScope() { current_flag = previous_; }

void throw_if_cancelled() {
  if (current_flag && current_flag->load(std::memory_order_relaxed)) throw ImportCancelled{};
}

}  // namespace gyropanel::interop
