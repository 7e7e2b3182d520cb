// foldkit plotters [--models]
// Lists the cutting plotters connected over USB (libusb, the model table in
// plotter/src/silhouette_model.cpp), and says plainly when there is none; --models lists the
// machines foldkit knows.
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "foldkit/plotter/usb_transport.hpp"

namespace foldkit::cli {

using namespace foldkit::plotter;

// Also behind `foldkit cut --list-devices`.
void print_plotter_models(std::ostream& out) {
  out << "Known Silhouette models (--device usb:KEY, --model KEY):\n";
  for (const auto& m : silhouette_models()) {
    char id[16];
    std::snprintf(id, sizeof id, "%04x:%04x", m.vendor_id, m.product_id);
    out << "  " << std::left << std::setw(14) << m.key << id << "  " << std::setw(40) << m.name << m.tool_holders
        << (m.tool_holders == 1 ? " holder, " : " holders, ") << "speed 1-" << m.speed_max << ", width " << std::fixed
        << std::setprecision(1) << m.cut_width_mm << " mm"
        << ", " << to_string(m.dialect) << " commands"
        << (m.confirmed ? "" : " (width/mats/identity not confirmed by a capture or reference driver)") << "\n";
  }
  out << "  HPGL cutters: --device tty:/dev/ttyUSB0 (or file:/dev/usb/lp0) --protocol hpgl\n";
}

namespace {

// Device nodes an HPGL cutter (USB-serial adapter or USB printer class) could be behind; we
// cannot tell whether a cutter is on the other end.
std::vector<std::string> serial_and_printer_nodes() {
  std::vector<std::string> out;
  std::error_code ec;
  const std::pair<const char*, std::vector<const char*>> places[] = {{"/dev", {"ttyUSB", "ttyACM"}},
                                                                     {"/dev/usb", {"lp"}}};
  for (const auto& [dir, prefixes] : places)
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      for (const char* prefix : prefixes)
        if (name.rfind(prefix, 0) == 0) out.push_back(e.path().string());
    }
  std::sort(out.begin(), out.end());
  return out;
}

void list_connected(CommandContext& ctx) {
  std::vector<UsbDeviceInfo> found;
  int seen = 0;
  try {
    found = list_usb_plotters();
    seen = usb_device_count();
  } catch (const DeviceError& e) {
    std::cerr << "foldkit plotters: cannot look for USB plotters: " << e.what() << "\n";
    ctx.exit_code = kBadInput;
    return;
  }
  if (found.empty()) {
    std::cout << "No cutting plotter found on USB (" << seen << " USB device" << (seen == 1 ? "" : "s")
              << " seen, none of them a known Silhouette/Graphtec model; `foldkit plotters --models` lists "
                 "them).\nIs it switched on and plugged in? Without permission it is still listed; see the "
                 "udev rule in docs/plotters.md.\n";
  } else {
    std::cout << "Connected cutting plotters:\n";
    for (const UsbDeviceInfo& d : found) {
      char id[16];
      std::snprintf(id, sizeof id, "%04x:%04x", d.vendor_id, d.product_id);
      std::cout << "  USB " << bus_address(d) << "  " << id << "  " << std::left << std::setw(28) << d.model->name
                << "--device usb:" << d.model->key << "\n";
    }
  }
  const auto nodes = serial_and_printer_nodes();
  if (!nodes.empty()) {
    std::cout << "Serial and printer device nodes (an HPGL cutter may be behind one; not probed):";
    for (const auto& n : nodes) std::cout << " " << n;
    std::cout << "\n  use --device tty:PATH or file:PATH with --protocol hpgl\n";
  }
}

CommandRegistrar reg(71, [](CLI::App& app, CommandContext& ctx) {
  auto models = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("plotters", "List the cutting plotters connected over USB");
  cmd->add_flag("--models", *models, "List the plotter models foldkit knows instead");
  cmd->callback([models, &ctx]() {
    if (*models) print_plotter_models(std::cout);
    else list_connected(ctx);
  });
});

}  // namespace
}  // namespace foldkit::cli
