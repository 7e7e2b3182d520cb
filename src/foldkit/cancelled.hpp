// Cancellation as one exception type, for the stages that have no partial result worth
// returning when their CancelToken is requested (Ctrl-C, a closed client). It is neither the
// input's fault (InputError) nor the options' (UsageError, foldkit/error.hpp): the CLI exits
// 130 for it, as for Ctrl-C. Stages with a partial result report cancellation as a status.
#pragma once

#include <stdexcept>
#include <string>

namespace foldkit {

// `where` names the stage or the model: "layout: cancelled", "heart: cancelled".
class Cancelled : public std::runtime_error {
 public:
  explicit Cancelled(const std::string& where)
      : std::runtime_error(where.empty() ? "cancelled" : where + ": cancelled") {}
};

}  // namespace foldkit
