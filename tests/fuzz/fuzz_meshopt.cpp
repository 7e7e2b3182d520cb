// libFuzzer target: EXT_/KHR_meshopt_compression. The input's first 7 bytes are the parameters of
// two compressed bufferViews (filter, index mode, strides, counts, where the vertex stream
// ends), the rest their compressed bytes, put into a valid GLB with a fallback buffer
// (compressed_fuzz_input.hpp) and loaded like any model, then repaired and analysed.
#include "compressed_fuzz_input.hpp"
#include "fuzz_mesh_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  foldkit::fuzz::load_and_check(foldkit::fuzz::meshopt_fuzz_glb(data, size), "glb");
  return 0;
}
