// The libusb transport for Silhouette plotters: find a device from the model table, detach the
// kernel's usblp driver if bound, claim interface 0 and talk over bulk endpoints 0x01 (out) and
// 0x82 (in). Writes are retried on timeouts; the sender does chunking and status polling.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "foldkit/plotter/silhouette_model.hpp"
#include "foldkit/plotter/transport.hpp"

namespace foldkit::plotter {

struct UsbDeviceInfo {
  int bus = 0, address = 0;
  std::uint16_t vendor_id = 0, product_id = 0;
  const SilhouetteModel* model = nullptr;
};

// "001:004": bus and address as lsusb prints them.
std::string bus_address(const UsbDeviceInfo& d);

// Connected plotters whose USB identity is in the model table. Empty (not an error) when
// there is no USB bus at all. Throws DeviceError if libusb cannot start.
std::vector<UsbDeviceInfo> list_usb_plotters();

// Every USB device libusb sees (plotter or not), for "found none" messages. Throws DeviceError
// if libusb cannot start.
int usb_device_count();

struct UsbOptions {
  std::string model = "auto";  // a model key, or "auto": the first known plotter
  std::chrono::milliseconds write_timeout{5000};
  int write_retries = 3;  // timeouts with nothing transferred before giving up
};

class UsbTransport : public Transport {
 public:
  // Opens and claims the first matching plotter. Throws DeviceError ("no Silhouette plotter
  // found" listing the plotters that were found instead, permissions hint on
  // LIBUSB_ERROR_ACCESS, ...).
  explicit UsbTransport(UsbOptions options = {});
  ~UsbTransport() override;
  UsbTransport(const UsbTransport&) = delete;
  UsbTransport& operator=(const UsbTransport&) = delete;

  void write(std::string_view bytes) override;
  std::string read(std::chrono::milliseconds timeout) override;
  TransportStatus status() const override;
  const SilhouetteModel& model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foldkit::plotter
