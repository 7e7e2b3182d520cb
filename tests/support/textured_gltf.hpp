// Small textured models built by tests: PNG/JPEG images made in memory and a tetrahedron glTF
// (unindexed, so each face has its own texture coordinates) whose material has a base-colour
// texture given by URI (a file beside it, or a data URI).
#pragma once

#include <png.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit::test {

using Rgba8 = std::array<std::uint8_t, 4>;

inline std::string encode_png(int w, int h, const std::vector<std::uint8_t>& rgba) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = w;
  img.height = h;
  img.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  png_image_write_to_memory(&img, nullptr, &size, 0, rgba.data(), 0, nullptr);
  std::string out(size, '\0');
  png_image_write_to_memory(&img, out.data(), &size, 0, rgba.data(), 0, nullptr);
  out.resize(size);
  return out;
}

// A checker of 2x2 cells, `cell` pixels each: cell (cx, cy) has colours[cy * 2 + cx].
inline std::vector<std::uint8_t> checker_rgba(int cell, const std::array<Rgba8, 4>& colours) {
  const int n = 2 * cell;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(n) * n * 4);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      std::memcpy(&px[(static_cast<std::size_t>(y) * n + x) * 4], colours[(y / cell) * 2 + x / cell].data(), 4);
  return px;
}

inline const std::array<Rgba8, 4>& checker_colours() {
  static const std::array<Rgba8, 4> c = {Rgba8{230, 30, 30, 255}, Rgba8{30, 190, 30, 255}, Rgba8{30, 30, 230, 255},
                                         Rgba8{230, 220, 30, 255}};
  return c;
}

inline std::string b64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? t[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// Corners of the tetrahedron's faces (mm), counter-clockwise from outside unless `inside_out`.
inline std::vector<std::array<Vec3, 3>> tetra_faces(double s = 30, bool inside_out = false) {
  const Vec3 a{s, s, s}, b{s, -s, -s}, c{-s, s, -s}, d{-s, -s, s};
  std::vector<std::array<Vec3, 3>> f = {{a, b, c}, {a, d, b}, {a, c, d}, {b, d, c}};
  if (inside_out)
    for (auto& t : f) std::swap(t[1], t[2]);
  return f;
}

// Texture coordinates per face: face 0 spans three cells, the others sit inside one cell each.
inline std::vector<FaceUv> tetra_uvs() {
  return {FaceUv{Vec2{0.05, 0.05}, Vec2{0.95, 0.05}, Vec2{0.05, 0.95}},
          FaceUv{Vec2{0.6, 0.6}, Vec2{0.9, 0.6}, Vec2{0.75, 0.9}},
          FaceUv{Vec2{0.6, 0.1}, Vec2{0.9, 0.1}, Vec2{0.75, 0.4}},
          FaceUv{Vec2{0.1, 0.6}, Vec2{0.4, 0.6}, Vec2{0.25, 0.9}}};
}

// `image_uri`: "checker.png" (a file beside the .gltf) or a data URI. `node` is extra JSON for
// the node (e.g. "\"scale\":[-1,1,1]"), `factor` the material's baseColorFactor JSON.
inline std::string textured_tetra_gltf(const std::string& image_uri, const std::string& node = "",
                                       bool inside_out = false, const std::string& factor = "[1,1,1,1]") {
  std::vector<float> pos, uv;
  const auto faces = tetra_faces(30, inside_out);
  const auto uvs = tetra_uvs();
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      pos.insert(pos.end(), {float(faces[f][k].x), float(faces[f][k].y), float(faces[f][k].z)});
      uv.insert(uv.end(), {float(uvs[f][k].x), float(uvs[f][k].y)});
    }
  std::string pb(pos.size() * 4, '\0'), ub(uv.size() * 4, '\0');
  std::memcpy(pb.data(), pos.data(), pb.size());
  std::memcpy(ub.data(), uv.data(), ub.size());
  const std::string buf = pb + ub;
  const std::string n = std::to_string(pos.size() / 3);
  return std::string("{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],") +
         "\"nodes\":[{\"mesh\":0" + (node.empty() ? "" : "," + node) + "}]," +
         "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"TEXCOORD_0\":1},\"material\":0}]}]," +
         "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorFactor\":" + factor +
         ",\"baseColorTexture\":{\"index\":0}}}]," +
         "\"textures\":[{\"source\":0,\"sampler\":0}],\"samplers\":[{\"wrapS\":33071,\"wrapT\":33071}]," +
         "\"images\":[{\"uri\":\"" + image_uri + "\"}]," +
         "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":" + n + ",\"type\":\"VEC3\"}," +
         "{\"bufferView\":1,\"componentType\":5126,\"count\":" + n + ",\"type\":\"VEC2\"}]," +
         "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" + std::to_string(pb.size()) +
         "},{\"buffer\":0,\"byteOffset\":" + std::to_string(pb.size()) +
         ",\"byteLength\":" + std::to_string(ub.size()) + "}]," +
         "\"buffers\":[{\"byteLength\":" + std::to_string(buf.size()) +
         ",\"uri\":\"data:application/octet-stream;base64," + b64(buf) + "\"}]}";
}

}  // namespace foldkit::test
