// A deterministic fine sampling of an implicit surface: marching tetrahedra on a regular grid
// (each cube split into the six Kuhn tetrahedra around its main diagonal). The zero set of the
// piecewise-linear interpolant on a triangulation is always a closed 2-manifold, with no
// ambiguous cases as in marching cubes. CGAL's Delaunay surface mesher gives nicer triangles,
// but its output depends on memory addresses (it orders facets by handle), so it did not
// regenerate identically from run to run; the triangles here are remeshed afterwards anyway.
#pragma once

#include "foldkit/mesh/triangle_mesh.hpp"
#include "signed_distance.hpp"

namespace foldkit::examples {

struct MarchingOptions {
  double spacing_mm = 1.5;  // grid step
};

// Samples `distance` on a grid covering the cube of half-size `half_extent_mm` around `centre`.
// Faces are counter-clockwise seen from the positive (outside) side. The shape must not touch
// the cube's boundary.
TriangleMesh marching_tetrahedra(const SignedDistance& distance, Vec3 centre, double half_extent_mm,
                                 const MarchingOptions& options = {});

}  // namespace foldkit::examples
