#include "frontend/cancel.h"

namespace ltlc {

namespace detail {
thread_local const std::atomic<bool>* cancel_flag = nullptr;
}

CancelScope::CancelScope(const std::atomic<bool>& flag) : previous_(detail::cancel_flag) {
  detail::cancel_flag = &flag;
}

CancelScope::~CancelScope() { detail::cancel_flag = previous_; }

}  // namespace ltlc
