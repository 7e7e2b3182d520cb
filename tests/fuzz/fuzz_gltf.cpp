// libFuzzer target: glTF JSON and GLB containers from memory (external URIs are refused, so
// only embedded data URIs and GLB binary chunks are reachable).
#include "fuzz_mesh_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  foldkit::fuzz::load_and_check(bytes, bytes.compare(0, 4, "glTF") == 0 ? "glb" : "gltf");
  return 0;
}
