// Inputs that once crashed or hung a fuzz target (tests/fuzz), kept so they never do again:
// each must load or give an InputError. The file extension picks the loader.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "foldkit/error.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"

namespace foldkit {
namespace {

TEST(FuzzRegressions, EveryKeptInputLoadsOrIsRefused) {
  const std::filesystem::path dir = std::filesystem::path(FOLDKIT_TEST_DATA) / "fuzz-regressions";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    // Other parsers' regression inputs (.net.json, .layout.json, .toml, .gpgl) are replayed by
    // tests/reliability.
    static const std::set<std::string> mesh_formats = {".obj", ".off", ".ply", ".stl", ".gltf", ".glb"};
    if (!e.is_regular_file() || !mesh_formats.count(e.path().extension().string())) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string format = e.path().extension().string().substr(1);
    try {
      const TriangleMesh m = load_mesh_from_memory(ss.str(), format, e.path().filename().string());
      repair_mesh(m);
    } catch (const InputError&) {
    }
    ++n;
  }
  EXPECT_GT(n, 0) << "no regression inputs in " << dir;
}

}  // namespace
}  // namespace foldkit
