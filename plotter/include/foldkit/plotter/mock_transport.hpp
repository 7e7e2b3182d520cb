// An in-process transport backed by a FakeSilhouette. It can be told to vanish after N bytes
// (like a cable pulled mid-job) to exercise the sender's error path.
#pragma once

#include <memory>
#include <optional>

#include "foldkit/plotter/fake_silhouette.hpp"
#include "foldkit/plotter/transport.hpp"

namespace foldkit::plotter {

struct MockTransportOptions {
  FakeSilhouetteOptions device;
  std::optional<std::size_t> vanish_after_bytes;  // accept this many bytes, then disconnect
  std::chrono::milliseconds write_delay{0};       // per write, like a plotter that is cutting
};

class MockTransport : public Transport {
 public:
  explicit MockTransport(MockTransportOptions options = {});
  void write(std::string_view bytes) override;
  std::string read(std::chrono::milliseconds timeout) override;
  TransportStatus status() const override;

  const FakeSilhouette& device() const { return device_; }
  std::size_t writes() const { return writes_; }

 private:
  MockTransportOptions options_;
  FakeSilhouette device_;
  std::size_t bytes_ = 0, writes_ = 0;
  bool vanished_ = false;
};

}  // namespace foldkit::plotter
