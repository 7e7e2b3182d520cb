// How job bytes reach a plotter: USB (libusb), a file or tty, or an in-process mock device.
// One small interface so the sender does not care which.
#pragma once

#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace foldkit::plotter {

// The device failed or went away (not the user's input): the CLI reports it with exit 1.
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A write that failed part-way: the first `accepted` bytes of it reached the device. The
// sender uses this to know which commands the plotter got whole (for --resume).
class WriteError : public DeviceError {
 public:
  WriteError(const std::string& what, std::size_t accepted) : DeviceError(what), accepted_(accepted) {}
  std::size_t accepted() const { return accepted_; }

 private:
  std::size_t accepted_;
};

struct TransportStatus {
  bool connected = true;
  bool can_read = false;    // replies (status, FG) can be read back
  bool plain_file = false;  // a job file, not a device: gets the job bytes only, no escapes
  std::string description;  // e.g. "USB 001:004 Silhouette Cameo 3", "file out.gpgl"
};

class Transport {
 public:
  virtual ~Transport() = default;
  // Sends all bytes or throws DeviceError (WriteError when part of them got through).
  virtual void write(std::string_view bytes) = 0;
  // Whatever arrives within `timeout` (may be part of a reply); empty on timeout.
  virtual std::string read(std::chrono::milliseconds timeout) = 0;
  virtual TransportStatus status() const = 0;
  // The job is complete: commit buffered output (atomic plain files). Default: nothing.
  virtual void finish() {}
};

}  // namespace foldkit::plotter
