#include "foldkit/fold/export_net.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

namespace foldkit {

using nlohmann::json;

std::string net_to_fold(const Net& net) {
  const ArticulatedNet an = make_articulated_net(net, 0);
  const int nf = net.num_faces();
  // One FOLD vertex per net vertex (corners joined by creases share it).
  std::map<int, int> vertex_of_group;
  json coords = json::array(), coords3 = json::array(), faces = json::array();
  std::vector<std::array<int, 3>> fv(nf);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int g = an.net_vertex[f][k];
      auto it = vertex_of_group.find(g);
      if (it == vertex_of_group.end()) {
        it = vertex_of_group.emplace(g, static_cast<int>(coords.size())).first;
        coords.push_back({net.flat[f][k].x, net.flat[f][k].y});
        const Vec3 p = net.mesh.vertices[net.mesh.faces[f][k]];
        coords3.push_back({p.x, p.y, p.z});
      }
      fv[f][k] = it->second;
    }
    faces.push_back({fv[f][0], fv[f][1], fv[f][2]});
  }
  // Edges: a crease is shared by a face and its parent; every other face side is boundary.
  std::map<std::pair<int, int>, int> edge_index;
  json ev = json::array(), assignment = json::array(), angle = json::array();
  auto add_edge = [&](int a, int b, const char* kind, double deg) {
    const auto key = std::minmax(a, b);
    if (edge_index.count(key)) return;
    edge_index.emplace(key, static_cast<int>(ev.size()));
    ev.push_back({a, b});
    assignment.push_back(kind);
    angle.push_back(deg);
  };
  for (int f = 0; f < nf; ++f) {
    if (net.parent[f] < 0) continue;
    // The crease corners of f that it shares with its parent.
    std::vector<int> shared;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        if (net.mesh.faces[f][k] == net.mesh.faces[net.parent[f]][j]) shared.push_back(fv[f][k]);
    if (shared.size() != 2) continue;
    const double theta = net.fold_angle[f];
    const char* kind = std::abs(theta) < 1e-9 ? "F" : (theta > 0 ? "M" : "V");
    add_edge(shared[0], shared[1], kind, -theta * 180.0 / M_PI);  // FOLD: valley positive
  }
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) add_edge(fv[f][k], fv[f][(k + 1) % 3], "B", 0.0);
  json fold = {{"file_spec", 1.1},
               {"file_creator", "foldkit"},
               {"file_title", net.mesh.name},
               {"file_classes", {"singleModel"}},
               {"frame_classes", {"creasePattern"}},
               {"frame_attributes", {"2D"}},
               {"frame_unit", "mm"},
               {"vertices_coords", coords},
               {"faces_vertices", faces},
               {"edges_vertices", ev},
               {"edges_assignment", assignment},
               {"edges_foldAngle", angle},
               {"file_frames",
                {{{"frame_classes", {"foldedForm"}},
                  {"frame_attributes", {"3D"}},
                  {"frame_inherit", true},
                  {"frame_parent", 0},
                  {"vertices_coords", coords3}}}}};
  return fold.dump(1) + "\n";
}

namespace {

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += {t[(n >> 18) & 63], t[(n >> 12) & 63], t[(n >> 6) & 63], t[n & 63]};
  }
  if (i + 1 == in.size()) {
    const unsigned n = static_cast<unsigned char>(in[i]) << 16;
    out += {t[(n >> 18) & 63], t[(n >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const unsigned n = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    out += {t[(n >> 18) & 63], t[(n >> 12) & 63], t[(n >> 6) & 63], '='};
  }
  return out;
}

void put_floats(std::string& buf, std::initializer_list<double> values) {
  for (double v : values) {
    const float f = static_cast<float>(v);
    buf.append(reinterpret_cast<const char*>(&f), sizeof f);
  }
}

// Rotation matrix (row-major) to a unit quaternion (x, y, z, w).
std::array<double, 4> quaternion(const double* R) {
  const double tr = R[0] + R[4] + R[8];
  double x, y, z, w;
  if (tr > 0) {
    const double s = 2 * std::sqrt(tr + 1);
    w = 0.25 * s, x = (R[7] - R[5]) / s, y = (R[2] - R[6]) / s, z = (R[3] - R[1]) / s;
  } else if (R[0] > R[4] && R[0] > R[8]) {
    const double s = 2 * std::sqrt(1 + R[0] - R[4] - R[8]);
    w = (R[7] - R[5]) / s, x = 0.25 * s, y = (R[1] + R[3]) / s, z = (R[2] + R[6]) / s;
  } else if (R[4] > R[8]) {
    const double s = 2 * std::sqrt(1 + R[4] - R[0] - R[8]);
    w = (R[2] - R[6]) / s, x = (R[1] + R[3]) / s, y = 0.25 * s, z = (R[5] + R[7]) / s;
  } else {
    const double s = 2 * std::sqrt(1 + R[8] - R[0] - R[4]);
    w = (R[3] - R[1]) / s, x = (R[2] + R[6]) / s, y = (R[5] + R[7]) / s, z = 0.25 * s;
  }
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  return {x / n, y / n, z / n, w / n};
}

constexpr double kMetresPerMm = 1e-3;  // glTF is in metres, the net in mm

// The animation's glTF being written: one binary buffer and the arrays that index into it.
struct AnimationParts {
  std::string buf;
  json accessors = json::array(), views = json::array(), meshes = json::array(), nodes = json::array(),
       samplers = json::array(), channels = json::array();

  int add_view(size_t offset, size_t length) {
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}});
    return static_cast<int>(views.size()) - 1;
  }
};

// Geometry: each face its own mesh in mesh coordinates (mm -> m for glTF), double-sided.
void add_face_meshes(AnimationParts& g, const ArticulatedNet& an, int nf) {
  const double s = kMetresPerMm;
  for (int f = 0; f < nf; ++f) {
    const size_t off = g.buf.size();
    const Triangle3& t = an.rest[f];
    Vec3 lo = t[0], hi = t[0];
    for (const Vec3& p : t) {
      put_floats(g.buf, {s * p.x, s * p.y, s * p.z});
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const int view = g.add_view(off, g.buf.size() - off);
    g.accessors.push_back({{"bufferView", view},
                           {"componentType", 5126},
                           {"count", 3},
                           {"type", "VEC3"},
                           {"min", {s * lo.x, s * lo.y, s * lo.z}},
                           {"max", {s * hi.x, s * hi.y, s * hi.z}}});
    g.meshes.push_back({{"primitives", {{{"attributes", {{"POSITION", g.accessors.size() - 1}}}, {"material", 0}}}}});
  }
}

// The keyframe times, evenly from 0 to options.seconds; returns their accessor.
int add_keyframe_times(AnimationParts& g, const AnimationOptions& options, int frames) {
  const size_t time_off = g.buf.size();
  for (int i = 0; i < frames; ++i) put_floats(g.buf, {options.seconds * i / (frames - 1)});
  g.accessors.push_back({{"bufferView", g.add_view(time_off, g.buf.size() - time_off)},
                         {"componentType", 5126},
                         {"count", frames},
                         {"type", "SCALAR"},
                         {"min", {0.0}},
                         {"max", {options.seconds}}});
  return static_cast<int>(g.accessors.size()) - 1;
}

// Face f's node, posed as in the first frame, and its rotation and translation tracks over
// `poses` (one per frame), sampled linearly at the times of `time_accessor`.
void add_face_tracks(AnimationParts& g, const std::vector<std::vector<Rigid>>& poses, int f, int time_accessor) {
  const double s = kMetresPerMm;
  const int frames = static_cast<int>(poses.size());
  const size_t roff = g.buf.size();
  for (int i = 0; i < frames; ++i) {
    const auto q = quaternion(poses[i][f].R);
    put_floats(g.buf, {q[0], q[1], q[2], q[3]});
  }
  g.accessors.push_back({{"bufferView", g.add_view(roff, g.buf.size() - roff)},
                         {"componentType", 5126},
                         {"count", frames},
                         {"type", "VEC4"}});
  g.samplers.push_back({{"input", time_accessor}, {"output", g.accessors.size() - 1}, {"interpolation", "LINEAR"}});
  g.channels.push_back({{"sampler", g.samplers.size() - 1}, {"target", {{"node", f}, {"path", "rotation"}}}});
  const size_t toff = g.buf.size();
  for (int i = 0; i < frames; ++i) {
    const Vec3& T = poses[i][f].T;
    put_floats(g.buf, {s * T.x, s * T.y, s * T.z});
  }
  g.accessors.push_back({{"bufferView", g.add_view(toff, g.buf.size() - toff)},
                         {"componentType", 5126},
                         {"count", frames},
                         {"type", "VEC3"}});
  g.samplers.push_back({{"input", time_accessor}, {"output", g.accessors.size() - 1}, {"interpolation", "LINEAR"}});
  g.channels.push_back({{"sampler", g.samplers.size() - 1}, {"target", {{"node", f}, {"path", "translation"}}}});
  const auto q0 = quaternion(poses[0][f].R);
  const Vec3& T0 = poses[0][f].T;
  g.nodes.push_back({{"name", "face " + std::to_string(f)},
                     {"mesh", f},
                     {"rotation", {q0[0], q0[1], q0[2], q0[3]}},
                     {"translation", {s * T0.x, s * T0.y, s * T0.z}}});
}

}  // namespace

std::string net_to_gltf_animation(const Net& net, const AnimationOptions& options) {
  const ArticulatedNet an = make_articulated_net(net, 0);
  const int nf = net.num_faces();
  const int frames = std::max(2, options.frames);
  AnimationParts g;
  add_face_meshes(g, an, nf);
  const int time_accessor = add_keyframe_times(g, options, frames);
  std::vector<std::vector<Rigid>> poses(frames);
  for (int i = 0; i < frames; ++i) an.pose(options.path, static_cast<double>(i) / (frames - 1), poses[i]);
  for (int f = 0; f < nf; ++f) add_face_tracks(g, poses, f, time_accessor);
  json material = json::object();
  material["doubleSided"] = true;
  material["pbrMetallicRoughness"] = {{"baseColorFactor", {0.95, 0.9, 0.8, 1.0}}, {"metallicFactor", 0.0}};
  json scene_nodes = json::array();
  for (int f = 0; f < nf; ++f) scene_nodes.push_back(f);
  json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", "foldkit"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", scene_nodes}}}},
      {"nodes", g.nodes},
      {"meshes", g.meshes},
      {"materials", json::array({material})},
      {"accessors", g.accessors},
      {"bufferViews", g.views},
      {"buffers", {{{"byteLength", g.buf.size()}, {"uri", "data:application/octet-stream;base64," + base64(g.buf)}}}},
      {"animations",
       {{{"name", std::string("fold (") + to_string(options.path) + ")"},
         {"samplers", g.samplers},
         {"channels", g.channels}}}}};
  return gltf.dump() + "\n";
}

}  // namespace foldkit
