#include "foldkit/mesh/shape_distance.hpp"

#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>

namespace foldkit {

namespace {

using K = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

// A face-vertex copy; faces CGAL's halfedge structure refuses (non-manifold input) are added as
// separate triangles, which changes nothing for distances.
SurfaceMesh to_surface_mesh(const TriangleMesh& in) {
  SurfaceMesh m;
  std::vector<SurfaceMesh::Vertex_index> vh;
  vh.reserve(in.vertices.size());
  for (const Vec3& p : in.vertices) vh.push_back(m.add_vertex(K::Point_3(p.x, p.y, p.z)));
  for (const Face& t : in.faces) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    if (m.add_face(vh[t[0]], vh[t[1]], vh[t[2]]) != SurfaceMesh::null_face()) continue;
    const auto a = m.add_vertex(m.point(vh[t[0]])), b = m.add_vertex(m.point(vh[t[1]])),
               c = m.add_vertex(m.point(vh[t[2]]));
    m.add_face(a, b, c);
  }
  return m;
}

double area(const SurfaceMesh& m) { return m.number_of_faces() ? PMP::area(m) : 0.0; }

double one_sided(const SurfaceMesh& from, const SurfaceMesh& to, const ShapeDistanceOptions& o) {
  const double a = area(from);
  if (!(a > 0) || to.number_of_faces() == 0) return 0;
  return PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
      from, to,
      PMP::parameters::number_of_points_per_area_unit(std::max(1, o.samples) / a)
          .random_seed(o.seed)
          .do_sample_vertices(true)
          .do_sample_edges(false));
}

}  // namespace

ShapeDistance shape_distance(const TriangleMesh& result, const TriangleMesh& reference,
                             const ShapeDistanceOptions& options) {
  ShapeDistance d;
  if (reference.vertices.empty() || result.vertices.empty()) return d;
  Vec3 lo = reference.vertices[0], hi = lo;
  for (const Vec3& p : reference.vertices) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  d.diagonal_mm = norm(hi - lo);
  if (!(d.diagonal_mm > 0)) return d;
  const SurfaceMesh r = to_surface_mesh(result), ref = to_surface_mesh(reference);
  d.to_reference = one_sided(r, ref, options) / d.diagonal_mm;
  d.from_reference = one_sided(ref, r, options) / d.diagonal_mm;
  d.symmetric = std::max(d.to_reference, d.from_reference);
  return d;
}

}  // namespace foldkit
