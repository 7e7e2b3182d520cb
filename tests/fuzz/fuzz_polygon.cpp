// libFuzzer target: the OFF, PLY and STL loaders. The first byte picks the format (so one
// corpus covers all three and mutations can cross between them); the rest is the file.
#include "fuzz_mesh_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* formats[3] = {"off", "ply", "stl"};
  foldkit::fuzz::load_and_check(std::string(reinterpret_cast<const char*>(data) + 1, size - 1), formats[data[0] % 3]);
  return 0;
}
