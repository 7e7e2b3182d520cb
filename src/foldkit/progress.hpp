// Progress reporting and cancellation. The library never prints: long stages take a
// ProgressCallback (may be empty) and a CancelToken, and the CLI draws bars from the events.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <string>

namespace foldkit {

struct ProgressEvent {
  std::string stage;     // e.g. "unfold", "simplify"
  double fraction = -1;  // 0..1, or -1 when unknown
  std::string message;   // one short line, e.g. "generation 12, best 3 colliding pairs"
};

using ProgressCallback = std::function<void(const ProgressEvent&)>;

// Cooperative cancellation: set by a signal handler (request()) or by a deadline.
class CancelToken {
 public:
  CancelToken() = default;
  void request() { requested_.store(true, std::memory_order_relaxed); }
  void set_deadline(std::chrono::steady_clock::time_point d) {
    deadline_ = d;
    has_deadline_ = true;
  }
  bool cancelled() const {
    if (requested_.load(std::memory_order_relaxed)) return true;
    return has_deadline_ && std::chrono::steady_clock::now() >= deadline_;
  }
  bool requested() const { return requested_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> requested_{false};
  bool has_deadline_ = false;
  std::chrono::steady_clock::time_point deadline_{};
};

inline void report(const ProgressCallback& cb, const std::string& stage, double fraction, const std::string& message) {
  if (cb) cb(ProgressEvent{stage, fraction, message});
}

}  // namespace foldkit
