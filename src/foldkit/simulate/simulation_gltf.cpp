#include "foldkit/simulate/simulation_gltf.hpp"

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

namespace foldkit {

namespace {

std::string base64(const std::string& in) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += tbl[v >> 18], out += tbl[(v >> 12) & 63], out += tbl[(v >> 6) & 63], out += tbl[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16;
    out += tbl[v >> 18], out += tbl[(v >> 12) & 63], out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
    out += tbl[v >> 18], out += tbl[(v >> 12) & 63], out += tbl[(v >> 6) & 63], out += '=';
  }
  return out;
}

void put(std::string& buf, float f) {
  char b[4];
  std::memcpy(b, &f, 4);
  buf.append(b, 4);
}

// Unit quaternion (x, y, z, w) of a rotation matrix (row-major), Shepperd's method.
std::array<double, 4> quaternion(const double* R) {
  const double tr = R[0] + R[4] + R[8];
  double x, y, z, w;
  if (tr > 0) {
    const double s = 2 * std::sqrt(tr + 1);
    w = s / 4, x = (R[7] - R[5]) / s, y = (R[2] - R[6]) / s, z = (R[3] - R[1]) / s;
  } else if (R[0] > R[4] && R[0] > R[8]) {
    const double s = 2 * std::sqrt(1 + R[0] - R[4] - R[8]);
    w = (R[7] - R[5]) / s, x = s / 4, y = (R[1] + R[3]) / s, z = (R[2] + R[6]) / s;
  } else if (R[4] > R[8]) {
    const double s = 2 * std::sqrt(1 + R[4] - R[0] - R[8]);
    w = (R[2] - R[6]) / s, x = (R[1] + R[3]) / s, y = s / 4, z = (R[5] + R[7]) / s;
  } else {
    const double s = 2 * std::sqrt(1 + R[8] - R[0] - R[4]);
    w = (R[3] - R[1]) / s, x = (R[2] + R[6]) / s, y = (R[5] + R[7]) / s, z = s / 4;
  }
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  return {x / n, y / n, z / n, w / n};
}

using nlohmann::json;

constexpr double kM = 1e-3;  // mm -> m

// The glTF document being written: one binary buffer and the arrays that index into it.
struct GltfParts {
  std::string buf;
  json accessors = json::array(), views = json::array(), nodes = json::array(), meshes = json::array(),
       channels = json::array(), samplers = json::array(), materials = json::array();

  int add_view(std::size_t offset, std::size_t length) {
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}});
    return static_cast<int>(views.size()) - 1;
  }
  // A float accessor of `count` elements of `type` over `view`.
  int add_accessor(int view, std::size_t count, const char* type, json extra = json::object()) {
    json a = {{"bufferView", view}, {"componentType", 5126}, {"count", count}, {"type", type}};
    a.update(extra);
    accessors.push_back(a);
    return static_cast<int>(accessors.size()) - 1;
  }
};

// Keyframe times (shared input of every sampler); returns their accessor.
int add_keyframe_times(GltfParts& g, const SimulationResult& r) {
  const std::size_t t_off = g.buf.size();
  for (int s : r.keyframe_step) put(g.buf, float(s * r.time_step_s));
  return g.add_accessor(g.add_view(t_off, g.buf.size() - t_off), r.keyframe_step.size(), "SCALAR",
                        {{"min", {float(r.keyframe_step.front() * r.time_step_s)}},
                         {"max", {float(r.keyframe_step.back() * r.time_step_s)}}});
}

// Face f as a mesh of its own: the face in its own frame (mesh position minus centroid `c`), with
// flat normals, in its colour when the net has colours (else in material 0, "paper").
void add_face_mesh(GltfParts& g, const Net& net, int f, const Vec3& c, bool colored) {
  const auto& V = net.mesh.vertices;
  const Face& t = net.mesh.faces[f];
  const Vec3 n = normalized(cross(V[t[1]] - V[t[0]], V[t[2]] - V[t[0]]));
  const std::size_t p_off = g.buf.size();
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int k = 0; k < 3; ++k) {
    const Vec3 q = kM * (V[t[k]] - c);
    const double qv[3] = {q.x, q.y, q.z};
    for (int i = 0; i < 3; ++i) {
      const float fv = float(qv[i]);
      put(g.buf, fv);
      lo[i] = std::min(lo[i], double(fv)), hi[i] = std::max(hi[i], double(fv));
    }
  }
  const int pos = g.add_accessor(g.add_view(p_off, 36), 3, "VEC3",
                                 {{"min", {lo[0], lo[1], lo[2]}}, {"max", {hi[0], hi[1], hi[2]}}});
  const std::size_t n_off = g.buf.size();
  for (int k = 0; k < 3; ++k) put(g.buf, float(n.x)), put(g.buf, float(n.y)), put(g.buf, float(n.z));
  const int nor = g.add_accessor(g.add_view(n_off, 36), 3, "VEC3");
  int material = 0;
  if (colored) {
    const Color& col = net.mesh.face_colors[f];
    g.materials.push_back(
        {{"doubleSided", true},
         {"pbrMetallicRoughness", {{"baseColorFactor", {col.r, col.g, col.b, col.a}}, {"metallicFactor", 0.0}}}});
    material = static_cast<int>(g.materials.size()) - 1;
  }
  g.meshes.push_back(
      {{"name", "face " + std::to_string(f)},
       {"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nor}}}, {"material", material}}}}});
}

// Face f's node and its keyframes: node translation = R c + T (the centroid's place), rotation = R,
// each animated by a linear sampler over the keyframe times `t_acc`.
void add_face_animation(GltfParts& g, const SimulationResult& r, int f, const Vec3& c, int t_acc) {
  const std::size_t nk = r.keyframe_step.size();
  const std::size_t tr_off = g.buf.size();
  for (std::size_t k = 0; k < nk; ++k) {
    const Vec3 p = kM * r.keyframe_pose[k][f].apply(c);
    put(g.buf, float(p.x)), put(g.buf, float(p.y)), put(g.buf, float(p.z));
  }
  const int tr = g.add_accessor(g.add_view(tr_off, g.buf.size() - tr_off), nk, "VEC3");
  const std::size_t ro_off = g.buf.size();
  std::array<double, 4> prev{0, 0, 0, 1};
  for (std::size_t k = 0; k < nk; ++k) {
    std::array<double, 4> q = quaternion(r.keyframe_pose[k][f].R);
    // Keep consecutive quaternions in one hemisphere so that interpolation takes the short way.
    if (q[0] * prev[0] + q[1] * prev[1] + q[2] * prev[2] + q[3] * prev[3] < 0)
      for (double& x : q) x = -x;
    prev = q;
    for (double x : q) put(g.buf, float(x));
  }
  const int ro = g.add_accessor(g.add_view(ro_off, g.buf.size() - ro_off), nk, "VEC4");

  const Vec3 p0 = kM * r.keyframe_pose[0][f].apply(c);
  const std::array<double, 4> q0 = quaternion(r.keyframe_pose[0][f].R);
  g.nodes.push_back({{"name", "face " + std::to_string(f)},
                     {"mesh", f},
                     {"translation", {p0.x, p0.y, p0.z}},
                     {"rotation", {q0[0], q0[1], q0[2], q0[3]}}});
  g.samplers.push_back({{"input", t_acc}, {"output", tr}, {"interpolation", "LINEAR"}});
  g.channels.push_back({{"sampler", g.samplers.size() - 1}, {"target", {{"node", f}, {"path", "translation"}}}});
  g.samplers.push_back({{"input", t_acc}, {"output", ro}, {"interpolation", "LINEAR"}});
  g.channels.push_back({{"sampler", g.samplers.size() - 1}, {"target", {{"node", f}, {"path", "rotation"}}}});
}

}  // namespace

std::string simulation_to_gltf(const Net& net, const SimulationResult& r) {
  const int nf = net.num_faces();
  const std::size_t nk = r.keyframe_step.size();
  if (nk == 0 || r.keyframe_pose.size() != nk) throw OutputError("glTF", "simulation has no keyframes");
  const auto& V = net.mesh.vertices;

  GltfParts g;
  const int t_acc = add_keyframe_times(g, r);
  const bool colored = static_cast<int>(net.mesh.face_colors.size()) == nf;
  if (!colored)
    g.materials.push_back(
        {{"name", "paper"},
         {"doubleSided", true},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {0.9, 0.88, 0.8, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.9}}}});
  for (int f = 0; f < nf; ++f) {
    const Face& t = net.mesh.faces[f];
    const Vec3 c = (1.0 / 3.0) * (V[t[0]] + V[t[1]] + V[t[2]]);
    add_face_mesh(g, net, f, c, colored);
    add_face_animation(g, r, f, c, t_acc);
  }
  json scene_nodes = json::array();
  for (int f = 0; f < nf; ++f) scene_nodes.push_back(f);
  const json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "foldkit simulate"}}},
      {"scene", 0},
      {"scenes", {{{"name", net.mesh.name.empty() ? "net" : net.mesh.name}, {"nodes", scene_nodes}}}},
      {"nodes", g.nodes},
      {"meshes", g.meshes},
      {"materials", g.materials},
      {"animations", {{{"name", "fold"}, {"channels", g.channels}, {"samplers", g.samplers}}}},
      {"accessors", g.accessors},
      {"bufferViews", g.views},
      {"buffers", {{{"byteLength", g.buf.size()}, {"uri", "data:application/octet-stream;base64," + base64(g.buf)}}}}};
  return doc.dump();
}

void write_simulation_gltf(const std::string& path, const Net& net, const SimulationResult& result) {
  write_file_atomic(path, simulation_to_gltf(net, result));
}

}  // namespace foldkit
