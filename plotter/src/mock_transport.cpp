#include "foldkit/plotter/mock_transport.hpp"

#include <thread>

namespace foldkit::plotter {

MockTransport::MockTransport(MockTransportOptions options) : options_(std::move(options)), device_(options_.device) {}

void MockTransport::write(std::string_view bytes) {
  if (vanished_) throw WriteError("mock plotter: device disconnected", 0);
  ++writes_;
  if (options_.write_delay.count() > 0) std::this_thread::sleep_for(options_.write_delay);
  if (options_.vanish_after_bytes && bytes_ + bytes.size() > *options_.vanish_after_bytes) {
    const std::size_t accepted = *options_.vanish_after_bytes - bytes_;
    device_.receive(bytes.substr(0, accepted));
    bytes_ += accepted;
    vanished_ = true;
    throw WriteError("mock plotter: device disconnected after " + std::to_string(bytes_) + " bytes", accepted);
  }
  device_.receive(bytes);
  bytes_ += bytes.size();
}

std::string MockTransport::read(std::chrono::milliseconds) {
  if (vanished_) throw DeviceError("mock plotter: device disconnected");
  // One reply per read, as one USB IN transfer carries one: a stale reply stays queued.
  return device_.take_reply();
}

TransportStatus MockTransport::status() const {
  std::string model = options_.device.fg_reply;
  while (!model.empty() && model.back() == ' ') model.pop_back();
  return TransportStatus{!vanished_, true, false, "mock plotter \"" + model + "\""};
}

}  // namespace foldkit::plotter
