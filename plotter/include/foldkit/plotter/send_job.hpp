// Sending an encoded job through a transport. GPGL: init, ask the model (`FG`), then chunks of
// at most 1 KiB each ending on an ETX, polling status (ESC 0x05 -> "0"+ETX) before each chunk
// (stale replies drained first); a registration-mark search waits for its answer. HPGL: plain chunked writes.
// On failure throws SendError saying how far it got and which layout path was interrupted.
// Stopping (SendOptions::stop: Ctrl-C's token, or a time limit) happens between chunks and sends
// the job's end-of-job commands, which lift the tool and park it.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "foldkit/plotter/encoded_job.hpp"
#include "foldkit/plotter/transport.hpp"
#include "foldkit/progress.hpp"
#include "foldkit/stop.hpp"

namespace foldkit::plotter {

struct SendOptions {
  std::size_t chunk_bytes = 1024;
  bool init = true;         // GPGL: send ESC 0x04 first (devices only)
  bool query_model = true;  // GPGL: ask `FG` and report it (readable devices only)
  std::chrono::milliseconds status_timeout{5000};
  std::chrono::milliseconds fg_timeout{10000};
  std::chrono::milliseconds marks_timeout{40000};
  // How long the machine may keep answering "1" (moving) before a chunk: a dense 1 KiB chunk
  // at low speed can take minutes, so this is long (`foldkit cut --busy-timeout`); it only
  // bounds a machine that never gets ready. Counted from the first "1" of a wait.
  std::chrono::milliseconds ready_timeout{1800000};
  // Before each status poll, replies already waiting (a late answer to an earlier query) are
  // read and dropped, up to this long, so the poll's own answer is the one read.
  std::chrono::milliseconds drain_timeout{2};
  bool drain_stale_replies = true;  // false only to show, in a test, what draining prevents
  // Status "2" (no media): 0 gives up at once, otherwise wait this long for a sheet.
  std::chrono::milliseconds media_timeout{0};
  // Status "3" (paused on the machine): wait this long for the user to resume it.
  std::chrono::milliseconds pause_timeout{300000};
  std::chrono::milliseconds poll_interval{200};
  // Called after every chunk with the end of the last command the device received whole,
  // so a caller can keep a resume point (SendError::delivered() after a failure).
  std::function<void(std::size_t delivered)> on_delivered;
  // The cancel token (Ctrl-C, a closed client) and an optional time limit for the whole send
  // (seconds from its start and/or a deadline; default none: a cut takes as long as the
  // machine needs). Checked before each chunk; either one parks the tool and throws SendError
  // (cancelled() true for the token). The budget is not used: a job is sent whole or stopped.
  Stop stop;
};

struct SendResult {
  std::size_t bytes_sent = 0;
  int chunks = 0;
  int status_polls = 0;
  int stale_replies_dropped = 0;  // replies drained before a status poll
  std::string device_model;       // `FG` answer, trimmed; empty if not asked
};

// `delivered`: job bytes up to the end of the last command the device received whole; the job
// can go on from there (resume_job.hpp). `cancelled`: stopped by the cancel token, after the
// end-of-job commands lifted the tool and parked it (unless lifting failed, which the message
// says). A send stopped by its time limit parks the same way, with cancelled() false.
class SendError : public DeviceError {
 public:
  SendError(const std::string& what, std::size_t bytes_sent, std::optional<PathSpan> path, std::size_t delivered = 0,
            bool cancelled = false)
      : DeviceError(what), bytes_sent_(bytes_sent), path_(std::move(path)), delivered_(delivered),
        cancelled_(cancelled) {}
  std::size_t bytes_sent() const { return bytes_sent_; }
  const std::optional<PathSpan>& path() const { return path_; }
  std::size_t delivered() const { return delivered_; }
  bool cancelled() const { return cancelled_; }

 private:
  std::size_t bytes_sent_;
  std::optional<PathSpan> path_;
  std::size_t delivered_;
  bool cancelled_;
};

// Progress: one event per chunk (stage "send page N", the path reached), and stage
// "plotter" events while it waits for a paused machine or for media.
SendResult send_job(Transport& transport, const EncodedJob& job, const SendOptions& options = {},
                    const ProgressCallback& progress = {});

}  // namespace foldkit::plotter
