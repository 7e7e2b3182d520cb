// libFuzzer target: the net file reader (JSON shape, index ranges, tree, flat congruence). A net
// that reads must also survive being written and read again: that is what every stage does.
#include <cstdlib>
#include <cstdint>
#include <string>

#include "foldkit/error.hpp"
#include "foldkit/net/net_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  foldkit::Net net;
  try {
    net = foldkit::net_from_json(text, "fuzz.net.json");
  } catch (const foldkit::InputError&) {
    return 0;
  }
  // Round trip: what we accepted we must be able to write and read back.
  try {
    foldkit::net_from_json(foldkit::net_to_json(net), "fuzz-roundtrip.net.json");
  } catch (const foldkit::InputError&) {
    std::abort();
  }
  return 0;
}
