// Compressed glTF models built in memory with the encoders of the libraries foldkit decodes with:
// draco::Encoder (KHR_draco_mesh_compression) and meshopt_encodeVertexBuffer/IndexBuffer/
// IndexSequence with the filters (EXT_/KHR_meshopt_compression), beside the same model
// uncompressed. Shared by the mesh tests (tests/mesh/compressed_gltf_test.cpp) and by the fuzz
// seed generator (tests/fuzz/make_compressed_seeds.cpp), so no binary fixture is needed.
#pragma once

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foldkit/mesh/shape_generators.hpp"

namespace foldkit::test {

// An indexed triangle mesh as a glTF file stores it: per-vertex attributes, uint32 indices.
struct VertexMesh {
  std::vector<float> positions;        // 3 per vertex
  std::vector<std::uint8_t> colors;    // empty or 4 per vertex (COLOR_0, normalized u8)
  std::vector<float> uvs;              // empty or 2 per vertex (TEXCOORD_0)
  std::vector<std::uint32_t> indices;  // 3 per triangle, counter-clockwise from outside
  std::size_t vertex_count() const { return positions.size() / 3; }
};

// A unit icosphere (radius 1, i.e. 1 m in a glTF file), 20 * 4^levels faces, with colours and
// texture coordinates made from the positions.
inline VertexMesh sphere_mesh(int levels, bool colors = true, bool uvs = true) {
  const TriangleMesh s = make_icosphere(levels, 1.0);
  VertexMesh m;
  for (const Vec3& p : s.vertices) {
    m.positions.insert(m.positions.end(), {float(p.x), float(p.y), float(p.z)});
    if (colors)
      m.colors.insert(m.colors.end(), {std::uint8_t(127.5 + 127 * p.x), std::uint8_t(127.5 + 127 * p.y),
                                       std::uint8_t(127.5 + 127 * p.z), 255});
    if (uvs) m.uvs.insert(m.uvs.end(), {float(0.5 + 0.45 * p.x), float(0.5 + 0.45 * p.y)});
  }
  for (const Face& f : s.faces)
    for (int v : f) m.indices.push_back(static_cast<std::uint32_t>(v));
  return m;
}

template <class T>
std::string bytes_of(const std::vector<T>& v) {
  std::string s(v.size() * sizeof(T), '\0');
  if (!v.empty()) std::memcpy(s.data(), v.data(), s.size());
  return s;
}

inline void put_u32(std::string& out, std::uint32_t v) {
  char c[4];
  std::memcpy(c, &v, 4);
  out.append(c, 4);
}

// A GLB container: the JSON chunk (padded with spaces) and, unless empty, the BIN chunk.
inline std::string make_glb(std::string json, std::string bin) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out = "glTF";
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(20 + json.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put_u32(out, static_cast<std::uint32_t>(json.size()));
  put_u32(out, 0x4E4F534Au);
  out += json;
  if (!bin.empty()) {
    put_u32(out, static_cast<std::uint32_t>(bin.size()));
    put_u32(out, 0x004E4942u);
    out += bin;
  }
  return out;
}

inline std::string base64_encode(const std::string& bytes) {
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

// Builds one glTF document: a BIN buffer (buffer 0), views, accessors, one mesh with one
// primitive under one node.
class GltfBuilder {
 public:
  using json = nlohmann::json;
  json doc;
  std::string bin;

  GltfBuilder() {
    doc["asset"] = {{"version", "2.0"}, {"generator", "foldkit tests"}};
    doc["bufferViews"] = json::array();
    doc["accessors"] = json::array();
    doc["buffers"] = json::array({json{{"byteLength", 0}}});
  }

  // Appends bytes to the BIN buffer (4-byte aligned); returns their offset.
  std::size_t append(const std::string& bytes) {
    while (bin.size() % 4) bin += '\0';
    const std::size_t at = bin.size();
    bin += bytes;
    return at;
  }
  int add_view(json view) {
    doc["bufferViews"].push_back(std::move(view));
    return static_cast<int>(doc["bufferViews"].size()) - 1;
  }
  int add_plain_view(const std::string& bytes, int stride = 0) {
    const std::size_t at = append(bytes);
    json v = {{"buffer", 0}, {"byteOffset", at}, {"byteLength", bytes.size()}};
    if (stride) v["byteStride"] = stride;
    return add_view(std::move(v));
  }
  int add_accessor(int view, int component_type, std::size_t count, const char* type, bool normalized = false) {
    json a = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (view >= 0) a["bufferView"] = view;
    if (normalized) a["normalized"] = true;
    doc["accessors"].push_back(std::move(a));
    return static_cast<int>(doc["accessors"].size()) - 1;
  }
  // A 2x2 checker PNG (given as bytes) as the material's base-colour texture.
  void add_texture_material(const std::string& png) {
    const int view = add_plain_view(png);
    doc["images"] = json::array({json{{"bufferView", view}, {"mimeType", "image/png"}}});
    doc["textures"] = json::array({json{{"source", 0}}});
    doc["materials"] = json::array({json{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  }
  void add_color_material(float r, float g, float b) {
    doc["materials"] = json::array({json{{"pbrMetallicRoughness", {{"baseColorFactor", {r, g, b, 1.0}}}}}});
  }
  void set_primitive(json primitive, const json& node = json::object()) {
    if (doc.contains("materials")) primitive["material"] = 0;
    doc["meshes"] = json::array({json{{"name", "ball mesh"}, {"primitives", json::array({std::move(primitive)})}}});
    json n = node;
    n["mesh"] = 0;
    doc["nodes"] = json::array({n});
    doc["scenes"] = json::array({json{{"nodes", {0}}}});
    doc["scene"] = 0;
  }
  void require(const char* extension) {
    for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
      if (!doc.contains(list)) doc[list] = json::array();
      doc[list].push_back(extension);
    }
  }
  std::string glb() {
    while (bin.size() % 4) bin += '\0';
    doc["buffers"][0]["byteLength"] = bin.size();
    return make_glb(doc.dump(), bin);
  }
  // The same document as .gltf text, the BIN buffer as a base64 data URI.
  std::string gltf_text() {
    doc["buffers"][0]["byteLength"] = bin.size();
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64_encode(bin);
    return doc.dump();
  }
};

// The texture image used by textured models (set by the caller: tests make PNGs with libpng).
struct ModelExtras {
  std::string png;                           // non-empty: a base-colour texture from TEXCOORD_0
  nlohmann::json node = {{"name", "ball"}};  // the node's JSON (name, transform)
};

// The uncompressed reference model.
inline std::string plain_glb(const VertexMesh& m, const ModelExtras& x = {}) {
  GltfBuilder b;
  const std::size_t nv = m.vertex_count();
  nlohmann::json attrs;
  attrs["POSITION"] = b.add_accessor(b.add_plain_view(bytes_of(m.positions)), 5126, nv, "VEC3");
  if (!m.colors.empty())
    attrs["COLOR_0"] = b.add_accessor(b.add_plain_view(bytes_of(m.colors)), 5121, nv, "VEC4", true);
  if (!m.uvs.empty()) attrs["TEXCOORD_0"] = b.add_accessor(b.add_plain_view(bytes_of(m.uvs)), 5126, nv, "VEC2");
  const int idx = b.add_accessor(b.add_plain_view(bytes_of(m.indices)), 5125, m.indices.size(), "SCALAR");
  if (!x.png.empty()) b.add_texture_material(x.png);
  b.set_primitive({{"attributes", attrs}, {"indices", idx}}, x.node);
  return b.glb();
}

// ---- Draco ----------------------------------------------------------------------------

struct DracoEncoded {
  std::string bytes;
  int position_id = -1, color_id = -1, uv_id = -1;  // Draco unique ids of the attributes
};

// Encodes the mesh with draco::Encoder (positions quantized to `position_bits`, edgebreaker).
inline DracoEncoded draco_encode(const VertexMesh& m, int position_bits = 16, int speed = 5) {
  draco::TriangleSoupMeshBuilder builder;
  const int nf = static_cast<int>(m.indices.size() / 3);
  builder.Start(nf);
  const int pos = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int col =
      m.colors.empty() ? -1 : builder.AddAttribute(draco::GeometryAttribute::COLOR, 4, draco::DT_UINT8, true);
  const int uv = m.uvs.empty() ? -1 : builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
  for (int f = 0; f < nf; ++f) {
    const std::uint32_t* t = &m.indices[3 * f];
    const draco::FaceIndex fi(f);
    builder.SetAttributeValuesForFace(pos, fi, &m.positions[3 * t[0]], &m.positions[3 * t[1]], &m.positions[3 * t[2]]);
    if (col >= 0)
      builder.SetAttributeValuesForFace(col, fi, &m.colors[4 * t[0]], &m.colors[4 * t[1]], &m.colors[4 * t[2]]);
    if (uv >= 0) builder.SetAttributeValuesForFace(uv, fi, &m.uvs[2 * t[0]], &m.uvs[2 * t[1]], &m.uvs[2 * t[2]]);
  }
  std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
  draco::Encoder encoder;
  encoder.SetSpeedOptions(speed, speed);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, position_bits);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 14);
  draco::EncoderBuffer buffer;
  DracoEncoded out;
  if (!mesh || !encoder.EncodeMeshToBuffer(*mesh, &buffer).ok()) return out;
  out.bytes.assign(buffer.data(), buffer.size());
  out.position_id = static_cast<int>(mesh->attribute(pos)->unique_id());
  if (col >= 0) out.color_id = static_cast<int>(mesh->attribute(col)->unique_id());
  if (uv >= 0) out.uv_id = static_cast<int>(mesh->attribute(uv)->unique_id());
  return out;
}

// A GLB whose one primitive is KHR_draco_mesh_compression data `draco` (any bytes: tests and the
// fuzzer pass broken ones) with the given attribute ids (-1: attribute absent). The accessors
// have no bufferView (no uncompressed fallback); their counts are the mesh's.
inline std::string draco_glb(const VertexMesh& m, const std::string& draco, int position_id, int color_id, int uv_id,
                             const ModelExtras& x = {}) {
  GltfBuilder b;
  const std::size_t nv = m.vertex_count();
  const int view = b.add_plain_view(draco);
  nlohmann::json attrs, ids;
  attrs["POSITION"] = b.add_accessor(-1, 5126, nv, "VEC3");
  ids["POSITION"] = position_id;
  if (color_id >= 0) {
    attrs["COLOR_0"] = b.add_accessor(-1, 5121, nv, "VEC4", true);
    ids["COLOR_0"] = color_id;
  }
  if (uv_id >= 0) {
    attrs["TEXCOORD_0"] = b.add_accessor(-1, 5126, nv, "VEC2");
    ids["TEXCOORD_0"] = uv_id;
  }
  const int idx = b.add_accessor(-1, 5125, m.indices.size(), "SCALAR");
  if (!x.png.empty()) b.add_texture_material(x.png);
  b.require("KHR_draco_mesh_compression");
  b.set_primitive({{"attributes", attrs},
                   {"indices", idx},
                   {"extensions", {{"KHR_draco_mesh_compression", {{"bufferView", view}, {"attributes", ids}}}}}},
                  x.node);
  return b.glb();
}

// ---- meshopt ----------------------------------------------------------------------------

struct MeshoptOptions {
  std::string index_mode = "TRIANGLES";  // or "INDICES" (meshopt_encodeIndexSequence)
  int index_stride = 4;                  // 2 or 4 bytes per index
  std::string position_filter = "NONE";  // "NONE", "EXPONENTIAL" (floats) or "OCTAHEDRAL" (unit vectors, i16)
  std::string extension = "EXT_meshopt_compression";  // or "KHR_meshopt_compression"
  bool required = true;                               // in extensionsRequired too
};

// One compressed stream as the extension describes it.
struct MeshoptStream {
  std::string bytes;  // compressed
  std::size_t count = 0, stride = 0;
  std::string mode, filter = "NONE";
};

inline MeshoptStream meshopt_vertices(const void* data, std::size_t count, std::size_t stride,
                                      const std::string& filter = "NONE") {
  MeshoptStream s;
  s.count = count, s.stride = stride, s.mode = "ATTRIBUTES", s.filter = filter;
  std::vector<unsigned char> out(meshopt_encodeVertexBufferBound(count, stride));
  out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), data, count, stride));
  s.bytes.assign(out.begin(), out.end());
  return s;
}

inline MeshoptStream meshopt_indices(const std::vector<std::uint32_t>& idx, std::size_t vertex_count,
                                     const std::string& mode, int stride) {
  MeshoptStream s;
  s.count = idx.size(), s.stride = static_cast<std::size_t>(stride), s.mode = mode;
  std::vector<unsigned char> out;
  if (mode == "TRIANGLES") {
    out.resize(meshopt_encodeIndexBufferBound(idx.size(), vertex_count));
    out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), idx.data(), idx.size()));
  } else {
    out.resize(meshopt_encodeIndexSequenceBound(idx.size(), vertex_count));
    out.resize(meshopt_encodeIndexSequence(out.data(), out.size(), idx.data(), idx.size()));
  }
  s.bytes.assign(out.begin(), out.end());
  return s;
}

// Positions as one vertex stream: float VEC3 (stride 12; EXPONENTIAL: 24-bit mantissas), or
// for OCTAHEDRAL unit vectors as normalized i16 VEC3 in a stride of 8 (KHR_mesh_quantization).
inline MeshoptStream meshopt_positions(const VertexMesh& m, const std::string& filter) {
  const std::size_t nv = m.vertex_count();
  if (filter == "EXPONENTIAL") {
    std::vector<std::uint32_t> enc(nv * 3);
    meshopt_encodeFilterExp(enc.data(), nv, 12, 24, m.positions.data());
    return meshopt_vertices(enc.data(), nv, 12, filter);
  }
  if (filter == "OCTAHEDRAL") {
    std::vector<float> v4(nv * 4, 0.0f);
    for (std::size_t i = 0; i < nv; ++i)
      for (int k = 0; k < 3; ++k) v4[4 * i + k] = m.positions[3 * i + k];
    std::vector<std::int16_t> enc(nv * 4);
    meshopt_encodeFilterOct(enc.data(), nv, 8, 16, v4.data());
    return meshopt_vertices(enc.data(), nv, 8, filter);
  }
  return meshopt_vertices(m.positions.data(), nv, 12);
}

// Adds a compressed bufferView: its data in the BIN buffer (0), its uncompressed place in the
// fallback buffer (1) at `fallback_at`; returns the view index.
inline int add_meshopt_view(GltfBuilder& b, const MeshoptStream& s, const std::string& extension,
                            std::size_t& fallback_at, bool vertex_stride) {
  const std::size_t at = b.append(s.bytes);
  nlohmann::json e = {{"buffer", 0},      {"byteOffset", at}, {"byteLength", s.bytes.size()}, {"byteStride", s.stride},
                      {"count", s.count}, {"mode", s.mode}};
  if (s.filter != "NONE") e["filter"] = s.filter;
  nlohmann::json v = {
      {"buffer", 1}, {"byteOffset", fallback_at}, {"byteLength", s.count * s.stride}, {"extensions", {{extension, e}}}};
  if (vertex_stride) v["byteStride"] = s.stride;
  fallback_at += (s.count * s.stride + 3) / 4 * 4;
  return b.add_view(std::move(v));
}

// The model with every bufferView meshopt-compressed into the BIN buffer and a fallback buffer
// without data (`"fallback": true`, no uri), as gltfpack -cc writes it.
inline GltfBuilder meshopt_document(const VertexMesh& m, const MeshoptOptions& o = {}, const ModelExtras& x = {}) {
  GltfBuilder b;
  const std::size_t nv = m.vertex_count();
  std::size_t fb = 0;
  nlohmann::json attrs;
  const MeshoptStream pos = meshopt_positions(m, o.position_filter);
  const int pview = add_meshopt_view(b, pos, o.extension, fb, true);
  attrs["POSITION"] = o.position_filter == "OCTAHEDRAL" ? b.add_accessor(pview, 5122, nv, "VEC3", true)
                                                        : b.add_accessor(pview, 5126, nv, "VEC3");
  if (!m.colors.empty())
    attrs["COLOR_0"] = b.add_accessor(
        add_meshopt_view(b, meshopt_vertices(m.colors.data(), nv, 4), o.extension, fb, true), 5121, nv, "VEC4", true);
  if (!m.uvs.empty())
    attrs["TEXCOORD_0"] = b.add_accessor(
        add_meshopt_view(b, meshopt_vertices(m.uvs.data(), nv, 8), o.extension, fb, true), 5126, nv, "VEC2");
  const MeshoptStream is = meshopt_indices(m.indices, nv, o.index_mode, o.index_stride);
  const int idx = b.add_accessor(add_meshopt_view(b, is, o.extension, fb, false), o.index_stride == 2 ? 5123 : 5125,
                                 m.indices.size(), "SCALAR");
  if (!x.png.empty()) b.add_texture_material(x.png);
  b.doc["buffers"].push_back(
      {{"byteLength", std::max<std::size_t>(fb, 1)}, {"extensions", {{o.extension, {{"fallback", true}}}}}});
  if (o.required) {
    b.require(o.extension.c_str());
  } else {
    b.doc["extensionsUsed"] = nlohmann::json::array({o.extension});
  }
  b.set_primitive({{"attributes", attrs}, {"indices", idx}}, x.node);
  return b;
}

inline std::string meshopt_glb(const VertexMesh& m, const MeshoptOptions& o = {}, const ModelExtras& x = {}) {
  return meshopt_document(m, o, x).glb();
}

}  // namespace foldkit::test
