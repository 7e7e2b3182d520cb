// libFuzzer target: KHR_draco_mesh_compression. The input's first byte picks the extension's
// attribute ids (POSITION, COLOR_0, TEXCOORD_0), the rest is the Draco buffer, put into a valid
// GLB (compressed_fuzz_input.hpp) and loaded like any model, then repaired and analysed.
#include "compressed_fuzz_input.hpp"
#include "fuzz_mesh_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  foldkit::fuzz::load_and_check(foldkit::fuzz::draco_fuzz_glb(data, size), "glb");
  return 0;
}
