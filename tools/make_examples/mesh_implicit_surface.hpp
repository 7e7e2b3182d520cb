// Turns an implicit shape into a papercraft-sized closed triangle mesh: marching tetrahedra
// sample the zero set finely, then CGAL's isotropic remeshing rebuilds it at
// the edge length that gives the target face count, which yields near-equilateral triangles
// (good for folding paper) while staying on the fine surface.
#pragma once

#include "foldkit/mesh/triangle_mesh.hpp"
#include "signed_distance.hpp"

namespace foldkit::examples {

struct ImplicitMeshOptions {
  int target_faces = 220;        // papercraft size
  double face_tolerance = 0.08;  // accept counts within +-8% of the target
  double fine_spacing_mm = 2.0;  // grid step of the fine sampling
  int remesh_iterations = 8;     // isotropic remeshing rounds per attempt
};

struct ImplicitMeshResult {
  TriangleMesh mesh;          // closed, 2-manifold, outward (CCW from outside)
  int fine_faces = 0;         // faces of the fine sampling
  double edge_length_mm = 0;  // remeshing target edge length used
  double min_angle_deg = 0;   // smallest triangle angle
  int genus = -1;
  bool self_intersects = false;
};

// Throws std::runtime_error when the shape does not mesh to a closed manifold.
ImplicitMeshResult mesh_implicit_surface(const SignedDistance& distance, Vec3 inside_point, double bounding_radius_mm,
                                         const ImplicitMeshOptions& options);

// Smallest interior angle (degrees) over all triangles.
double min_triangle_angle_deg(const TriangleMesh& mesh);

}  // namespace foldkit::examples
