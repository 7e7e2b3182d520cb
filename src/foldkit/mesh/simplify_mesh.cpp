// Edge-collapse decimation with CGAL's Surface_mesh_simplification and the Lindstrom-Turk
// cost and placement (a quadric-type error that also preserves volume and boundary), see
// docs/mesh-input.md for why this rather than OpenMesh's Decimater. CGAL's collapse checks the
// link condition, so the mesh stays a closed 2-manifold; our filter vetoes collapses that turn a
// face normal too far (no flips) or create a triangle angle below the limit (no slivers). When
// those vetoes stop the decimation above the target, the limits are relaxed step by step:
// reaching a papercraft-sized face count matters more than the last degree.
#include "foldkit/mesh/simplify_mesh.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <cmath>

#include "foldkit/error.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/texture.hpp"

namespace foldkit {

namespace {

using K = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace SMS = CGAL::Surface_mesh_simplification;

SurfaceMesh to_surface_mesh(const TriangleMesh& in) {
  SurfaceMesh m;
  std::vector<SurfaceMesh::Vertex_index> vh;
  vh.reserve(in.vertices.size());
  for (const Vec3& p : in.vertices) vh.push_back(m.add_vertex(K::Point_3(p.x, p.y, p.z)));
  for (int f = 0; f < in.num_faces(); ++f) {
    const Face& t = in.faces[f];
    if (m.add_face(vh[t[0]], vh[t[1]], vh[t[2]]) == SurfaceMesh::null_face())
      throw InputError(in.name, "cannot simplify: face " + std::to_string(f) +
                                    " makes the mesh non-manifold (run it through prepare_closed_mesh)");
  }
  return m;
}

TriangleMesh from_surface_mesh(SurfaceMesh& m) {
  m.collect_garbage();
  TriangleMesh out;
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    out.vertices.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : m.faces()) {
    Face t;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) t[k++] = static_cast<int>(v.idx());
    out.faces.push_back(t);
  }
  return out;
}

double smallest_angle_deg(Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 p[3] = {a, b, c};
  double best = 180;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
    const double nu = norm(u), nv = norm(v);
    if (nu == 0 || nv == 0) return 0;
    best = std::min(best, std::acos(std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0)) * 180.0 / M_PI);
  }
  return best;
}

double min_angle_deg(const TriangleMesh& m) {
  double best = 180;
  for (const Face& f : m.faces)
    best = std::min(best, smallest_angle_deg(m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]));
  return best;
}

struct Limits {
  double min_angle_deg;       // no triangle around the new vertex may have a smaller angle
  double max_normal_dev_deg;  // a collapse may turn a face normal at most this much
};

// CGAL edge-collapse filter: sees the placement before the collapse is done and can veto it.
class QualityFilter {
 public:
  explicit QualityFilter(Limits lim)
      : min_angle_(lim.min_angle_deg), cos_max_dev_(std::cos(lim.max_normal_dev_deg * M_PI / 180.0)) {}

  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile,
                                                      boost::optional<typename Profile::Point> op) const {
    if (!op) return op;
    const auto& vpm = profile.vertex_point_map();
    auto vec = [](const K::Point_3& p) { return Vec3{p.x(), p.y(), p.z()}; };
    const Vec3 q2 = vec(*op);
    auto it = profile.triangles().begin();
    // The first triangles are the ones the collapse removes.
    if (profile.left_face_exists()) ++it;
    if (profile.right_face_exists()) ++it;
    for (; it != profile.triangles().end(); ++it) {
      // v1 is the vertex that moves to the placement.
      const Vec3 p = vec(get(vpm, it->v0)), q = vec(get(vpm, it->v1)), r = vec(get(vpm, it->v2));
      const Vec3 n1 = cross(q - p, r - p), n2 = cross(q2 - p, r - p);
      const double l1 = norm(n1), l2 = norm(n2);
      if (!(l2 > 0)) return boost::none;
      if (l1 > 0 && dot(n1, n2) < cos_max_dev_ * l1 * l2) return boost::none;
      if (min_angle_ > 0 && smallest_angle_deg(p, q2, r) < min_angle_) return boost::none;
    }
    return op;
  }

 private:
  double min_angle_, cos_max_dev_;
};

TriangleMesh decimate(const TriangleMesh& in, int target, const Limits& lim) {
  SurfaceMesh m = to_surface_mesh(in);
  // Closed triangle mesh: E = 3F/2, and each collapse removes 3 edges and 2 faces. The predicate
  // stops once fewer than `threshold` edges remain, i.e. exactly at the target's edge count.
  const std::size_t target_edges = static_cast<std::size_t>(target) * 3 / 2;
  SMS::Count_stop_predicate<SurfaceMesh> stop(target_edges + 1);
  SMS::edge_collapse(m, stop,
                     CGAL::parameters::get_cost(SMS::LindstromTurk_cost<SurfaceMesh>())
                         .get_placement(SMS::LindstromTurk_placement<SurfaceMesh>())
                         .filter(QualityFilter(lim)));
  return from_surface_mesh(m);
}

// Closest-point queries on the input surface: which input face, and where on it.
class InputSurface {
 public:
  using Triangle = K::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

  explicit InputSurface(const TriangleMesh& input) {
    tris_.reserve(input.faces.size());
    for (const Face& f : input.faces)
      tris_.emplace_back(pt(input.vertices[f[0]]), pt(input.vertices[f[1]]), pt(input.vertices[f[2]]));
    tree_.insert(tris_.begin(), tris_.end());
    tree_.build();
    tree_.accelerate_distance_queries();
  }
  int closest_face(const Vec3& p) const {
    return static_cast<int>(tree_.closest_point_and_primitive(pt(p)).second - tris_.cbegin());
  }

 private:
  static K::Point_3 pt(const Vec3& p) { return K::Point_3(p.x, p.y, p.z); }
  std::vector<Triangle> tris_;
  Tree tree_;
};

// Maps each output face to the input face nearest to its centroid: output vertices are input
// vertices, so a face's centroid lies on or near the input surface region it replaces.
std::vector<int> nearest_input_faces(const InputSurface& surface, const TriangleMesh& output) {
  std::vector<int> map;
  map.reserve(output.faces.size());
  for (const Face& f : output.faces) {
    const Vec3 c = (1.0 / 3.0) * (output.vertices[f[0]] + output.vertices[f[1]] + output.vertices[f[2]]);
    map.push_back(surface.closest_face(c));
  }
  return map;
}

// Texture coordinate of point p under the affine UV map of input face g (p projected onto the
// face's plane; barycentric coordinates may leave the face, which extrapolates the map).
Vec2 uv_on_face(const TriangleMesh& in, int g, const Vec3& p) {
  const Face& t = in.faces[g];
  const Vec3 a = in.vertices[t[0]], e1 = in.vertices[t[1]] - a, e2 = in.vertices[t[2]] - a, d = p - a;
  const double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2), den = d11 * d22 - d12 * d12;
  if (!(std::abs(den) > 0)) return in.face_uvs[g][0];
  const double v = (d22 * dot(d, e1) - d12 * dot(d, e2)) / den, w = (d11 * dot(d, e2) - d12 * dot(d, e1)) / den;
  const FaceUv& uv = in.face_uvs[g];
  return uv[0] + v * (uv[1] - uv[0]) + w * (uv[2] - uv[0]);
}

double area3(const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * norm(cross(b - a, c - a)); }
double signed_area_uv(const FaceUv& t) { return 0.5 * cross(t[1] - t[0], t[2] - t[0]); }

// Carries texture coordinates onto the simplified faces. A corner takes its UV from the input
// face nearest to a point just inside the output face at that corner; the face keeps its
// texture only when all three corners agree on the texture, the UV triangle keeps the input's
// orientation and its texel density stays within 4x of the input faces' (a face straddling a
// texture seam fails that). Others get -1 and their average colour, sampled from the texture
// through the input surface. Returns how many textured faces lost their texture.
int carry_texture(const TriangleMesh& in, const InputSurface& surface, TriangleMesh& out) {
  const int nf = out.num_faces();
  out.textures = in.textures;
  out.face_texture.assign(nf, -1);
  out.face_uvs.assign(nf, FaceUv{});
  const bool has_colors = in.face_colors.size() == in.faces.size();
  int dropped = 0;
  auto colour_at = [&](const Vec3& p) {
    const int g = surface.closest_face(p);
    if (in.face_texture[g] >= 0) return sample_texture(*in.textures[in.face_texture[g]], uv_on_face(in, g, p));
    return has_colors ? in.face_colors[g] : Color{};
  };
  for (int f = 0; f < nf; ++f) {
    const Face& t = out.faces[f];
    const Vec3 p[3] = {out.vertices[t[0]], out.vertices[t[1]], out.vertices[t[2]]};
    const Vec3 c = (1.0 / 3.0) * (p[0] + p[1] + p[2]);
    int g[3];
    FaceUv uv;
    for (int k = 0; k < 3; ++k) {
      g[k] = surface.closest_face(p[k] + 0.1 * (c - p[k]));
      if (in.face_texture[g[k]] >= 0) uv[k] = uv_on_face(in, g[k], p[k]);
    }
    const int tex = in.face_texture[g[0]];
    if (tex < 0 && in.face_texture[g[1]] < 0 && in.face_texture[g[2]] < 0) continue;  // untextured region
    bool keep = tex >= 0 && in.face_texture[g[1]] == tex && in.face_texture[g[2]] == tex;
    if (keep) {
      const double a_out = area3(p[0], p[1], p[2]), uv_out = signed_area_uv(uv);
      double density = 0;
      for (int k = 0; k < 3 && keep; ++k) {
        const Face& s = in.faces[g[k]];
        const double a_in = area3(in.vertices[s[0]], in.vertices[s[1]], in.vertices[s[2]]);
        const double uv_in = signed_area_uv(in.face_uvs[g[k]]);
        if ((uv_in > 0) != (uv_out > 0)) keep = false;
        density += a_in > 0 ? std::abs(uv_in) / a_in / 3 : 0;
      }
      const double d_out = a_out > 0 ? std::abs(uv_out) / a_out : 0;
      keep = keep && density > 0 && d_out > density / 4 && d_out < density * 4;
    }
    if (keep) {
      out.face_texture[f] = tex;
      out.face_uvs[f] = uv;
      if (!out.face_colors.empty()) out.face_colors[f] = average_texture_color(*in.textures[tex], uv);
      continue;
    }
    ++dropped;
    // The face's average colour: samples on a barycentric grid, each through the input surface.
    double sum[4] = {0, 0, 0, 0};
    int n = 0;
    constexpr int kSteps = 6;
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; i + j <= kSteps; ++j) {
        const double a = (i + 1.0 / 3) / (kSteps + 1), b = (j + 1.0 / 3) / (kSteps + 1);
        const Color k = colour_at(a * p[0] + b * p[1] + (1 - a - b) * p[2]);
        sum[0] += k.r, sum[1] += k.g, sum[2] += k.b, sum[3] += k.a;
        ++n;
      }
    if (!out.face_colors.empty())
      out.face_colors[f] = Color{float(sum[0] / n), float(sum[1] / n), float(sum[2] / n), float(sum[3] / n)};
  }
  return dropped;
}

}  // namespace

SimplifyResult simplify_mesh(const TriangleMesh& mesh, const SimplifyOptions& options,
                             const ProgressCallback& progress) {
  if (options.target_faces < 4) throw UsageError("target face count must be at least 4 (a tetrahedron)");
  SimplifyResult result;
  result.input_faces = mesh.num_faces();
  if (mesh.num_faces() <= options.target_faces) {
    result.mesh = mesh;
    result.min_angle_deg = min_angle_deg(mesh);
    result.reached_target = true;
    return result;
  }
  const double a = std::max(0.0, std::min(options.min_angle_deg, 59.0));
  // From strict to permissive; the last keeps only the flip veto.
  const std::vector<Limits> schedule = {
      {a, 45}, {a, 75}, {a * 0.6, 90}, {a * 0.3, 120}, {0, 150}};
  TriangleMesh best;
  bool have_best = false;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    report(progress, "simplify", static_cast<double>(i) / schedule.size(),
           "min angle " + std::to_string(static_cast<int>(schedule[i].min_angle_deg)) + " deg, normal change " +
               std::to_string(static_cast<int>(schedule[i].max_normal_dev_deg)) + " deg");
    TriangleMesh candidate = decimate(mesh, options.target_faces, schedule[i]);
    const MeshReport r = analyze_mesh(candidate);
    if (!r.closed_manifold) continue;  // never hand on a broken mesh
    if (!have_best || candidate.num_faces() < best.num_faces()) {
      best = std::move(candidate);
      have_best = true;
    }
    if (best.num_faces() <= options.target_faces) break;
  }
  if (!have_best) throw InputError(mesh.name, "simplification could not keep the mesh a closed 2-manifold");
  report(progress, "simplify", 1.0, std::to_string(best.num_faces()) + " faces");

  const InputSurface surface(mesh);
  const std::vector<int> nearest = nearest_input_faces(surface, best);
  const bool has_source = mesh.source_face.size() == mesh.faces.size();
  const bool has_colors = mesh.face_colors.size() == mesh.faces.size();
  for (int f : nearest) {
    best.source_face.push_back(has_source ? mesh.source_face[f] : f);
    if (has_colors) best.face_colors.push_back(mesh.face_colors[f]);
  }
  best.name = mesh.name;
  best.warnings = mesh.warnings;
  if (mesh.has_texture()) {
    result.texture_dropped_faces = carry_texture(mesh, surface, best);
    result.textured_faces = static_cast<int>(std::count_if(best.face_texture.begin(), best.face_texture.end(),
                                                           [](int t) { return t >= 0; }));
    if (result.texture_dropped_faces > 0)
      best.warnings.push_back("simplification could not keep texture coordinates on " +
                              std::to_string(result.texture_dropped_faces) + " of " +
                              std::to_string(result.texture_dropped_faces + result.textured_faces) +
                              " textured faces (they straddle a texture seam); those are filled with their "
                              "average texture colour");
  }
  result.min_angle_deg = min_angle_deg(best);
  result.reached_target = best.num_faces() <= options.target_faces;
  result.mesh = std::move(best);
  return result;
}

}  // namespace foldkit
