// libFuzzer target: the kit file reader (TOML through toml++, then key/type/range checks).
#include <cstdint>
#include <string>

#include "foldkit/error.hpp"
#include "foldkit/kit/read_kit_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    foldkit::parse_kit_spec(std::string(reinterpret_cast<const char*>(data), size), "/fuzz/kit.toml");
  } catch (const foldkit::InputError&) {
  }
  return 0;
}
