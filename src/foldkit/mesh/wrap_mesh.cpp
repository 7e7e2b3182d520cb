#include "foldkit/mesh/wrap_mesh.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "foldkit/error.hpp"
#include "foldkit/mesh/carry_face_attributes.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"

namespace foldkit {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;

// The extent (bounding-box diagonal) of the widest loop of boundary edges: half-edges used by
// one face only, chained into loops by shared vertices.
double widest_border(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;  // (a, b) -> times used
  for (const Face& f : mesh.faces)
    for (int k = 0; k < 3; ++k) ++directed[{f[k], f[(k + 1) % 3]}];
  std::vector<std::pair<int, int>> border;
  for (const auto& [e, n] : directed) {
    const auto back = directed.find({e.second, e.first});
    if (n == 1 && back == directed.end()) border.push_back(e);
  }
  if (border.empty()) return 0;
  // Union-find over the border's vertices: each connected chain is one loop (or a bundle).
  std::map<int, int> parent;
  std::function<int(int)> find = [&](int v) {
    auto it = parent.find(v);
    if (it == parent.end()) return parent[v] = v;
    return it->second == v ? v : it->second = find(it->second);
  };
  for (const auto& [a, b] : border) parent[find(a)] = find(b);
  std::map<int, std::pair<Vec3, Vec3>> box;
  for (const auto& [v, _] : parent) {
    const int r = find(v);
    const Vec3 p = mesh.vertices[v];
    auto it = box.find(r);
    if (it == box.end()) {
      box[r] = {p, p};
      continue;
    }
    auto& [lo, hi] = it->second;
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  double widest = 0;
  for (const auto& [_, b] : box) widest = std::max(widest, norm(b.second - b.first));
  return widest;
}

}  // namespace

WrapResult wrap_mesh(const TriangleMesh& mesh, const WrapOptions& options, const ProgressCallback& progress) {
  if (mesh.faces.empty()) throw InputError(mesh.name, "nothing to wrap: the mesh has no faces");
  Vec3 lo, hi;
  bounding_box(mesh, lo, hi);
  const double diagonal = norm(hi - lo);
  if (!(diagonal > 0)) throw InputError(mesh.name, "nothing to wrap: the mesh has no extent");
  WrapResult result;
  result.widest_border_mm = widest_border(mesh);
  double alpha = options.relative_alpha * diagonal;
  if (!(options.relative_alpha > 0)) {
    const double by_target = 0.03 * std::sqrt(200.0 / std::max(4, options.target_faces));
    alpha = std::clamp(by_target, 0.006, 0.10) * diagonal;
    alpha = std::max(alpha, std::min(1.2 * result.widest_border_mm, 0.05 * diagonal));
  }
  const double offset = options.relative_offset > 0 ? options.relative_offset * diagonal : alpha / 20;
  result.alpha_mm = alpha;
  result.offset_mm = offset;
  report(progress, "wrap", -1, "alpha " + std::to_string(alpha) + " mm, offset " + std::to_string(offset) + " mm");

  std::vector<K::Point_3> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3& p : mesh.vertices) points.emplace_back(p.x, p.y, p.z);
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(mesh.faces.size());
  for (const Face& f : mesh.faces)
    if (f[0] != f[1] && f[1] != f[2] && f[0] != f[2])
      faces.push_back({std::size_t(f[0]), std::size_t(f[1]), std::size_t(f[2])});
  SurfaceMesh wrap;
  CGAL::alpha_wrap_3(points, faces, alpha, offset, wrap);
  if (wrap.number_of_faces() == 0) throw InputError(mesh.name, "wrapping produced no surface");

  TriangleMesh& out = result.mesh;
  std::vector<int> index(wrap.number_of_vertices() + wrap.number_of_removed_vertices(), -1);
  for (auto v : wrap.vertices()) {
    const auto& p = wrap.point(v);
    index[v.idx()] = out.num_vertices();
    out.vertices.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : wrap.faces()) {
    Face t;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(wrap.halfedge(f), wrap)) t[k++] = index[v.idx()];
    out.faces.push_back(t);
  }
  const CarriedAttributes carried = carry_face_attributes(mesh, out);
  result.textured_faces = carried.textured_faces;
  result.texture_dropped_faces = carried.texture_dropped_faces;
  report(progress, "wrap", 1.0, std::to_string(out.num_faces()) + " faces");
  return result;
}

}  // namespace foldkit
