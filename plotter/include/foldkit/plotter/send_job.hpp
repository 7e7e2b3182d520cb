// Sending an encoded job through a transport. GPGL: init, ask the model (`FG`), then chunks of
// at most 1 KiB each ending on an ETX, polling status (ESC 0x05 -> "0"+ETX) before each chunk;
// a registration-mark search waits for its answer. HPGL: plain chunked writes.
// On failure throws SendError saying how far it got and which layout path was interrupted.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>

#include "foldkit/plotter/encoded_job.hpp"
#include "foldkit/plotter/transport.hpp"
#include "foldkit/progress.hpp"

namespace foldkit::plotter {

struct SendOptions {
  std::size_t chunk_bytes = 1024;
  bool init = true;          // GPGL: send ESC 0x04 first (devices only)
  bool query_model = true;   // GPGL: ask `FG` and report it (readable devices only)
  std::chrono::milliseconds status_timeout{5000};
  std::chrono::milliseconds fg_timeout{10000};
  std::chrono::milliseconds marks_timeout{40000};
  std::chrono::milliseconds ready_timeout{120000};  // waiting for "0" while the machine moves
  std::chrono::milliseconds poll_interval{200};
};

struct SendResult {
  std::size_t bytes_sent = 0;
  int chunks = 0;
  int status_polls = 0;
  std::string device_model;  // `FG` answer, trimmed; empty if not asked
};

class SendError : public DeviceError {
 public:
  SendError(const std::string& what, std::size_t bytes_sent, std::optional<PathSpan> path)
      : DeviceError(what), bytes_sent_(bytes_sent), path_(path) {}
  std::size_t bytes_sent() const { return bytes_sent_; }
  const std::optional<PathSpan>& path() const { return path_; }

 private:
  std::size_t bytes_sent_;
  std::optional<PathSpan> path_;
};

SendResult send_job(Transport& transport, const EncodedJob& job, const SendOptions& options = {},
                    const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace foldkit::plotter
