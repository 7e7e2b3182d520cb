// The inputs of fuzz_draco and fuzz_meshopt: a few bytes of extension parameters and the
// compressed payload, wrapped here in a valid GLB envelope so that libFuzzer mutates what the
// decoders read rather than the JSON (fuzz_gltf covers that). make_compressed_seeds writes seeds
// in the same layout from the real encoders.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace foldkit::fuzz {

inline std::string glb_envelope(std::string json, std::string bin) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  auto u32 = [](std::uint32_t v) {
    std::string s(4, '\0');
    std::memcpy(s.data(), &v, 4);
    return s;
  };
  std::string out = "glTF" + u32(2) +
                    u32(static_cast<std::uint32_t>(20 + json.size() + (bin.empty() ? 0 : 8 + bin.size()))) +
                    u32(static_cast<std::uint32_t>(json.size())) + u32(0x4E4F534Au) + json;
  if (!bin.empty()) out += u32(static_cast<std::uint32_t>(bin.size())) + u32(0x004E4942u) + bin;
  return out;
}

// ---- Draco: byte 0 = the extension's attribute ids, the rest = the Draco buffer ---------
//   bits 0-1: POSITION id; bit 4: COLOR_0 present, bits 2-3 its id; bit 7: TEXCOORD_0 present
//   (with a material whose base-colour texture uses it), bits 5-6 its id.
constexpr std::size_t kDracoHeader = 1;

inline std::uint8_t draco_param_byte(int position_id, int color_id, int uv_id) {
  std::uint8_t b = static_cast<std::uint8_t>(position_id & 3);
  if (color_id >= 0) b = static_cast<std::uint8_t>(b | 0x10 | ((color_id & 3) << 2));
  if (uv_id >= 0) b = static_cast<std::uint8_t>(b | 0x80 | ((uv_id & 3) << 5));
  return b;
}

inline std::string draco_fuzz_glb(const std::uint8_t* data, std::size_t size) {
  const std::uint8_t p = size ? data[0] : 0;
  const std::string payload =
      size > kDracoHeader ? std::string(reinterpret_cast<const char*>(data) + kDracoHeader, size - kDracoHeader) : "";
  const bool color = p & 0x10, uv = p & 0x80;
  std::string attrs = "\"POSITION\":0", ids = "\"POSITION\":" + std::to_string(p & 3);
  if (color) attrs += ",\"COLOR_0\":1", ids += ",\"COLOR_0\":" + std::to_string((p >> 2) & 3);
  if (uv) attrs += ",\"TEXCOORD_0\":2", ids += ",\"TEXCOORD_0\":" + std::to_string((p >> 5) & 3);
  const std::string n = std::to_string(payload.size());
  std::string json =
      "{\"asset\":{\"version\":\"2.0\"},\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],"
      "\"extensionsRequired\":[\"KHR_draco_mesh_compression\"],\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
      "\"nodes\":[{\"mesh\":0,\"name\":\"fuzz\",\"scale\":[1,1,-1]}],"
      "\"meshes\":[{\"primitives\":[{\"attributes\":{" +
      attrs + "},\"indices\":3" + (uv ? ",\"material\":0" : "") +
      ",\"extensions\":{\"KHR_draco_mesh_compression\":{\"bufferView\":0,\"attributes\":{" + ids +
      "}}}}]}],"
      "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}],"
      "\"accessors\":[{\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"},"
      "{\"componentType\":5121,\"normalized\":true,\"count\":3,\"type\":\"VEC4\"},"
      "{\"componentType\":5126,\"count\":3,\"type\":\"VEC2\"},{\"componentType\":5125,\"count\":3,\"type\":\"SCALAR\"}]"
      ","
      "\"bufferViews\":[{\"buffer\":0,\"byteLength\":" +
      n + "}],\"buffers\":[{\"byteLength\":" + n + "}]}";
  return glb_envelope(std::move(json), payload);
}

// ---- meshopt: 7 bytes of parameters, then the vertex stream and the index stream ---------
//   byte 0: bits 0-1 position filter (NONE, EXPONENTIAL, OCTAHEDRAL, QUATERNION); bit 2 index
//           mode (TRIANGLES, INDICES); bit 3 index stride (4, 2); bit 4 extension (EXT, KHR);
//           bits 5-7 position stride (12, 8, 4, 16, 24, 256, 6, 260: the last two are invalid)
//   bytes 1-2: vertex count, 3-4: index count, 5-6: length of the vertex stream (little-endian)
constexpr std::size_t kMeshoptHeader = 7;
inline const char* const kMeshoptFilters[4] = {"NONE", "EXPONENTIAL", "OCTAHEDRAL", "QUATERNION"};
inline const int kMeshoptStrides[8] = {12, 8, 4, 16, 24, 256, 6, 260};

inline std::string meshopt_fuzz_params(int filter, bool indices_mode, int index_stride, bool khr, int stride_sel,
                                       std::uint16_t vertices, std::uint16_t indices, std::uint16_t vertex_bytes) {
  std::string h(kMeshoptHeader, '\0');
  h[0] = static_cast<char>((filter & 3) | (indices_mode ? 4 : 0) | (index_stride == 2 ? 8 : 0) | (khr ? 16 : 0) |
                           ((stride_sel & 7) << 5));
  std::memcpy(&h[1], &vertices, 2);
  std::memcpy(&h[3], &indices, 2);
  std::memcpy(&h[5], &vertex_bytes, 2);
  return h;
}

inline std::string meshopt_fuzz_glb(const std::uint8_t* data, std::size_t size) {
  std::uint8_t h[kMeshoptHeader] = {0, 0, 0, 0, 0, 0, 0};
  std::memcpy(h, data, size < kMeshoptHeader ? size : kMeshoptHeader);
  const std::string payload =
      size > kMeshoptHeader ? std::string(reinterpret_cast<const char*>(data) + kMeshoptHeader, size - kMeshoptHeader)
                            : "";
  const std::string filter = kMeshoptFilters[h[0] & 3];
  const std::string mode = (h[0] & 4) ? "INDICES" : "TRIANGLES";
  const int istride = (h[0] & 8) ? 2 : 4;
  const std::string ext = (h[0] & 16) ? "KHR_meshopt_compression" : "EXT_meshopt_compression";
  const int stride = kMeshoptStrides[(h[0] >> 5) & 7];
  const std::size_t nv = h[1] | (h[2] << 8), ni = h[3] | (h[4] << 8);
  const std::size_t vlen = std::min<std::size_t>(h[5] | (h[6] << 8), payload.size());
  const std::size_t ilen = payload.size() - vlen;
  const std::size_t vbytes = nv * static_cast<std::size_t>(stride), ibytes = ni * static_cast<std::size_t>(istride);
  const std::size_t ioffset = (vbytes + 3) / 4 * 4;
  // Positions: float VEC3 when the stride holds 12 bytes, else normalized i16 (8) or i8 (4).
  const std::string ptype = stride >= 12 ? "5126" : stride >= 8 ? "5122" : "5120";
  const std::string pnorm = stride >= 12 ? "" : ",\"normalized\":true";
  const std::string vstride = stride <= 252 && stride % 4 == 0 ? ",\"byteStride\":" + std::to_string(stride) : "";
  auto s = [](std::size_t v) { return std::to_string(v); };
  std::string json =
      "{\"asset\":{\"version\":\"2.0\"},\"extensionsUsed\":[\"" + ext + "\"],\"extensionsRequired\":[\"" + ext +
      "\"],"
      "\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0,\"name\":\"fuzz\"}],"
      "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1}]}],"
      "\"accessors\":[{\"bufferView\":0,\"componentType\":" +
      ptype + pnorm + ",\"count\":" + s(nv) +
      ",\"type\":\"VEC3\"},"
      "{\"bufferView\":1,\"componentType\":" +
      (istride == 2 ? "5123" : "5125") + ",\"count\":" + s(ni) +
      ",\"type\":\"SCALAR\"}],"
      "\"bufferViews\":[{\"buffer\":1,\"byteOffset\":0,\"byteLength\":" +
      s(vbytes) + vstride + ",\"extensions\":{\"" + ext +
      "\":{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" + s(vlen) +
      ",\"byteStride\":" + s(static_cast<std::size_t>(stride)) + ",\"count\":" + s(nv) +
      ",\"mode\":\"ATTRIBUTES\",\"filter\":\"" + filter +
      "\"}}},"
      "{\"buffer\":1,\"byteOffset\":" +
      s(ioffset) + ",\"byteLength\":" + s(ibytes) + ",\"extensions\":{\"" + ext +
      "\":{\"buffer\":0,\"byteOffset\":" + s(vlen) + ",\"byteLength\":" + s(ilen) +
      ",\"byteStride\":" + s(static_cast<std::size_t>(istride)) + ",\"count\":" + s(ni) + ",\"mode\":\"" + mode +
      "\"}}}],"
      "\"buffers\":[{\"byteLength\":" +
      s(payload.size()) + "},{\"byteLength\":" + s(std::max<std::size_t>(1, ioffset + ibytes)) + ",\"extensions\":{\"" +
      ext + "\":{\"fallback\":true}}}]}";
  return glb_envelope(std::move(json), payload);
}

}  // namespace foldkit::fuzz
