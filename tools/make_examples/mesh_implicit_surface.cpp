#include "mesh_implicit_surface.hpp"

#include "marching_tetrahedra.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace foldkit::examples {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

TriangleMesh to_triangle_mesh(const SurfaceMesh& sm) {
  TriangleMesh out;
  std::vector<int> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  for (auto v : sm.vertices()) {
    index[v.idx()] = static_cast<int>(out.vertices.size());
    const Point& p = sm.point(v);
    out.vertices.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : sm.faces()) {
    Face face{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (k == 3) throw std::runtime_error("non-triangular face after remeshing");
      face[k++] = index[v.idx()];
    }
    out.faces.push_back(face);
  }
  return out;
}

}  // namespace

double min_triangle_angle_deg(const TriangleMesh& mesh) {
  double worst = 180;
  for (const Face& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = mesh.vertices[f[k]], b = mesh.vertices[f[(k + 1) % 3]], c = mesh.vertices[f[(k + 2) % 3]];
      const double cosang = dot(normalized(b - a), normalized(c - a));
      worst = std::min(worst, std::acos(std::clamp(cosang, -1.0, 1.0)) * 180.0 / M_PI);
    }
  return worst;
}

ImplicitMeshResult mesh_implicit_surface(const SignedDistance& distance, Vec3 inside_point, double bounding_radius_mm,
                                         const ImplicitMeshOptions& options) {
  if (!(distance(inside_point) < 0)) throw std::runtime_error("the seed point is not inside the shape");
  const TriangleMesh sampled =
      marching_tetrahedra(distance, inside_point, bounding_radius_mm, MarchingOptions{options.fine_spacing_mm});
  SurfaceMesh fine;
  for (const Vec3& p : sampled.vertices) fine.add_vertex(Point(p.x, p.y, p.z));
  for (const Face& f : sampled.faces)
    if (fine.add_face(SurfaceMesh::Vertex_index(f[0]), SurfaceMesh::Vertex_index(f[1]),
                      SurfaceMesh::Vertex_index(f[2])) == SurfaceMesh::null_face())
      throw std::runtime_error("the fine sampling is not a 2-manifold");
  // Tiny separate blobs (where a bump pinches off) are not part of the organ.
  PMP::keep_largest_connected_components(fine, 1);
  fine.collect_garbage();
  if (fine.is_empty() || !CGAL::is_closed(fine)) throw std::runtime_error("the fine sampling is not a closed surface");

  ImplicitMeshResult result;
  result.fine_faces = static_cast<int>(fine.number_of_faces());

  // Equilateral triangles of side L cover sqrt(3)/4 L^2 each; remeshing lands near but not
  // on the count, so correct L from the count obtained until it is within tolerance.
  const double area = PMP::area(fine);
  double length = std::sqrt(area / (std::sqrt(3.0) / 4.0 * options.target_faces));
  SurfaceMesh best;
  int best_error = -1;
  double best_length = length;
  for (int attempt = 0; attempt < 8; ++attempt) {
    SurfaceMesh coarse = fine;
    PMP::isotropic_remeshing(faces(coarse), length, coarse,
                             CGAL::parameters::number_of_iterations(options.remesh_iterations));
    coarse.collect_garbage();
    const int count = static_cast<int>(coarse.number_of_faces());
    const int error = std::abs(count - options.target_faces);
    if (best_error < 0 || error < best_error) {
      best = coarse;
      best_error = error;
      best_length = length;
    }
    if (error <= options.face_tolerance * options.target_faces) break;
    length *= std::sqrt(static_cast<double>(count) / options.target_faces);
  }
  if (!CGAL::is_closed(best) || !CGAL::is_triangle_mesh(best))
    throw std::runtime_error("remeshing did not keep a closed triangle mesh");
  if (!PMP::is_outward_oriented(best)) PMP::reverse_face_orientations(best);

  result.edge_length_mm = best_length;
  result.self_intersects = PMP::does_self_intersect(best);
  const long euler = static_cast<long>(best.number_of_vertices()) - static_cast<long>(best.number_of_edges()) +
                     static_cast<long>(best.number_of_faces());
  result.genus = static_cast<int>((2 - euler) / 2);
  result.mesh = to_triangle_mesh(best);
  result.min_angle_deg = min_triangle_angle_deg(result.mesh);
  return result;
}

}  // namespace foldkit::examples
