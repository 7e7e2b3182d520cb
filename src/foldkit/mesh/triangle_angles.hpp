// Triangle quality as papercraft sees it: the smallest corner angle (slivers are hard to cut,
// crease and glue). Used by the simplifier's sliver veto, the sliver flips and prepare_model's
// report.
#pragma once

#include "foldkit/geometry/vec.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

// Smallest corner angle of triangle (a, b, c) in degrees; 0 when an edge has no length.
double smallest_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c);

// Smallest corner angle over every face of `mesh` in degrees (180 for a mesh without faces).
double min_angle_deg(const TriangleMesh& mesh);

}  // namespace foldkit
