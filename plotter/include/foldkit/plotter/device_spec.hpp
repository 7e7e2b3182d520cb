// Where a cut job goes, as `foldkit cut --device` names it: usb (the first plotter found),
// usb:MODEL, mock[:OPTIONS] (the in-process fake Silhouette), file:PATH (a job file, or a
// device node such as /dev/usb/lp0) or tty:PATH (a serial cutter).
#pragma once

#include <string>

#include "foldkit/plotter/mock_transport.hpp"

namespace foldkit::plotter {

struct DeviceSpec {
  enum Kind { Usb, Mock, JobFile, Node } kind = Usb;  // JobFile: a plain file; Node: /dev/...
  std::string usb_model = "auto";
  std::string path;
  bool tty = false;
  MockTransportOptions mock;
  std::string mock_record;  // mock: write the bytes it received here
  std::string text;         // as given, for messages
};

// Parses a device specification. mock[:key=value,...] takes vanish-after=BYTES, status=SEQ
// (status answers, e.g. 332: paused twice, then no media), no-media, busy=N, delay-ms=N and
// record=PATH. Throws UsageError for an unknown form, model or mock option, and for a tty:
// path that is no device.
DeviceSpec parse_device_spec(const std::string& spec);

}  // namespace foldkit::plotter
