// A strict look at a glTF document's JSON before tinygltf sees it: tinygltf quietly accepts
// wrong types (a name that is a number, an index of -1, an object where an array belongs) and
// crashes on absurd nesting; foldkit refuses such files with a message naming the JSON path.
// The same pass collects the parameters of the compression extensions (KHR_draco_mesh_compression,
// EXT_/KHR_meshopt_compression), which tinygltf keeps only as loosely typed values.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>

namespace foldkit {

// EXT_meshopt_compression (or KHR_meshopt_compression) of one bufferView: where the compressed
// bytes are and what they decode to (byteLength = count * byteStride bytes of the bufferView).
struct MeshoptView {
  std::string extension;  // "EXT_meshopt_compression" or "KHR_meshopt_compression"
  std::uint64_t buffer = 0, byte_offset = 0, byte_length = 0, byte_stride = 0, count = 0;
  std::string mode;             // "ATTRIBUTES", "TRIANGLES" or "INDICES"
  std::string filter = "NONE";  // "NONE", "OCTAHEDRAL", "QUATERNION", "EXPONENTIAL" (KHR: "COLOR")
};

// KHR_draco_mesh_compression of one primitive.
struct DracoPrimitive {
  std::uint64_t buffer_view = 0;
  std::map<std::string, std::uint64_t> attributes;  // glTF attribute name -> Draco unique id
};

struct GltfCompression {
  std::map<std::uint64_t, MeshoptView> meshopt_views;                       // by bufferView index
  std::map<std::pair<std::uint64_t, std::uint64_t>, DracoPrimitive> draco;  // by (mesh, primitive)
  // Buffers marked `"fallback": true` by a meshopt extension that have no uri: they hold no data
  // (only compressed bufferViews may point at them).
  std::set<std::uint64_t> fallback_buffers;
};

// `json_text` is the .gltf text or the GLB JSON chunk (`glb`: buffer 0 without a uri is the BIN
// chunk, never a fallback). Throws InputError naming `where` and the JSON path of the first
// problem. When tinygltf would refuse the document as it is, `*tinygltf_json` (if given) is set
// to a copy it accepts, otherwise left empty: meshopt fallback buffers without data become
// one-byte data URIs (tinygltf refuses or misreads a buffer without a uri), and Draco
// primitives lose their `indices` (an accessor without a bufferView, which tinygltf refuses;
// the triangles come from the Draco data).
GltfCompression check_gltf_json(const std::string& json_text, const std::string& where, bool glb = false,
                                std::string* tinygltf_json = nullptr);

}  // namespace foldkit
