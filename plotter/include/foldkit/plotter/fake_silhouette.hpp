// A fake Silhouette plotter: consumes the byte stream a real one would receive, answers the
// queries a real one answers (status ESC 0x05, `FG`, registration-mark search) and keeps the
// job so tests can decode it. It refuses, as listed and not executed, what a real machine
// would not do or what no capture or reference driver shows a machine doing (each refusal
// keeps its reason): unknown or malformed commands, a `D` with more coordinate pairs than
// max_pairs_per_draw (one: firmware honouring more is not confirmed), a holder the machine does
// not have (`J2` on a one-holder Portrait), speed or force outside its range, an AutoBlade depth
// `TF` when holder 1 holds no AutoBlade or for another holder, and calibration commands (`TB72`,
// `FB`), which change a real machine for good. Used in-process by MockTransport and behind
// umockdev's fake USB device in the libusb test.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/silhouette_protocol.hpp"

namespace foldkit::plotter {

struct SilhouetteModel;

struct FakeSilhouetteOptions {
  std::string fg_reply = "CAMEO 3 V1.60    ";  // `FG` answer, without the ETX
  int busy_polls = 0;                          // answer "1" (moving) to this many status polls before "0"
  // Answers to the status polls after the busy ones, one character each ("3" paused, "2" no
  // media, "1" moving, "0" ready), then idle_status for good.
  std::string status_script;
  char idle_status = gpgl::kStatusReady;  // gpgl::kStatusNoMedia simulates "no media loaded"
  bool marks_found = true;                // registration search answers "    0" (found) or "    1"
  // The machine (defaults: a Cameo 3 with an AutoBlade in holder 1).
  int tool_holders = 2;
  int speed_max = 10;
  int force_max = 33;
  bool autoblade_in_holder1 = true;
  int max_pairs_per_draw = 1;
  // After answering this status poll (1-based), also queue a stale "0" answer, as a reply
  // left over from an earlier query would sit in the IN pipe: a sender that does not drain it
  // reads "ready" while the machine is still moving. 0: never.
  int stale_ready_after_poll = 0;
};

// The fake's machine profile for a model (holders, speed range).
FakeSilhouetteOptions fake_options_for(const SilhouetteModel& model);

class FakeSilhouette {
 public:
  explicit FakeSilhouette(FakeSilhouetteOptions options = {});

  // Feeds bytes as they arrive on the wire.
  void receive(std::string_view bytes);
  // Takes the replies produced so far (empty if none).
  std::string take_replies();
  // Takes the first reply only (up to and with its ETX), as one USB IN transfer would carry it.
  std::string take_reply();
  bool has_replies() const { return !replies_.empty(); }

  // Every byte received, escapes included, and the job alone (escapes removed).
  const std::string& received() const { return received_; }
  const std::string& job_bytes() const { return job_; }
  // The job so far as tool-tagged strokes per holder (what the plotter would cut).
  DecodedGpgl decoded() const { return decode_gpgl(job_.substr(0, job_.size() - pending_.size())); }
  // Commands it refused, without their ETX, and why (same order).
  const std::vector<std::string>& rejected() const { return rejected_; }
  const std::vector<std::string>& rejection_reasons() const { return reasons_; }
  int status_polls() const { return status_polls_; }
  int inits() const { return inits_; }
  // Job bytes that arrived while its last status answer was "1" (moving).
  std::size_t job_bytes_while_moving() const { return bytes_while_moving_; }

 private:
  void on_command(const std::string& command);
  std::optional<std::string> refusal(const std::string& command) const;
  FakeSilhouetteOptions options_;
  std::string received_, job_, pending_, replies_;
  std::vector<std::string> rejected_, reasons_;
  std::size_t script_at_ = 0, bytes_while_moving_ = 0;
  bool after_escape_ = false, moving_ = false;
  int status_polls_ = 0, inits_ = 0, busy_left_ = 0;
};

}  // namespace foldkit::plotter
