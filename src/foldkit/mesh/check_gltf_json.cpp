#include "foldkit/mesh/check_gltf_json.hpp"

#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/io/json_nesting.hpp"

namespace foldkit {

namespace {

using json = nlohmann::json;

constexpr int kMaxNesting = 128;  // real glTF nests < 10 deep

// Bracket depth outside strings, so neither parser recurses into a pathological document.
void check_nesting(const std::string& s, const std::string& where) { check_json_nesting(s, where, kMaxNesting); }

class Checker {
 public:
  explicit Checker(const std::string& where) : where_(where) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what, const json& got) const {
    std::string shown = got.dump();
    if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
    throw InputError(where_, "JSON: " + path + " must be " + what + " (got " + shown + ")");
  }

  void object(const json& j, const std::string& p) const {
    if (!j.is_object()) fail(p, "an object", j);
    common(j, p);
  }
  void uint(const json& o, const char* key, const std::string& p) const {
    if (!o.contains(key)) return;
    const json& v = o[key];
    if (!(v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0)))
      fail(p + "." + key, "a non-negative integer", v);
  }
  void number(const json& o, const char* key, const std::string& p) const {
    if (o.contains(key) && !o[key].is_number()) fail(p + "." + key, "a number", o[key]);
  }
  void boolean(const json& o, const char* key, const std::string& p) const {
    if (o.contains(key) && !o[key].is_boolean()) fail(p + "." + key, "true or false", o[key]);
  }
  void string(const json& o, const char* key, const std::string& p) const {
    if (o.contains(key) && !o[key].is_string()) fail(p + "." + key, "a string", o[key]);
  }
  void numbers(const json& o, const char* key, const std::string& p, std::size_t n = 0) const {
    if (!o.contains(key)) return;
    const json& a = o[key];
    if (!a.is_array()) fail(p + "." + key, "an array of numbers", a);
    if (n && a.size() != n) fail(p + "." + key, "an array of " + std::to_string(n) + " numbers", a);
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!a[i].is_number()) fail(p + "." + key + "[" + std::to_string(i) + "]", "a number", a[i]);
  }
  void uints(const json& o, const char* key, const std::string& p) const {
    if (!o.contains(key)) return;
    const json& a = o[key];
    if (!a.is_array()) fail(p + "." + key, "an array of indices", a);
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!(a[i].is_number_unsigned() || (a[i].is_number_integer() && a[i].get<long long>() >= 0)))
        fail(p + "." + key + "[" + std::to_string(i) + "]", "a non-negative integer", a[i]);
  }
  // An array of objects, each checked by `each`.
  template <class F>
  void objects(const json& o, const char* key, const std::string& p, F each) const {
    if (!o.contains(key)) return;
    const json& a = o[key];
    if (!a.is_array()) fail(p + "." + key, "an array", a);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string ip = p + "." + key + "[" + std::to_string(i) + "]";
      object(a[i], ip);
      each(a[i], ip);
    }
  }
  void texture_info(const json& o, const char* key, const std::string& p) const {
    if (!o.contains(key)) return;
    const std::string tp = p + "." + key;
    object(o[key], tp);
    uint(o[key], "index", tp);
    uint(o[key], "texCoord", tp);
    number(o[key], "scale", tp);
    number(o[key], "strength", tp);
  }

 private:
  // Rules that hold for every glTF object.
  void common(const json& j, const std::string& p) const {
    string(j, "name", p);
    if (j.contains("extensions")) {
      const json& e = j["extensions"];
      if (!e.is_object()) fail(p + ".extensions", "an object", e);
      for (auto it = e.begin(); it != e.end(); ++it)
        if (!it.value().is_object()) fail(p + ".extensions." + it.key(), "an object", it.value());
    }
  }
  const std::string& where_;
};

const char* const kMeshoptExtensions[] = {"EXT_meshopt_compression", "KHR_meshopt_compression"};

std::uint64_t get_uint(const json& o, const char* key, std::uint64_t fallback = 0) {
  return o.contains(key) ? o[key].get<std::uint64_t>() : fallback;
}

// KHR_draco_mesh_compression of a primitive: {"bufferView": n, "attributes": {"POSITION": id, ...}}.
DracoPrimitive check_draco(const Checker& c, const json& e, const std::string& p, const std::string& where) {
  c.object(e, p);
  for (const char* k : {"bufferView", "attributes"})
    if (!e.contains(k)) throw InputError(where, "JSON: " + p + "." + k + " is missing");
  c.uint(e, "bufferView", p);
  c.object(e["attributes"], p + ".attributes");
  DracoPrimitive d;
  d.buffer_view = e["bufferView"].get<std::uint64_t>();
  for (auto it = e["attributes"].begin(); it != e["attributes"].end(); ++it) {
    if (!(it.value().is_number_unsigned() || (it.value().is_number_integer() && it.value().get<long long>() >= 0)))
      c.fail(p + ".attributes." + it.key(), "a non-negative integer", it.value());
    d.attributes[it.key()] = it.value().get<std::uint64_t>();
  }
  return d;
}

// EXT_meshopt_compression of a bufferView (the same shape for KHR_meshopt_compression).
MeshoptView check_meshopt(const Checker& c, const json& e, const std::string& p, const std::string& where,
                          const char* extension) {
  c.object(e, p);
  for (const char* k : {"buffer", "byteLength", "byteStride", "count", "mode"})
    if (!e.contains(k)) throw InputError(where, "JSON: " + p + "." + k + " is missing");
  for (const char* k : {"buffer", "byteOffset", "byteLength", "byteStride", "count"}) c.uint(e, k, p);
  c.string(e, "mode", p);
  c.string(e, "filter", p);
  MeshoptView v;
  v.extension = extension;
  v.buffer = get_uint(e, "buffer");
  v.byte_offset = get_uint(e, "byteOffset");
  v.byte_length = get_uint(e, "byteLength");
  v.byte_stride = get_uint(e, "byteStride");
  v.count = get_uint(e, "count");
  v.mode = e["mode"].get<std::string>();
  if (e.contains("filter")) v.filter = e["filter"].get<std::string>();
  if (v.mode != "ATTRIBUTES" && v.mode != "TRIANGLES" && v.mode != "INDICES")
    c.fail(p + ".mode", "\"ATTRIBUTES\", \"TRIANGLES\" or \"INDICES\"", e["mode"]);
  return v;
}

// The parsed document; nlohmann's "[json.exception.parse_error.101] " prefix is cut from the
// message because it means nothing to the user.
json parse_document(const std::string& text, const std::string& where) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    std::string msg = e.what();
    const auto colon = msg.find("] ");
    if (colon != std::string::npos) msg = msg.substr(colon + 2);
    throw InputError(where, "invalid JSON: " + msg);
  }
}

// $.asset says glTF 2.0, and the extension lists are arrays of strings.
void check_asset(const Checker& c, const json& doc, const std::string& where) {
  c.object(doc, "$");
  if (!doc.contains("asset")) throw InputError(where, "JSON: $.asset is missing (not a glTF 2.0 file)");
  c.object(doc["asset"], "$.asset");
  c.string(doc["asset"], "version", "$.asset");
  if (doc["asset"].contains("version") && doc["asset"]["version"].get<std::string>().rfind("2.", 0) != 0)
    throw InputError(
        where, "glTF version " + doc["asset"]["version"].get<std::string>() + " is not supported (only glTF 2.0)");
  for (const char* list : {"extensionsRequired", "extensionsUsed"})
    if (doc.contains(list)) {
      if (!doc[list].is_array()) c.fail(std::string("$.") + list, "an array of strings", doc[list]);
      for (const auto& e : doc[list])
        if (!e.is_string()) c.fail(std::string("$.") + list, "an array of strings", e);
    }
}

void check_scenes_and_nodes(const Checker& c, const json& doc) {
  c.uint(doc, "scene", "$");
  c.objects(doc, "scenes", "$", [&](const json& s, const std::string& p) { c.uints(s, "nodes", p); });
  c.objects(doc, "nodes", "$", [&](const json& n, const std::string& p) {
    c.uints(n, "children", p);
    c.uint(n, "mesh", p);
    c.uint(n, "camera", p);
    c.uint(n, "skin", p);
    c.numbers(n, "matrix", p, 16);
    c.numbers(n, "translation", p, 3);
    c.numbers(n, "rotation", p, 4);
    c.numbers(n, "scale", p, 3);
    c.numbers(n, "weights", p);
  });
}

// The meshes and their primitives; each Draco primitive goes into out.draco. Returns whether a
// Draco primitive names an indices accessor (without bufferView), which tinygltf refuses.
bool check_meshes(const Checker& c, const json& doc, const std::string& where, GltfCompression& out) {
  std::uint64_t mesh_index = 0;
  bool draco_indices = false;
  c.objects(doc, "meshes", "$", [&](const json& m, const std::string& p) {
    std::uint64_t prim_index = 0;
    if (!m.contains("primitives")) throw InputError(where, "JSON: " + p + ".primitives is missing");
    c.objects(m, "primitives", p, [&](const json& pr, const std::string& pp) {
      if (!pr.contains("attributes")) throw InputError(where, "JSON: " + pp + ".attributes is missing");
      c.object(pr["attributes"], pp + ".attributes");
      for (auto it = pr["attributes"].begin(); it != pr["attributes"].end(); ++it)
        if (!(it.value().is_number_unsigned() || (it.value().is_number_integer() && it.value().get<long long>() >= 0)))
          c.fail(pp + ".attributes." + it.key(), "a non-negative integer", it.value());
      c.uint(pr, "indices", pp);
      c.uint(pr, "material", pp);
      c.uint(pr, "mode", pp);
      if (pr.contains("extensions") && pr["extensions"].contains("KHR_draco_mesh_compression")) {
        out.draco[{mesh_index, prim_index}] = check_draco(c, pr["extensions"]["KHR_draco_mesh_compression"],
                                                          pp + ".extensions.KHR_draco_mesh_compression", where);
        draco_indices = draco_indices || pr.contains("indices");
      }
      ++prim_index;
    });
    ++mesh_index;
    c.numbers(m, "weights", p);
  });
  return draco_indices;
}

void check_accessors(const Checker& c, const json& doc, const std::string& where) {
  c.objects(doc, "accessors", "$", [&](const json& a, const std::string& p) {
    for (const char* k : {"bufferView", "byteOffset", "componentType", "count"}) c.uint(a, k, p);
    c.boolean(a, "normalized", p);
    c.string(a, "type", p);
    c.numbers(a, "max", p);
    c.numbers(a, "min", p);
    if (a.contains("sparse")) {
      const json& s = a["sparse"];
      const std::string sp = p + ".sparse";
      c.object(s, sp);
      c.uint(s, "count", sp);
      for (const char* part : {"indices", "values"}) {
        if (!s.contains(part)) throw InputError(where, "JSON: " + sp + "." + part + " is missing");
        c.object(s[part], sp + "." + part);
        for (const char* k : {"bufferView", "byteOffset", "componentType"}) c.uint(s[part], k, sp + "." + part);
      }
    }
  });
}

// The bufferViews; each meshopt-compressed one goes into out.meshopt_views (the first of the
// two extension names wins when a view carries both).
void check_buffer_views(const Checker& c, const json& doc, const std::string& where, GltfCompression& out) {
  std::uint64_t view_index = 0;
  c.objects(doc, "bufferViews", "$", [&](const json& v, const std::string& p) {
    for (const char* k : {"buffer", "byteOffset", "byteLength", "byteStride", "target"}) c.uint(v, k, p);
    if (v.contains("extensions"))
      for (const char* ext : kMeshoptExtensions)
        if (v["extensions"].contains(ext) && !out.meshopt_views.count(view_index))
          out.meshopt_views[view_index] = check_meshopt(c, v["extensions"][ext], p + ".extensions." + ext, where, ext);
    ++view_index;
  });
}

// The buffers; a meshopt fallback buffer without data goes into out.fallback_buffers.
void check_buffers(const Checker& c, const json& doc, bool glb, GltfCompression& out) {
  std::uint64_t buffer_index = 0;
  c.objects(doc, "buffers", "$", [&](const json& b, const std::string& p) {
    c.string(b, "uri", p);
    c.uint(b, "byteLength", p);
    bool fallback = false;
    if (b.contains("extensions"))
      for (const char* ext : kMeshoptExtensions)
        if (b["extensions"].contains(ext)) {
          const std::string ep = p + ".extensions." + ext;
          c.boolean(b["extensions"][ext], "fallback", ep);
          fallback = fallback || b["extensions"][ext].value("fallback", false);
        }
    // In a GLB, buffer 0 without a uri is the BIN chunk.
    if (fallback && !b.contains("uri") && !(glb && buffer_index == 0)) out.fallback_buffers.insert(buffer_index);
    ++buffer_index;
  });
}

// Materials, textures, images and samplers; cameras, skins and animations only need to be
// arrays of objects, since nothing of them is read.
void check_appearance(const Checker& c, const json& doc) {
  c.objects(doc, "materials", "$", [&](const json& m, const std::string& p) {
    if (m.contains("pbrMetallicRoughness")) {
      const std::string pp = p + ".pbrMetallicRoughness";
      const json& pbr = m["pbrMetallicRoughness"];
      c.object(pbr, pp);
      c.numbers(pbr, "baseColorFactor", pp, 4);
      c.number(pbr, "metallicFactor", pp);
      c.number(pbr, "roughnessFactor", pp);
      c.texture_info(pbr, "baseColorTexture", pp);
      c.texture_info(pbr, "metallicRoughnessTexture", pp);
    }
    c.texture_info(m, "normalTexture", p);
    c.texture_info(m, "occlusionTexture", p);
    c.texture_info(m, "emissiveTexture", p);
    c.numbers(m, "emissiveFactor", p, 3);
    c.string(m, "alphaMode", p);
    c.number(m, "alphaCutoff", p);
    c.boolean(m, "doubleSided", p);
  });
  c.objects(doc, "textures", "$", [&](const json& t, const std::string& p) {
    c.uint(t, "sampler", p);
    c.uint(t, "source", p);
  });
  c.objects(doc, "images", "$", [&](const json& i, const std::string& p) {
    c.string(i, "uri", p);
    c.string(i, "mimeType", p);
    c.uint(i, "bufferView", p);
  });
  c.objects(doc, "samplers", "$", [&](const json& s, const std::string& p) {
    for (const char* k : {"magFilter", "minFilter", "wrapS", "wrapT"}) c.uint(s, k, p);
  });
  for (const char* list : {"cameras", "skins", "animations"})
    c.objects(doc, list, "$", [](const json&, const std::string&) {});
}

// The document rewritten so that tinygltf accepts it: meshopt fallback buffers get one byte of
// data, and Draco primitives lose their indices accessor.
std::string patched_for_tinygltf(json& doc, const GltfCompression& out) {
  for (std::uint64_t b : out.fallback_buffers) {
    json& buf = doc["buffers"][static_cast<std::size_t>(b)];
    buf["byteLength"] = 1;
    buf["uri"] = "data:application/octet-stream;base64,AA==";
  }
  // tinygltf refuses an indices accessor without a bufferView, which is how a Draco
  // primitive's indices are declared; the triangles come from the Draco data anyway.
  for (const auto& [key, params] : out.draco)
    doc["meshes"][static_cast<std::size_t>(key.first)]["primitives"][static_cast<std::size_t>(key.second)].erase(
        "indices");
  return doc.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace

GltfCompression check_gltf_json(const std::string& text, const std::string& where, bool glb,
                                std::string* tinygltf_json) {
  GltfCompression out;
  check_nesting(text, where);
  json doc = parse_document(text, where);
  const Checker c(where);
  check_asset(c, doc, where);
  check_scenes_and_nodes(c, doc);
  const bool draco_indices = check_meshes(c, doc, where, out);
  check_accessors(c, doc, where);
  check_buffer_views(c, doc, where, out);
  check_buffers(c, doc, glb, out);
  check_appearance(c, doc);
  if (tinygltf_json) {
    tinygltf_json->clear();
    if (!out.fallback_buffers.empty() || draco_indices) *tinygltf_json = patched_for_tinygltf(doc, out);
  }
  return out;
}

}  // namespace foldkit
