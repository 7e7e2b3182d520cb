#include "foldkit/net/net_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/io/json_nesting.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/texture.hpp"
#include "foldkit/net/build_net.hpp"

namespace foldkit {

using nlohmann::json;

namespace {

constexpr const char* kFormat = "foldkit-net";
constexpr int kVersion = 1;

json verdict_to_json(const PathVerdict& v) {
  json j{{"status", to_string(v.status)},
         {"colliding_pairs", v.colliding_pairs},
         {"seconds", v.seconds},
         {"intervals", v.intervals}};
  if (v.status == PathVerdict::Status::Collides)
    j["first_collision"] = {{"faces", {v.face_a, v.face_b}}, {"time", v.time}};
  if (!v.note.empty()) j["note"] = v.note;
  return j;
}

// Field access that turns nlohmann's type errors into InputError naming the field.
struct Reader {
  const std::string& where;
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where, what); }
  const json& field(const json& obj, const char* name) const {
    if (!obj.is_object()) fail("expected a JSON object");
    auto it = obj.find(name);
    if (it == obj.end()) fail(std::string("missing field \"") + name + "\"");
    return *it;
  }
  double number(const json& j, const std::string& what) const {
    if (!j.is_number()) fail(what + " must be a number");
    const double d = j.get<double>();
    if (!std::isfinite(d)) fail(what + " is not finite");
    return d;
  }
  long long integer(const json& j, const std::string& what) const {
    if (!j.is_number_integer()) fail(what + " must be an integer");
    return j.get<long long>();
  }
  const json& array(const json& j, const std::string& what, size_t size = 0) const {
    if (!j.is_array()) fail(what + " must be an array");
    if (size && j.size() != size) fail(what + " must have " + std::to_string(size) + " entries");
    return j;
  }
};

const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64_encode(const std::string& in) {
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, in.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(in[i + k]) : 0);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kBase64[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// Strict: the alphabet above, padding only at the end; false otherwise.
bool base64_decode(const std::string& in, std::string& out) {
  if (in.size() % 4 != 0) return false;
  out.clear();
  out.reserve(in.size() / 4 * 3);
  for (std::size_t i = 0; i < in.size(); i += 4) {
    std::uint32_t v = 0;
    int pad = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const char c = in[i + k];
      int d;
      if (c == '=' && i + 4 == in.size() && k >= 2) {
        d = 0;
        ++pad;
      } else {
        if (pad) return false;
        const char* at = std::strchr(kBase64, c);
        if (c == 0 || !at) return false;
        d = static_cast<int>(at - kBase64);
      }
      v = (v << 6) | static_cast<std::uint32_t>(d);
    }
    for (int k = 0; k < 3 - pad; ++k) out += static_cast<char>((v >> (16 - 8 * k)) & 0xff);
  }
  return true;
}

const char* wrap_name(Texture::Wrap w) {
  return w == Texture::Wrap::ClampToEdge ? "clamp" : w == Texture::Wrap::MirroredRepeat ? "mirror" : "repeat";
}

// The optional texture fields; a texture that does not decode is dropped with a warning (its
// faces keep their face_colors), as when loading the model.
void read_textures(const json& j, const Reader& r, TriangleMesh& mesh) {
  const int nf = mesh.num_faces();
  if (!j.contains("textures") && !j.contains("face_texture") && !j.contains("uv")) return;
  const json& texs = r.array(r.field(j, "textures"), "\"textures\"");
  const json& ft = r.array(r.field(j, "face_texture"), "\"face_texture\"");
  const json& uv = r.array(r.field(j, "uv"), "\"uv\"");
  if (static_cast<int>(ft.size()) != nf || static_cast<int>(uv.size()) != nf)
    r.fail("\"face_texture\" and \"uv\" must have one entry per face");
  if (texs.size() > 1000) r.fail("more than 1000 textures");
  std::vector<int> remap(texs.size(), -1);
  double pixels = 0;
  const LoadOptions limits;
  for (std::size_t i = 0; i < texs.size(); ++i) {
    const std::string what = "textures[" + std::to_string(i) + "]";
    const json& t = texs[i];
    const json& data = r.field(t, "data");
    if (!data.is_string()) r.fail(what + ".data must be a base64 string");
    Color factor;
    if (t.contains("factor")) {
      const json& f = r.array(t["factor"], what + ".factor", 4);
      factor = Color{float(r.number(f[0], what)), float(r.number(f[1], what)), float(r.number(f[2], what)),
                     float(r.number(f[3], what))};
    }
    Texture::Wrap wrap = Texture::Wrap::Repeat;
    if (t.contains("wrap") && t["wrap"] == "clamp") wrap = Texture::Wrap::ClampToEdge;
    if (t.contains("wrap") && t["wrap"] == "mirror") wrap = Texture::Wrap::MirroredRepeat;
    std::string bytes;
    if (!base64_decode(data.get<std::string>(), bytes)) {
      mesh.warnings.push_back(r.where + ": " + what +
                              " is not valid base64; its faces are drawn in their average colour");
      continue;
    }
    try {
      DecodedImage img = decode_image(bytes, r.where + " " + what, limits.texture_limits);
      if (pixels + double(img.width) * img.height > limits.max_texture_pixels_total) {
        mesh.warnings.push_back(r.where + ": " + what +
                                " exceeds the total texture pixel limit; its faces are drawn in their average colour");
        continue;
      }
      pixels += double(img.width) * img.height;
      remap[i] = static_cast<int>(mesh.textures.size());
      mesh.textures.push_back(make_texture(std::move(img), factor, wrap, std::move(bytes)));
    } catch (const InputError& e) {
      mesh.warnings.push_back(std::string(e.what()) + "; its faces are drawn in their average colour");
    }
  }
  mesh.face_texture.assign(nf, -1);
  mesh.face_uvs.assign(nf, FaceUv{});
  for (int f = 0; f < nf; ++f) {
    const std::string what = "face_texture[" + std::to_string(f) + "]";
    const long long t = r.integer(ft[f], what);
    if (t < -1 || t >= static_cast<long long>(texs.size())) r.fail(what + " out of range");
    if (t < 0) continue;
    const json& c = r.array(uv[f], "uv[" + std::to_string(f) + "]", 3);
    for (int k = 0; k < 3; ++k) {
      const json& p = r.array(c[k], "uv[" + std::to_string(f) + "]", 2);
      mesh.face_uvs[f][k] = Vec2{r.number(p[0], "uv"), r.number(p[1], "uv")};
    }
    mesh.face_texture[f] = remap[t];
  }
  if (mesh.textures.empty()) {
    mesh.face_texture.clear();
    mesh.face_uvs.clear();
  }
}

}  // namespace

std::string net_to_json(const Net& net) {
  json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["name"] = net.mesh.name;
  j["source"] = net.source;
  j["generator"] = net.generator;
  j["units"] = "mm";
  if (net.seed) j["seed"] = *net.seed;
  json verts = json::array();
  for (const Vec3& v : net.mesh.vertices) verts.push_back({v.x, v.y, v.z});
  j["vertices"] = std::move(verts);
  json faces = json::array();
  for (const Face& f : net.mesh.faces) faces.push_back({f[0], f[1], f[2]});
  j["faces"] = std::move(faces);
  j["parent"] = net.parent;
  json flat = json::array();
  for (const FlatTriangle& t : net.flat) flat.push_back({{t[0].x, t[0].y}, {t[1].x, t[1].y}, {t[2].x, t[2].y}});
  j["flat"] = std::move(flat);
  j["fold_angle"] = net.fold_angle;
  // Convenience lists for other tools (derived; ignored on reading).
  json creases = json::array();
  for (int f = 0; f < net.num_faces(); ++f) {
    if (net.parent[f] < 0) continue;
    creases.push_back({{"faces", {net.parent[f], f}},
                       {"angle", net.fold_angle[f]},
                       {"kind", net.fold_angle[f] >= 0 ? "mountain" : "valley"}});
  }
  j["creases"] = std::move(creases);
  if (!net.mesh.face_colors.empty()) {
    json colors = json::array();
    for (const Color& c : net.mesh.face_colors) colors.push_back({c.r, c.g, c.b, c.a});
    j["face_colors"] = std::move(colors);
  }
  if (!net.mesh.source_face.empty()) j["source_face"] = net.mesh.source_face;
  if (net.mesh.has_texture()) {
    // The image as the model had it (base64), the factor already baked into what is drawn.
    json texs = json::array();
    for (const auto& t : net.mesh.textures)
      texs.push_back({{"mime", t->mime},
                      {"width", t->width},
                      {"height", t->height},
                      {"wrap", wrap_name(t->wrap)},
                      {"factor", {t->factor.r, t->factor.g, t->factor.b, t->factor.a}},
                      {"data", base64_encode(t->encoded)}});
    j["textures"] = std::move(texs);
    j["face_texture"] = net.mesh.face_texture;
    json uv = json::array();
    for (int f = 0; f < net.num_faces(); ++f) {
      const FaceUv& u = net.mesh.face_uvs[f];
      uv.push_back(net.mesh.face_texture[f] < 0 ? json(nullptr)
                                                : json{{u[0].x, u[0].y}, {u[1].x, u[1].y}, {u[2].x, u[2].y}});
    }
    j["uv"] = std::move(uv);
  }
  json verdicts = json::object();
  for (const auto& [path, v] : net.verdicts) verdicts[path] = verdict_to_json(v);
  j["verdicts"] = std::move(verdicts);
  j["quality"] = net.quality;
  json extras = json::parse(net.extras_json.empty() ? "{}" : net.extras_json, nullptr, false);
  j["extras"] = extras.is_discarded() ? json::object() : extras;
  return j.dump(1) + "\n";
}

namespace {

// The mesh of a net file: vertices and faces, validated.
void read_mesh(const json& j, const Reader& r, TriangleMesh& mesh) {
  const json& verts = r.array(r.field(j, "vertices"), "\"vertices\"");
  const json& faces = r.array(r.field(j, "faces"), "\"faces\"");
  if (verts.size() > 50'000'000 || faces.size() > 10'000'000) r.fail("absurd vertex or face count");
  for (size_t i = 0; i < verts.size(); ++i) {
    const std::string what = "vertices[" + std::to_string(i) + "]";
    const json& v = r.array(verts[i], what, 3);
    mesh.vertices.push_back({r.number(v[0], what), r.number(v[1], what), r.number(v[2], what)});
  }
  const long long nv = static_cast<long long>(verts.size());
  for (size_t i = 0; i < faces.size(); ++i) {
    const std::string what = "faces[" + std::to_string(i) + "]";
    const json& f = r.array(faces[i], what, 3);
    Face face;
    for (int k = 0; k < 3; ++k) {
      const long long idx = r.integer(f[k], what);
      if (idx < 0 || idx >= nv) r.fail(what + " refers to vertex " + std::to_string(idx) + " of " + std::to_string(nv));
      face[k] = static_cast<int>(idx);
    }
    mesh.faces.push_back(face);
  }
}

std::vector<int> read_parents(const json& j, const Reader& r, int nf) {
  const json& parent = r.array(r.field(j, "parent"), "\"parent\"", 0);
  if (static_cast<int>(parent.size()) != nf) r.fail("\"parent\" must have one entry per face");
  std::vector<int> par(nf);
  for (int f = 0; f < nf; ++f) {
    const long long p = r.integer(parent[f], "parent[" + std::to_string(f) + "]");
    if (p < -1 || p >= nf) r.fail("parent[" + std::to_string(f) + "] out of range");
    par[f] = static_cast<int>(p);
  }
  return par;
}

// The model's name, face colours and source faces (all optional).
void read_face_data(const json& j, const Reader& r, TriangleMesh& mesh) {
  const int nf = mesh.num_faces();
  if (j.contains("name") && j["name"].is_string()) mesh.name = j["name"];
  if (j.contains("face_colors")) {
    const json& cs = r.array(j["face_colors"], "\"face_colors\"");
    if (static_cast<int>(cs.size()) != nf) r.fail("\"face_colors\" must have one entry per face");
    for (size_t i = 0; i < cs.size(); ++i) {
      const json& c = r.array(cs[i], "face_colors[" + std::to_string(i) + "]", 4);
      mesh.face_colors.push_back(
          Color{static_cast<float>(r.number(c[0], "colour")), static_cast<float>(r.number(c[1], "colour")),
                static_cast<float>(r.number(c[2], "colour")), static_cast<float>(r.number(c[3], "colour"))});
    }
  }
  if (j.contains("source_face")) {
    const json& sf = r.array(j["source_face"], "\"source_face\"");
    if (static_cast<int>(sf.size()) != nf) r.fail("\"source_face\" must have one entry per face");
    for (const json& s : sf) mesh.source_face.push_back(static_cast<int>(r.integer(s, "source_face entry")));
  }
}

// The file's flat layout, after checking it is an exact unfolding of the net built from the
// tree: each triangle congruent with its face and counter-clockwise, every crease shared with
// the parent face.
void read_flat(const json& j, const Reader& r, const MeshTopology& topo, Net& net) {
  const int nf = net.mesh.num_faces();
  const json& flat = r.array(r.field(j, "flat"), "\"flat\"");
  if (static_cast<int>(flat.size()) != nf) r.fail("\"flat\" must have one entry per face");
  double scale = 0;
  for (const Vec3& v : net.mesh.vertices) scale = std::max({scale, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  const double tol = 1e-6 * std::max(1.0, scale);
  for (int f = 0; f < nf; ++f) {
    const std::string what = "flat[" + std::to_string(f) + "]";
    const json& t = r.array(flat[f], what, 3);
    FlatTriangle tri;
    for (int k = 0; k < 3; ++k) {
      const json& p = r.array(t[k], what, 2);
      tri[k] = Vec2{r.number(p[0], what), r.number(p[1], what)};
    }
    const auto& face = net.mesh.faces[f];
    for (int k = 0; k < 3; ++k) {
      const double l3 = norm(net.mesh.vertices[face[(k + 1) % 3]] - net.mesh.vertices[face[k]]);
      const double l2 = norm(tri[(k + 1) % 3] - tri[k]);
      if (std::abs(l3 - l2) > tol) r.fail(what + " is not congruent with face " + std::to_string(f));
    }
    if (cross(tri[1] - tri[0], tri[2] - tri[0]) <= 0)
      r.fail(what + " is clockwise: the layout is mirrored or degenerate");
    net.flat[f] = tri;
  }
  for (int f = 0; f < nf; ++f) {
    const int p = net.parent[f];
    if (p < 0) continue;
    const int e = net.parent_edge[f];
    const int kp = topo.local_index(e, p), kc = topo.local_index(e, f);
    if (norm(net.flat[p][kp] - net.flat[f][(kc + 1) % 3]) > tol ||
        norm(net.flat[p][(kp + 1) % 3] - net.flat[f][kc]) > tol)
      r.fail("flat[" + std::to_string(f) + "] does not share its crease with its parent face " + std::to_string(p));
  }
}

PathVerdict read_verdict(const std::string& path, const json& v, const Reader& r) {
  PathVerdict pv;
  if (!v.is_object() || !v.contains("status") || !v["status"].is_string()) r.fail("verdict \"" + path + "\" malformed");
  try {
    pv.status = path_status_from_string(v["status"]);
  } catch (const std::exception&) {
    r.fail("verdict \"" + path + "\" has an unknown status");
  }
  if (v.contains("colliding_pairs") && v["colliding_pairs"].is_number_integer())
    pv.colliding_pairs = v["colliding_pairs"];
  if (v.contains("seconds") && v["seconds"].is_number()) pv.seconds = v["seconds"];
  if (v.contains("intervals") && v["intervals"].is_number_integer()) pv.intervals = v["intervals"];
  if (v.contains("note") && v["note"].is_string()) pv.note = v["note"];
  if (v.contains("first_collision") && v["first_collision"].is_object()) {
    const json& fc = v["first_collision"];
    if (fc.contains("faces") && fc["faces"].is_array() && fc["faces"].size() == 2 &&
        fc["faces"][0].is_number_integer() && fc["faces"][1].is_number_integer()) {
      pv.face_a = fc["faces"][0];
      pv.face_b = fc["faces"][1];
    }
    if (fc.contains("time") && fc["time"].is_number()) pv.time = fc["time"];
  }
  return pv;
}

// Where the net came from, its verdicts, quality measures and extras (all optional).
void read_metadata(const json& j, const Reader& r, Net& net) {
  if (j.contains("source") && j["source"].is_string()) net.source = j["source"];
  if (j.contains("generator") && j["generator"].is_string()) net.generator = j["generator"];
  if (j.contains("seed") && j["seed"].is_number_unsigned()) net.seed = j["seed"].get<std::uint64_t>();
  if (j.contains("verdicts") && j["verdicts"].is_object())
    for (const auto& [path, v] : j["verdicts"].items()) net.verdicts[path] = read_verdict(path, v, r);
  if (j.contains("quality") && j["quality"].is_object())
    for (const auto& [k, v] : j["quality"].items())
      if (v.is_number()) net.quality[k] = v.get<double>();
  if (j.contains("extras") && j["extras"].is_object()) net.extras_json = j["extras"].dump();
}

}  // namespace

Net net_from_json(const std::string& text, const std::string& where) {
  const Reader r{where};
  check_json_nesting(text, where);
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) r.fail("not valid JSON");
  if (!j.is_object()) r.fail("expected a JSON object at the top level");
  if (j.contains("format") && j["format"] != kFormat) r.fail("not a foldkit net file (format field)");

  Net net;
  read_mesh(j, r, net.mesh);
  const std::vector<int> par = read_parents(j, r, net.mesh.num_faces());
  read_face_data(j, r, net.mesh);
  read_textures(j, r, net.mesh);

  // Rebuild the net from the tree (validates the tree against the mesh), then take the file's
  // flat layout.
  MeshTopology topo;
  Net built;
  try {
    topo = build_topology(net.mesh, where);
    built = build_net(net.mesh, topo, par);
  } catch (const InputError& e) {
    throw InputError(where, e.what());
  }
  built.mesh = std::move(net.mesh);
  net = std::move(built);
  read_flat(j, r, topo, net);
  read_metadata(j, r, net);
  return net;
}

Net read_net_file(const std::string& path) { return net_from_json(read_file(path, kMaxNetFileBytes), path); }

void write_net_file(const std::string& path, const Net& net) { write_file_atomic(path, net_to_json(net)); }

}  // namespace foldkit
