// Whether a point lies inside a closed surface, from the surface's generalised winding number
// (Jacobson et al., "Robust Inside-Outside Segmentation using Generalized Winding Numbers",
// SIGGRAPH 2013): the solid angle the triangles span around the point over 4 pi. It is about 1
// inside an outward shell and 0 outside, and it degrades gracefully on the surfaces real files
// carry (small gaps, self-intersections), where a ray-parity test flips at every defect.
#pragma once

#include "foldkit/geometry/vec.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

// Sum over the faces of their signed solid angle around p, over 4 pi (O(faces); p on the
// surface gives a value between 0 and 1).
double winding_number(const TriangleMesh& surface, Vec3 p);

}  // namespace foldkit
