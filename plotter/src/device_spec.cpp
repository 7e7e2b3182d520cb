#include "foldkit/plotter/device_spec.hpp"

#include <filesystem>
#include <sstream>

#include "foldkit/error.hpp"
#include "foldkit/plotter/silhouette_model.hpp"
#include "foldkit/plotter/silhouette_protocol.hpp"

namespace foldkit::plotter {

namespace {

namespace fs = std::filesystem;

std::size_t to_count(const std::string& v, const std::string& what) {
  std::size_t used = 0;
  unsigned long n = 0;
  try {
    n = std::stoul(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size()) throw UsageError(what + " needs a whole number, not \"" + v + "\"");
  return n;
}

DeviceSpec parse_mock(const std::string& spec) {
  DeviceSpec d;
  d.kind = DeviceSpec::Mock;
  if (spec == "mock") return d;
  std::stringstream items(spec.substr(5));
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (key == "vanish-after") d.mock.vanish_after_bytes = to_count(value, "mock:vanish-after=");
    else if (key == "status" && value.find_first_not_of("01234") == std::string::npos)
      d.mock.device.status_script = value;
    else if (key == "no-media" && value.empty()) d.mock.device.idle_status = gpgl::kStatusNoMedia;
    else if (key == "busy") d.mock.device.busy_polls = static_cast<int>(to_count(value, "mock:busy="));
    else if (key == "delay-ms") d.mock.write_delay = std::chrono::milliseconds(to_count(value, "mock:delay-ms="));
    else if (key == "record" && !value.empty()) d.mock_record = value;
    else
      throw UsageError("device mock: unknown option \"" + item +
                       "\" (vanish-after=BYTES, status=DIGITS, no-media, busy=N, delay-ms=N, record=PATH)");
  }
  return d;
}

}  // namespace

DeviceSpec parse_device_spec(const std::string& spec) {
  DeviceSpec d;
  if (spec == "usb" || spec.rfind("usb:", 0) == 0) {
    d.kind = DeviceSpec::Usb;
    if (spec.size() > 4) {
      d.usb_model = spec.substr(4);
      if (!find_silhouette_model(d.usb_model)) {
        // The known keys themselves, not a CLI command: the library's messages name no flags.
        std::string known;
        for (const SilhouetteModel& m : silhouette_models()) known += (known.empty() ? "" : ", ") + m.key;
        throw UsageError("device " + spec + ": unknown model \"" + d.usb_model + "\" (known: " + known + ")");
      }
    }
  } else if (spec == "mock" || spec.rfind("mock:", 0) == 0) {
    d = parse_mock(spec);
  } else if ((spec.rfind("file:", 0) == 0 || spec.rfind("tty:", 0) == 0) && spec.find(':') + 1 < spec.size()) {
    d.tty = spec[0] == 't';
    d.path = spec.substr(spec.find(':') + 1);
    std::error_code ec;
    const auto st = fs::status(d.path, ec);
    const bool node = !ec && fs::exists(st) && !fs::is_regular_file(st);
    if (d.tty && !node) throw UsageError("device " + spec + ": no such device (is the cutter plugged in?)");
    d.kind = node ? DeviceSpec::Node : DeviceSpec::JobFile;
  } else {
    throw UsageError("the device must be usb, usb:MODEL, mock[:OPTIONS], file:PATH or tty:PATH, not \"" + spec +
                     "\" (see foldkit plotters)");
  }
  d.text = spec;
  return d;
}

}  // namespace foldkit::plotter
