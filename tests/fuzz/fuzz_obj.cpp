// libFuzzer target: the OBJ loader (pre-scan + OpenMesh reader) on arbitrary bytes.
#include "fuzz_mesh_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  foldkit::fuzz::load_and_check(std::string(reinterpret_cast<const char*>(data), size), "obj");
  return 0;
}
