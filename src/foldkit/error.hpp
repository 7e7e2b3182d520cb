// The library's small exception tree. The CLI maps these to messages and exit codes:
// InputError -> 1 (bad file, bad mesh), UsageError -> 2 (bad options), Cancelled -> 130 (as
// Ctrl-C). Normal outcomes (no net found, out of budget) are statuses in result structs
// (foldkit/stop.hpp's Outcome), never exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace foldkit {

// Something is wrong with what the user gave us (file, mesh, net). `where` names the file.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what) {}
};

// Options that contradict each other or are out of range.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writing an output failed (unwritable path, full disk). Earlier outputs stay intact.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& where, const std::string& what) : std::runtime_error(where + ": " + what) {}
};

// Cancellation as one exception type, for the stages that have no partial result worth
// returning when their Stop's cancel token is requested (Ctrl-C, a closed client). It is neither
// the input's fault (InputError) nor the options' (UsageError). Stages with a partial result
// report cancellation as Outcome::Cancelled instead. `where` names the stage or the model:
// "layout: cancelled", "heart: cancelled".
class Cancelled : public std::runtime_error {
 public:
  explicit Cancelled(const std::string& where)
      : std::runtime_error(where.empty() ? "cancelled" : where + ": cancelled") {}
};

}  // namespace foldkit
