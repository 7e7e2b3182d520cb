// Helpers shared by the mesh tests: paths to the shared models, temporary folders, and small
// glTF documents built in memory (base64 data URIs) for the cases no sample file covers.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit::test {

inline std::string model(const std::string& rel) { return std::string(FOLDKIT_SHARED_MODELS) + "/" + rel; }

inline std::filesystem::path temp_dir(const std::string& tag) {
  std::random_device rd;
  auto p = std::filesystem::temp_directory_path() / ("foldkit-mesh-" + tag + "-" + std::to_string(rd()));
  std::filesystem::create_directories(p);
  return p;
}

inline void write_text(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

inline std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

template <class T>
std::string raw_bytes(const std::vector<T>& v) {
  std::string s(v.size() * sizeof(T), '\0');
  std::memcpy(s.data(), v.data(), s.size());
  return s;
}

// A closed unit cube (8 vertices, 12 CCW triangles) as float positions and uint16 indices.
inline std::vector<float> cube_positions() {
  return {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
}
inline std::vector<std::uint16_t> cube_indices() {
  return {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
}

// A glTF with one buffer (data URI) holding positions then indices, one mesh, one node whose
// JSON body is `node_extra` (e.g. "\"scale\":[-1,1,1]"), primitive mode `mode`.
inline std::string cube_gltf(const std::string& node_extra = "", int mode = 4,
                             const std::vector<std::uint16_t>& indices = cube_indices()) {
  const std::string pos = raw_bytes(cube_positions());
  std::string idx = raw_bytes(indices);
  while (idx.size() % 4) idx += '\0';
  const std::string buf = pos + idx;
  std::string node = "{\"mesh\":0" + (node_extra.empty() ? "" : "," + node_extra) + "}";
  return std::string("{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],") + "\"nodes\":[" +
         node + "]," + "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"mode\":" +
         std::to_string(mode) + "}]}]," +
         "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":8,\"type\":\"VEC3\"}," +
         "{\"bufferView\":1,\"componentType\":5123,\"count\":" + std::to_string(indices.size()) +
         ",\"type\":\"SCALAR\"}]," +
         "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" + std::to_string(pos.size()) +
         "},{\"buffer\":0,\"byteOffset\":" + std::to_string(pos.size()) +
         ",\"byteLength\":" + std::to_string(indices.size() * 2) + "}]," +
         "\"buffers\":[{\"byteLength\":" + std::to_string(buf.size()) +
         ",\"uri\":\"data:application/octet-stream;base64," + base64(buf) + "\"}]}";
}

inline double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const Face& f : m.faces) v += dot(m.vertices[f[0]], cross(m.vertices[f[1]], m.vertices[f[2]]));
  return v / 6;
}

}  // namespace foldkit::test
