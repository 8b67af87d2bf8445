// Cooperative cancellation of a long computation running on a thread of its own (the
// aft+delaunay pipeline's whole-domain attempt, made beside the AFT: see mesh_aft_delaunay).
//
// A thread that may be cancelled holds a CancelScope on a flag; the method's loops call
// throw_if_cancelled(), which throws Cancelled once the flag is set. Cancelled is deliberately
// not a std::exception: the methods' own handlers (a step over its caps, caught as
// std::exception or std::runtime_error) must not take it for a failure and carry on. Threads
// without a scope (every ordinary call) never throw it, at the cost of a thread-local load.
#pragma once

#include <atomic>

namespace tetfront {

/// Thrown by throw_if_cancelled() on a thread whose CancelScope flag is set.
struct Cancelled {};

namespace detail {
inline thread_local const std::atomic<bool>* tls_cancel = nullptr;
}  // namespace detail

/// Makes `flag` the calling thread's cancellation flag for the scope's lifetime.
class CancelScope {
 public:
  explicit CancelScope(const std::atomic<bool>& flag) : previous_(detail::tls_cancel) {
    detail::tls_cancel = &flag;
  }
  ~CancelScope() { detail::tls_cancel = previous_; }
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  const std::atomic<bool>* previous_;
};

/// Throws Cancelled when the calling thread's flag is set (never without a CancelScope).
inline void throw_if_cancelled() {
  const std::atomic<bool>* f = detail::tls_cancel;
  if (f != nullptr && f->load(std::memory_order_relaxed)) throw Cancelled{};
}

}  // namespace tetfront
