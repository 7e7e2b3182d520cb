// A fake Silhouette plotter: consumes the byte stream a real one would receive, answers the
// queries a real one answers (status ESC 0x05, `FG`, registration-mark search) and keeps the
// job so tests can decode it. Commands it does not know or cannot parse (bad numbers, an odd
// number of coordinates) are rejected as a real one ignores them: listed, not executed. Used in-process by MockTransport and behind umockdev's fake USB
// device in the libusb test.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foldkit/plotter/decode_gpgl.hpp"

namespace foldkit::plotter {

struct FakeSilhouetteOptions {
  std::string fg_reply = "CAMEO 3 V1.60    ";  // `FG` answer, without the ETX
  int busy_polls = 0;        // answer "1" (moving) to this many status polls before "0"
  // Answers to the status polls after the busy ones, one character each ("3" paused, "2" no
  // media, "1" moving, "0" ready), then idle_status for good.
  std::string status_script;
  char idle_status = '0';    // '2' simulates "no media loaded"
  bool marks_found = true;   // registration search answers "    0" (found) or "    1"
};

class FakeSilhouette {
 public:
  explicit FakeSilhouette(FakeSilhouetteOptions options = {});

  // Feeds bytes as they arrive on the wire.
  void receive(std::string_view bytes);
  // Takes the replies produced so far (empty if none).
  std::string take_replies();
  bool has_replies() const { return !replies_.empty(); }

  // Every byte received, escapes included, and the job alone (escapes removed).
  const std::string& received() const { return received_; }
  const std::string& job_bytes() const { return job_; }
  // The job so far as tool-tagged strokes per holder (what the plotter would cut).
  DecodedGpgl decoded() const { return decode_gpgl(job_.substr(0, job_.size() - pending_.size())); }
  // Commands it refused, without their ETX.
  const std::vector<std::string>& rejected() const { return rejected_; }
  int status_polls() const { return status_polls_; }
  int inits() const { return inits_; }

 private:
  void on_command(const std::string& command);
  FakeSilhouetteOptions options_;
  std::string received_, job_, pending_, replies_;
  std::vector<std::string> rejected_;
  std::size_t script_at_ = 0;
  bool after_escape_ = false;
  int status_polls_ = 0, inits_ = 0, busy_left_ = 0;
};

}  // namespace foldkit::plotter
