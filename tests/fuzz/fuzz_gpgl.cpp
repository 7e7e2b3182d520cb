// libFuzzer target: the mock device's side of GPGL. The bytes go to the fake Silhouette as
// they would arrive on the wire (in two chunks, to cross chunk boundaries), which answers
// queries and decodes the job, and to decode_gpgl directly.
#include <cstdint>
#include <string>

#include "foldkit/error.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/fake_silhouette.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foldkit::plotter;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  FakeSilhouette device;
  device.receive(bytes.substr(0, size / 2));
  device.take_replies();
  device.receive(bytes.substr(size / 2));
  device.take_replies();
  try {
    device.decoded();
  } catch (const foldkit::InputError&) {
  }
  try {
    decode_gpgl(bytes);
  } catch (const foldkit::InputError&) {
  }
  return 0;
}
