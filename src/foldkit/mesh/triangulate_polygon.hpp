// Splitting one planar-ish polygon face (as read from OBJ/OFF/PLY) into triangles.
#pragma once

#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

// Ear clipping in the polygon's best-fit plane (Newell normal), so concave faces come out right;
// falls back to a fan when the polygon is too degenerate to clip. `corners` index `vertices`.
// Triangles keep the polygon's winding.
std::vector<Face> triangulate_polygon(const std::vector<Vec3>& vertices, const std::vector<int>& corners);

}  // namespace foldkit
