#include "foldkit/plotter/usb_transport.hpp"

#include <libusb.h>

#include <cstdio>
#include <cstring>

namespace foldkit::plotter {

namespace {

constexpr unsigned char kEndpointOut = 0x01;
constexpr unsigned char kEndpointIn = 0x82;
constexpr int kInterface = 0;

std::string usb_error(const char* what, int rc) {
  std::string s = std::string(what) + ": " + libusb_error_name(rc);
  if (rc == LIBUSB_ERROR_ACCESS) s += " (no permission: install the udev rule from docs/plotters.md, or run as root)";
  if (rc == LIBUSB_ERROR_BUSY) s += " (another program is using the plotter)";
  return s;
}

struct Context {
  libusb_context* ctx = nullptr;
  Context() {
    const int rc = libusb_init(&ctx);
    if (rc != 0) throw DeviceError(usb_error("cannot start libusb", rc));
  }
  ~Context() {
    if (ctx) libusb_exit(ctx);
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
};

template <class F>
void for_each_plotter(libusb_context* ctx, F&& f) {
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx, &list);
  if (n < 0) throw DeviceError(usb_error("cannot list USB devices", static_cast<int>(n)));
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) != 0) continue;
    const SilhouetteModel* m = find_silhouette_model(d.idVendor, d.idProduct);
    if (!m) continue;
    UsbDeviceInfo info{libusb_get_bus_number(list[i]), libusb_get_device_address(list[i]), d.idVendor, d.idProduct, m};
    if (f(list[i], info)) break;
  }
  libusb_free_device_list(list, 1);
}

int count_usb_devices(libusb_context* ctx) {
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx, &list);
  if (n < 0) return 0;
  libusb_free_device_list(list, 1);
  return static_cast<int>(n);
}

}  // namespace

std::string bus_address(const UsbDeviceInfo& d) {
  char where[16];
  std::snprintf(where, sizeof where, "%03d:%03d", d.bus, d.address);
  return where;
}

int usb_device_count() {
  Context c;
  return count_usb_devices(c.ctx);
}

std::vector<UsbDeviceInfo> list_usb_plotters() {
  Context c;
  std::vector<UsbDeviceInfo> out;
  for_each_plotter(c.ctx, [&](libusb_device*, const UsbDeviceInfo& info) {
    out.push_back(info);
    return false;
  });
  return out;
}

struct UsbTransport::Impl {
  Context context;
  libusb_device_handle* handle = nullptr;
  UsbDeviceInfo info;
  UsbOptions options;
  bool claimed = false;
  bool disconnected = false;
  ~Impl() {
    if (handle) {
      if (claimed) libusb_release_interface(handle, kInterface);
      libusb_close(handle);
    }
  }
};

UsbTransport::UsbTransport(UsbOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.options = options;
  libusb_device* found = nullptr;
  std::vector<UsbDeviceInfo> others;  // plotters seen that are not the one asked for
  for_each_plotter(s.context.ctx, [&](libusb_device* dev, const UsbDeviceInfo& info) {
    if (options.model != "auto" && info.model->key != options.model) {
      others.push_back(info);
      return false;
    }
    found = libusb_ref_device(dev);
    s.info = info;
    return true;
  });
  if (!found) {
    std::string what =
        options.model == "auto" ? "no Silhouette plotter found on USB" : "no " + options.model + " found on USB";
    if (others.empty()) {
      what += " (" + std::to_string(count_usb_devices(s.context.ctx)) +
              " USB devices seen, none of them a known plotter; is it switched on and plugged in? "
              "`foldkit plotters` lists what is connected)";
    } else {
      what += "; found:";
      for (const UsbDeviceInfo& o : others)
        what += " " + o.model->name + " at " + bus_address(o) + " (device usb:" + o.model->key + ")";
    }
    throw DeviceError(what);
  }
  const int rc = libusb_open(found, &s.handle);
  libusb_unref_device(found);
  if (rc != 0) throw DeviceError(usb_error(("cannot open " + s.info.model->name).c_str(), rc));

  // usblp claims printer-class devices; a failing query means "no driver" (plotters.md).
  if (libusb_kernel_driver_active(s.handle, kInterface) == 1) {
    const int d = libusb_detach_kernel_driver(s.handle, kInterface);
    if (d != 0 && d != LIBUSB_ERROR_NOT_FOUND)
      throw DeviceError(usb_error("cannot detach the kernel printer driver", d));
  }
  // Only set the configuration if it differs: setting it resets some devices.
  int config = 0;
  if (libusb_get_configuration(s.handle, &config) == 0 && config != 1) {
    const int c = libusb_set_configuration(s.handle, 1);
    if (c != 0) throw DeviceError(usb_error("cannot set USB configuration 1", c));
  }
  const int claim = libusb_claim_interface(s.handle, kInterface);
  if (claim != 0) throw DeviceError(usb_error("cannot claim the plotter's interface 0", claim));
  s.claimed = true;
}

UsbTransport::~UsbTransport() = default;

void UsbTransport::write(std::string_view bytes) {
  Impl& s = *impl_;
  if (s.disconnected) throw WriteError("plotter disconnected", 0);
  std::size_t done = 0;
  int timeouts = 0;
  bool cleared_halt = false;
  while (done < bytes.size()) {
    int transferred = 0;
    const int rc = libusb_bulk_transfer(
        s.handle, kEndpointOut, reinterpret_cast<unsigned char*>(const_cast<char*>(bytes.data() + done)),
        static_cast<int>(bytes.size() - done), &transferred, static_cast<unsigned>(s.options.write_timeout.count()));
    done += static_cast<std::size_t>(std::max(0, transferred));
    if (rc == 0) continue;
    if (rc == LIBUSB_ERROR_TIMEOUT) {
      // The plotter is busy (moving): keep waiting unless it accepts nothing several times.
      if (transferred > 0) timeouts = 0;
      else if (++timeouts > s.options.write_retries)
        throw WriteError("USB write timed out " + std::to_string(timeouts) + " times after " + std::to_string(done) +
                             " of " + std::to_string(bytes.size()) + " bytes",
                         done);
      continue;
    }
    if (rc == LIBUSB_ERROR_PIPE && !cleared_halt) {
      cleared_halt = true;
      libusb_clear_halt(s.handle, kEndpointOut);
      continue;
    }
    if (rc == LIBUSB_ERROR_NO_DEVICE) s.disconnected = true;
    throw WriteError(
        usb_error(("USB write failed after " + std::to_string(done) + " of " + std::to_string(bytes.size()) + " bytes")
                      .c_str(),
                  rc),
        done);
  }
}

std::string UsbTransport::read(std::chrono::milliseconds timeout) {
  Impl& s = *impl_;
  if (s.disconnected) throw DeviceError("plotter disconnected");
  unsigned char buf[64];
  std::memset(buf, 0, sizeof buf);
  int transferred = 0;
  const int rc = libusb_bulk_transfer(s.handle, kEndpointIn, buf, sizeof buf, &transferred,
                                      static_cast<unsigned>(std::max<long>(1, timeout.count())));
  if (rc == LIBUSB_ERROR_TIMEOUT) return std::string(reinterpret_cast<char*>(buf), std::max(0, transferred));
  if (rc != 0) {
    if (rc == LIBUSB_ERROR_NO_DEVICE) s.disconnected = true;
    throw DeviceError(usb_error("USB read failed", rc));
  }
  return std::string(reinterpret_cast<char*>(buf), static_cast<std::size_t>(transferred));
}

TransportStatus UsbTransport::status() const {
  const Impl& s = *impl_;
  return TransportStatus{!s.disconnected, true, false, "USB " + bus_address(s.info) + " " + s.info.model->name};
}

const SilhouetteModel& UsbTransport::model() const { return *impl_->info.model; }

}  // namespace foldkit::plotter
