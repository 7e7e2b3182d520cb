// The page's "send to plotter" panel: which plotters there are (the USB ones `foldkit plotters`
// finds, and the mock device for trying without a machine), and cutting one page of a job's
// layout on one of them with progress and cancel. The same plotter stages as `foldkit cut`
// (cut_job_from_layout -> plan_paths -> encode_gpgl -> send_job).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "foldkit/plotter/material.hpp"
#include "foldkit/progress.hpp"
#include "foldkit/stop.hpp"

namespace foldkit::serve {

// {"devices": [{"id": "mock", "name": ...}, {"id": "usb", "model": "cameo3", "name": ..., "bus": "001:004"}],
//  "usb_error": "..." when libusb could not look}
nlohmann::json list_plotters();

struct CutOutcome {
  std::size_t bytes_sent = 0;
  int chunks = 0;
  std::string device;  // what was cut on, in words
};

// Cuts page `page` (0-based) of the layout file text `layout_json` on `device` ("mock" or
// "usb"), GPGL with `material`'s settings. Throws UsageError / InputError for a bad page or a
// job that does not fit, plotter::DeviceError for a machine that fails or is not there.
CutOutcome send_page_to_plotter(const std::string& layout_json, int page, const std::string& device,
                                const plotter::Material& material, const ProgressCallback& progress, const Stop& stop);

}  // namespace foldkit::serve
