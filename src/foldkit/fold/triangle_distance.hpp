// Hand-written narrow phase for the path checks (the hot loop): triangle-triangle distance and
// intersection in 3D. CGAL's exact predicates are the oracle in tests/fold.
#pragma once

#include <array>

#include "foldkit/geometry/vec.hpp"

namespace foldkit {

using Triangle3 = std::array<Vec3, 3>;

// Does the closed segment pq meet the closed triangle t? (Non-robust near degeneracy: callers
// that need soundness use triangle_distance with an error margin.)
bool segment_intersects_triangle(Vec3 p, Vec3 q, const Triangle3& t);

// True when the two closed triangles share a point.
bool triangles_intersect(const Triangle3& a, const Triangle3& b);

// Euclidean distance between two closed triangles (0 when they intersect).
double triangle_distance(const Triangle3& a, const Triangle3& b);
// The same by brute force (an intersection test, then all 6 corner-face and 9 edge-edge
// distances): slower, kept as the fast one's reference in tests.
double triangle_distance_reference(const Triangle3& a, const Triangle3& b);

// Closest-point helpers (Ericson, Real-Time Collision Detection, 5.1.5 and 5.1.9).
double point_triangle_squared_distance(Vec3 p, const Triangle3& t);
double segment_segment_squared_distance(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2);

// The triangle moved inwards by `offset` on every side; a triangle whose inradius is not larger
// than `offset` is shrunk by a quarter of its inradius instead.
Triangle3 shrink_triangle(const Triangle3& t, double offset);

}  // namespace foldkit
