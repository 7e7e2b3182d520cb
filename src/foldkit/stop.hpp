// How every long stage is stopped and how it says why it ended (issue 18 item 3).
//
// A `Stop` is a stage's Options field `stop`: the caller's cancel token (Ctrl-C, a closed
// client), a time limit (seconds from the stage's start, and/or an absolute deadline shared by
// several stages) and a work budget in the stage's own unit (nets evaluated, certified
// intervals, ...: each Options says which). Zero means no limit; the stage's Options give its
// default. Every stage reads it the same way (Stop::Clock below) and ends with an `Outcome`:
// found, not found, cancelled (the token) or out of budget (time or work). A checker's verdict
// keeps its domain words (free, collides) and says cancelled / out of budget in these.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>

#include "foldkit/progress.hpp"

namespace foldkit {

enum class Outcome {
  Found,        // the stage reached its goal (a net, a certificate, a plan, a finished simulation)
  NotFound,     // it ran to its end without reaching it
  Cancelled,    // the cancel token was requested
  OutOfBudget,  // the time limit, the deadline or the work budget ended it first
};

inline const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::Found: return "found";
    case Outcome::NotFound: return "not_found";
    case Outcome::Cancelled: return "cancelled";
    case Outcome::OutOfBudget: return "out_of_budget";
  }
  return "?";
}

struct Stop {
  using Clock = std::chrono::steady_clock;
  const CancelToken* cancel = nullptr;        // not owned; may be null
  double seconds = 0;                         // > 0: at most this long from the stage's start
  std::optional<Clock::time_point> deadline;  // and not after this (e.g. shared by several stages)
  std::int64_t budget = 0;                    // > 0: at most this much work, in the stage's unit

  // A stage's default: at most `seconds` (0: no time limit) and `budget` work units (0: none).
  static Stop limits(double seconds, std::int64_t budget = 0) {
    Stop s;
    s.seconds = seconds;
    s.budget = budget;
    return s;
  }

  // The cancel token (or its own deadline, CancelToken::set_deadline) says stop.
  bool cancelled() const { return cancel && cancel->cancelled(); }
  // Only an explicit request (Ctrl-C), not the token's deadline.
  bool requested() const { return cancel && cancel->requested(); }
  bool has_time_limit() const { return seconds > 0 || deadline.has_value(); }
  // The time the stage must end by when it started at `start` (time_point::max(): none).
  Clock::time_point deadline_from(Clock::time_point start) const {
    Clock::time_point d = Clock::time_point::max();
    if (seconds > 0) d = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    if (deadline) d = std::min(d, *deadline);
    return d;
  }
  bool out_of_budget(std::int64_t used) const { return budget > 0 && used >= budget; }
  // The same Stop for a sub-stage started now by a stage that started at `start`: the same
  // token, its time fixed as a deadline, and the sub-stage's own budget.
  Stop for_substage(Clock::time_point start, std::int64_t sub_budget = 0) const {
    Stop s;
    s.cancel = cancel;
    if (has_time_limit()) s.deadline = deadline_from(start);
    s.budget = sub_budget;
    return s;
  }
};

}  // namespace foldkit
