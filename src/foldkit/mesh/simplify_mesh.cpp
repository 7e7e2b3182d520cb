// Edge-collapse decimation with CGAL's Surface_mesh_simplification and the Lindstrom-Turk
// cost and placement (a quadric-type error that also preserves volume and boundary), see
// docs/mesh-input.md for why this rather than OpenMesh's Decimater. CGAL's collapse checks the
// link condition, so the mesh stays a closed 2-manifold; our filter vetoes collapses that turn a
// face normal too far (no flips) or create a triangle angle below the limit (no slivers). When
// those vetoes stop the decimation above the target, the limits are relaxed step by step:
// reaching a papercraft-sized face count matters more than the last degree.
#include "foldkit/mesh/simplify_mesh.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <cmath>

#include "foldkit/error.hpp"
#include "foldkit/mesh/carry_face_attributes.hpp"
#include "foldkit/mesh/collapse_guard.hpp"
#include "foldkit/mesh/find_self_intersections.hpp"
#include "foldkit/mesh/flip_slivers.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/triangle_angles.hpp"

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

struct Limits {
  double min_angle_deg;       // no triangle around the new vertex may have a smaller angle
  double max_normal_dev_deg;  // a collapse may turn a face normal at most this much
};

// CGAL edge-collapse filter: sees the placement before the collapse is done and can veto it.
class QualityFilter {
 public:
  QualityFilter(Limits lim, detail::CollapseGuard<SurfaceMesh>* guard)
      : min_angle_(lim.min_angle_deg), cos_max_dev_(std::cos(lim.max_normal_dev_deg * M_PI / 180.0)), guard_(guard) {}

  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile,
                                                      boost::optional<typename Profile::Point> op) const {
    if (!op) return op;
    const auto& vpm = profile.vertex_point_map();
    auto vec = [](const K::Point_3& p) { return Vec3{p.x(), p.y(), p.z()}; };
    const Vec3 q2 = vec(*op);
    auto it = profile.triangles().begin();
    // The first triangles are the ones the collapse removes.
    const std::size_t removed = (profile.left_face_exists() ? 1 : 0) + (profile.right_face_exists() ? 1 : 0);
    std::advance(it, removed);
    for (; it != profile.triangles().end(); ++it) {
      // v1 is the vertex that moves to the placement.
      const Vec3 p = vec(get(vpm, it->v0)), q = vec(get(vpm, it->v1)), r = vec(get(vpm, it->v2));
      const Vec3 n1 = cross(q - p, r - p), n2 = cross(q2 - p, r - p);
      const double l1 = norm(n1), l2 = norm(n2);
      if (!(l2 > 0)) return boost::none;
      if (l1 > 0 && dot(n1, n2) < cos_max_dev_ * l1 * l2) return boost::none;
      if (min_angle_ > 0 && smallest_angle_deg(p, q2, r) < min_angle_) return boost::none;
    }
    // Last, as the dearest test: no new triangle may cross another face.
    if (!guard_->collapse_is_embedded(profile.triangles(), removed, profile.v0(), profile.v1(), *op))
      return boost::none;
    return op;
  }

 private:
  double min_angle_, cos_max_dev_;
  detail::CollapseGuard<SurfaceMesh>* guard_;
};

// Tells the guard where the surviving vertex went.
struct GuardVisitor : SMS::Edge_collapse_visitor_base<SurfaceMesh> {
  detail::CollapseGuard<SurfaceMesh>* guard;
  explicit GuardVisitor(detail::CollapseGuard<SurfaceMesh>* g) : guard(g) {}
  void OnCollapsed(const Profile& profile, const vertex_descriptor& v) {
    guard->collapsed(v, (profile.left_face_exists() ? 1 : 0) + (profile.right_face_exists() ? 1 : 0));
  }
};

TriangleMesh decimate(const TriangleMesh& in, int target, const Limits& lim) {
  SurfaceMesh m = to_surface_mesh(in);
  // Closed triangle mesh: E = 3F/2, and each collapse removes 3 edges and 2 faces. The predicate
  // stops once fewer than `threshold` edges remain, i.e. exactly at the target's edge count.
  const std::size_t target_edges = static_cast<std::size_t>(target) * 3 / 2;
  SMS::Count_stop_predicate<SurfaceMesh> stop(target_edges + 1);
  detail::CollapseGuard<SurfaceMesh> guard(m);
  SMS::edge_collapse(m, stop,
                     CGAL::parameters::get_cost(SMS::LindstromTurk_cost<SurfaceMesh>())
                         .get_placement(SMS::LindstromTurk_placement<SurfaceMesh>())
                         .filter(QualityFilter(lim, &guard))
                         .visitor(GuardVisitor(&guard)));
  return from_surface_mesh(m);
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
  // Every collapse keeps the mesh embedded only if it starts embedded.
  if (const SelfIntersections si = find_self_intersections(mesh); si.pairs > 0)
    throw InputError(mesh.name, "cannot simplify: the mesh intersects itself, " + describe_self_intersections(si) +
                                    "; wrap it first (repair mode wrap)");
  const double a = std::max(0.0, std::min(options.min_angle_deg, 59.0));
  // From strict to permissive; the last keeps only the flip veto.
  const std::vector<Limits> schedule = {{a, 45}, {a, 75}, {a * 0.6, 90}, {a * 0.3, 120}, {0, 150}};
  // Each step goes on from where the stricter one stalled, so the relaxed limits only apply to
  // the collapses the strict ones could not do.
  TriangleMesh best = mesh;
  best.face_colors.clear();
  best.source_face.clear();
  for (std::size_t i = 0; i < schedule.size() && best.num_faces() > options.target_faces; ++i) {
    report(progress, "simplify", static_cast<double>(i) / schedule.size(),
           "min angle " + std::to_string(static_cast<int>(schedule[i].min_angle_deg)) + " deg, normal change " +
               std::to_string(static_cast<int>(schedule[i].max_normal_dev_deg)) + " deg");
    TriangleMesh candidate = decimate(best, options.target_faces, schedule[i]);
    const MeshReport r = analyze_mesh(candidate);
    if (!r.closed_manifold) continue;  // never hand on a broken mesh
    // The guard makes this impossible; checked anyway, exactly, on the result as returned.
    if (find_self_intersections(candidate).pairs > 0) continue;
    if (candidate.num_faces() < best.num_faces()) best = std::move(candidate);
  }
  // Slivers the relaxed steps left where the surface is flat become fair triangles.
  if (best.num_faces() < mesh.num_faces()) flip_slivers(best);
  report(progress, "simplify", 1.0, std::to_string(best.num_faces()) + " faces");

  const CarriedAttributes carried = carry_face_attributes(mesh, best);
  result.textured_faces = carried.textured_faces;
  result.texture_dropped_faces = carried.texture_dropped_faces;
  result.min_angle_deg = min_angle_deg(best);
  result.reached_target = best.num_faces() <= options.target_faces;
  if (options.measure_shape_error) result.shape_error = shape_distance(best, mesh, options.shape_error_options);
  result.mesh = std::move(best);
  return result;
}

}  // namespace foldkit
