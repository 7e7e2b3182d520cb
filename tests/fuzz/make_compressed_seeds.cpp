// Writes seed inputs for fuzz_draco and fuzz_meshopt (the layout of compressed_fuzz_input.hpp)
// made by the real encoders: icospheres with and without colours and texture coordinates, every
// meshopt index mode, index size and position filter, Draco at several speeds and quantizations.
// Also writes each seed's whole GLB to a third folder, as seeds for fuzz_gltf.
// Usage: make_compressed_seeds DRACO_DIR MESHOPT_DIR [GLTF_DIR]
#include <cstdio>
#include <fstream>
#include <string>

#include "compressed_fuzz_input.hpp"
#include "compressed_gltf.hpp"

namespace {

void write(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace foldkit;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DRACO_DIR MESHOPT_DIR [GLTF_DIR]\n", argv[0]);
    return 2;
  }
  const std::string draco_dir = argv[1], meshopt_dir = argv[2], gltf_dir = argc > 3 ? argv[3] : "";
  int n = 0;
  auto emit = [&](const std::string& dir, const std::string& name, const std::string& input, bool draco) {
    write(dir + "/" + name, input);
    if (!gltf_dir.empty()) {
      const auto* p = reinterpret_cast<const std::uint8_t*>(input.data());
      write(gltf_dir + "/" + name + ".glb",
            draco ? fuzz::draco_fuzz_glb(p, input.size()) : fuzz::meshopt_fuzz_glb(p, input.size()));
    }
    ++n;
  };
  for (int level = 0; level <= 2; ++level)
    for (int attrs = 0; attrs < 3; ++attrs) {
      const test::VertexMesh m = test::sphere_mesh(level, attrs >= 1, attrs >= 2);
      // Draco
      for (int speed : {0, 5, 10})
        for (int bits : {8, 14}) {
          const test::DracoEncoded d = test::draco_encode(m, bits, speed);
          if (d.bytes.empty()) continue;
          const std::string in =
              std::string(1, static_cast<char>(fuzz::draco_param_byte(d.position_id, d.color_id, d.uv_id))) + d.bytes;
          emit(draco_dir,
               "sphere" + std::to_string(level) + "-a" + std::to_string(attrs) + "-s" + std::to_string(speed) + "-q" +
                   std::to_string(bits),
               in, true);
        }
      if (attrs != 0) continue;
      // meshopt: positions with each filter and stride, indices in each mode and size
      for (int filter = 0; filter < 3; ++filter)
        for (int mode = 0; mode < 2; ++mode)
          for (int istride : {2, 4}) {
            const std::string fname = fuzz::kMeshoptFilters[filter];
            const test::MeshoptStream v = test::meshopt_positions(m, fname);
            const test::MeshoptStream i =
                test::meshopt_indices(m.indices, m.vertex_count(), mode ? "INDICES" : "TRIANGLES", istride);
            const int stride_sel = v.stride == 12 ? 0 : 1;
            const std::string in =
                fuzz::meshopt_fuzz_params(filter, mode == 1, istride, (filter + mode) % 2 == 1, stride_sel,
                                          static_cast<std::uint16_t>(v.count), static_cast<std::uint16_t>(i.count),
                                          static_cast<std::uint16_t>(v.bytes.size())) +
                v.bytes + i.bytes;
            emit(meshopt_dir,
                 "sphere" + std::to_string(level) + "-" + fname + "-" + (mode ? "INDICES" : "TRIANGLES") +
                     std::to_string(istride),
                 in, false);
          }
    }
  std::printf("%d seeds\n", n);
  return 0;
}
