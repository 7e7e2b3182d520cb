// How job bytes reach a plotter: USB (libusb), a file or tty, or an in-process mock device.
// One small interface so the sender does not care which.
#pragma once

#include <chrono>
#include <stdexcept>
#include <string>
#include <string_view>

namespace foldkit::plotter {

// The device failed or went away (not the user's input): the CLI reports it with exit 1.
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TransportStatus {
  bool connected = true;
  bool can_read = false;     // replies (status, FG) can be read back
  bool plain_file = false;   // a job file, not a device: gets the job bytes only, no escapes
  std::string description;   // e.g. "USB 001:004 Silhouette Cameo 3", "file out.gpgl"
};

class Transport {
 public:
  virtual ~Transport() = default;
  // Sends all bytes or throws DeviceError.
  virtual void write(std::string_view bytes) = 0;
  // Whatever arrives within `timeout` (may be part of a reply); empty on timeout.
  virtual std::string read(std::chrono::milliseconds timeout) = 0;
  virtual TransportStatus status() const = 0;
  // The job is complete: commit buffered output (atomic plain files). Default: nothing.
  virtual void finish() {}
};

}  // namespace foldkit::plotter
