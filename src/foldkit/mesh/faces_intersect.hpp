// Whether two triangles of one mesh really intersect: more than the vertices or the edge they
// share. Exact predicates (CGAL's Epick kernel on the doubles as stored), the same case split
// as CGAL's Polygon_mesh_processing::self_intersections, but by vertex index, so it also works
// on a triangle soup and on faces a simplification is about to create.
#pragma once

#include <array>

#include "foldkit/geometry/vec.hpp"

namespace foldkit {

struct IndexedTriangle {
  std::array<int, 3> v;   // vertex indices (equal index = shared vertex)
  std::array<Vec3, 3> p;  // positions
};

// True when the triangles overlap beyond a shared vertex or shared edge; two faces on the same
// three vertices, or a degenerate (collinear) triangle, count as intersecting.
bool faces_intersect(const IndexedTriangle& a, const IndexedTriangle& b);

// True when the triangle's three points are collinear (exactly).
bool is_degenerate_triangle(const std::array<Vec3, 3>& p);

}  // namespace foldkit
