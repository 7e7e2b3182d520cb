#include "serve/send_to_plotter.hpp"

#include <memory>

#include "foldkit/error.hpp"
#include "foldkit/plotter/cut_job.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/fake_silhouette.hpp"
#include "foldkit/plotter/layout_document.hpp"
#include "foldkit/plotter/mock_transport.hpp"
#include "foldkit/plotter/plan_paths.hpp"
#include "foldkit/plotter/send_job.hpp"
#include "foldkit/plotter/usb_transport.hpp"

namespace foldkit::serve {

using namespace foldkit::plotter;

nlohmann::json list_plotters() {
  nlohmann::json devices = nlohmann::json::array();
  devices.push_back({{"id", "mock"}, {"model", "cameo3"}, {"name", "mock Cameo 3 (no machine: tries the job)"}});
  nlohmann::json j;
  try {
    for (const UsbDeviceInfo& d : list_usb_plotters())
      devices.push_back(
          {{"id", "usb"},
           {"model", d.model ? d.model->key : ""},
           {"name", (d.model ? d.model->name : std::string("USB plotter")) + " (USB " + bus_address(d) + ")"},
           {"bus", bus_address(d)}});
  } catch (const std::exception& e) {
    j["usb_error"] = e.what();
  }
  j["devices"] = devices;
  return j;
}

CutOutcome send_page_to_plotter(const std::string& layout_json, int page, const std::string& device,
                                const Material& material, const ProgressCallback& progress, const Stop& stop) {
  const LayoutDocument layout = parse_layout(layout_json, "layout");
  if (page < 0 || page >= static_cast<int>(layout.pages.size()))
    throw UsageError("the layout has " + std::to_string(layout.pages.size()) + " page(s), not page " +
                     std::to_string(page + 1));
  std::unique_ptr<Transport> transport;
  const SilhouetteModel* model = find_silhouette_model("cameo3");
  CutOutcome outcome;
  SendOptions send;
  send.stop = stop;
  if (device == "usb") {
    auto usb = std::make_unique<UsbTransport>(UsbOptions{});
    model = &usb->model();
    outcome.device = model->name + " (USB)";
    transport = std::move(usb);
  } else if (device == "mock") {
    MockTransportOptions mo;
    const FakeSilhouetteOptions profile = fake_options_for(*model);
    mo.device.tool_holders = profile.tool_holders;
    mo.device.speed_max = profile.speed_max;
    mo.device.force_max = profile.force_max;
    mo.device.autoblade_in_holder1 = profile.autoblade_in_holder1;
    mo.write_delay = std::chrono::milliseconds(20);  // like a machine that is cutting: progress to watch
    outcome.device = "mock " + model->name;
    transport = std::make_unique<MockTransport>(mo);
    send.poll_interval = std::chrono::milliseconds(5);
  } else {
    throw UsageError("\"device\" must be mock or usb");
  }
  const EncodedJob job = encode_gpgl(plan_paths(cut_job_from_layout(layout, page, material)), *model);
  const SendResult r = send_job(*transport, job, send, progress);
  outcome.bytes_sent = r.bytes_sent;
  outcome.chunks = r.chunks;
  return outcome;
}

}  // namespace foldkit::serve
