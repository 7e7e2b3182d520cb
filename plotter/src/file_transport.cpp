#include "foldkit/plotter/file_transport.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "foldkit/io/atomic_file.hpp"

namespace foldkit::plotter {

namespace {

speed_t baud_constant(int baud) {
  switch (baud) {
    case 1200: return B1200;
    case 2400: return B2400;
    case 4800: return B4800;
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    default: throw DeviceError("unsupported baud rate " + std::to_string(baud));
  }
}

}  // namespace

FileTransport::FileTransport(std::string path, FileTransportOptions options) : path_(std::move(path)) {
  struct stat st {};
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  if (!exists || S_ISREG(st.st_mode)) return;  // plain file: buffered, written atomically
  fd_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd_ >= 0) {
    readable_ = true;
  } else {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  }
  if (fd_ < 0)
    throw DeviceError(path_ + ": cannot open: " + std::strerror(errno) +
                      (errno == EACCES ? " (is your user in the group owning it? see docs/plotters.md)" : ""));
  if (::isatty(fd_)) {
    tty_ = true;
    termios t{};
    if (::tcgetattr(fd_, &t) == 0) {
      ::cfmakeraw(&t);
      ::cfsetispeed(&t, baud_constant(options.baud));
      ::cfsetospeed(&t, baud_constant(options.baud));
      t.c_cflag |= CLOCAL | CREAD;
      ::tcsetattr(fd_, TCSANOW, &t);
    }
  }
}

FileTransport::~FileTransport() {
  if (fd_ >= 0) ::close(fd_);
}

void FileTransport::write(std::string_view bytes) {
  if (fd_ < 0) {
    buffer_.append(bytes);
    return;
  }
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      throw WriteError(path_ + ": write failed after " + std::to_string(done) + " bytes: " + std::strerror(errno),
                       done);
    }
    done += static_cast<std::size_t>(n);
  }
}

std::string FileTransport::read(std::chrono::milliseconds timeout) {
  if (fd_ < 0 || !readable_) return {};
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (r <= 0) return {};
  char buf[256];
  const ssize_t n = ::read(fd_, buf, sizeof buf);
  if (n < 0) {
    if (errno == EINTR || errno == EAGAIN) return {};
    throw DeviceError(path_ + ": read failed: " + std::strerror(errno));
  }
  return std::string(buf, static_cast<std::size_t>(n));
}

TransportStatus FileTransport::status() const {
  // A usblp node answers reads only if the printer sends something; we treat ttys and lp
  // nodes opened read-write as readable and let the sender's timeouts decide.
  return TransportStatus{true, fd_ >= 0 && readable_, fd_ < 0, (fd_ < 0 ? "file " : tty_ ? "tty " : "device ") + path_};
}

void FileTransport::finish() {
  if (fd_ < 0) {
    write_file_atomic(path_, buffer_);
  } else if (tty_) {
    ::tcdrain(fd_);
  }
}

}  // namespace foldkit::plotter
