// Meshes made in code for benchmarks and tests: icospheres, subdivided boxes, L-shaped prisms.
#pragma once

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

// Icosahedron subdivided `levels` times and projected on a sphere: 20 * 4^levels faces.
TriangleMesh make_icosphere(int levels, double radius_mm = 50);

// Box of the given size, each side a grid of n x n squares split into 2 triangles
// (12 n^2 faces; n = 2 gives the 48-face box of the benchmarks).
TriangleMesh make_grid_box(int n, double sx = 60, double sy = 40, double sz = 30);

}  // namespace foldkit
