// A file or tty transport: /dev/usb/lp0 (usblp), /dev/ttyUSB0 (serial HPGL cutters), or a plain
// file. A plain file is written atomically at finish(); a device is written as bytes arrive.
#pragma once

#include <string>

#include "foldkit/plotter/transport.hpp"

namespace foldkit::plotter {

struct FileTransportOptions {
  int baud = 9600;  // ttys only: raw mode 8N1 at this speed
};

class FileTransport : public Transport {
 public:
  // Throws DeviceError if a device cannot be opened.
  explicit FileTransport(std::string path, FileTransportOptions options = {});
  ~FileTransport() override;
  FileTransport(const FileTransport&) = delete;
  FileTransport& operator=(const FileTransport&) = delete;

  void write(std::string_view bytes) override;
  std::string read(std::chrono::milliseconds timeout) override;
  TransportStatus status() const override;
  void finish() override;

 private:
  std::string path_;
  int fd_ = -1;  // devices only
  bool readable_ = false;
  bool tty_ = false;
  std::string buffer_;  // plain files only
};

}  // namespace foldkit::plotter
