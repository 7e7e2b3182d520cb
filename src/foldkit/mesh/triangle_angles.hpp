// Corner angles as papercraft sees them: the smallest corner angle (slivers are hard to cut,
// crease and glue), used by the simplifier's sliver veto, the sliver flips and prepare_model's
// report; and the angular defect of each vertex (how far its corners are from a flat full
// turn), used by the unfolders: saddles need two cuts (learn/local_overlaps), and a cut tree's
// leaf opens only as wide as its defect (unfold/slit_leaves).
#pragma once

#include <vector>

#include "foldkit/geometry/vec.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

// Smallest corner angle of triangle (a, b, c) in degrees; 0 when an edge has no length.
double smallest_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c);

// Smallest corner angle over every face of `mesh` in degrees (180 for a mesh without faces).
double min_angle_deg(const TriangleMesh& mesh);

// Angular defect of every vertex (rad): 2 pi minus the sum of its corner angles. Positive at
// convex corners, 0 where the surface is flat, negative at saddles.
std::vector<double> vertex_defects(const TriangleMesh& mesh);

}  // namespace foldkit
