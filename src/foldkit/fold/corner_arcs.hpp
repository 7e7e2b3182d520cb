// Great-circle arcs on the unit sphere round a net vertex: the wedge test of faces that share
// a vertex compares the arcs their corners span (docs/foldability.md). Shared by the path
// certifier and the hinge-space segment certifier.
#pragma once

#include "foldkit/fold/triangle_distance.hpp"

namespace foldkit {

// Angle between unit vectors, robust for small angles.
double angle_between(Vec3 u, Vec3 v);
// Angular distance from unit vector p to the great-circle arc u->w (arc shorter than pi).
double point_arc_distance(Vec3 p, Vec3 u, Vec3 w);
// Is x on the arc u->w whose plane normal is n = u x w?
bool on_arc(Vec3 x, Vec3 u, Vec3 w, Vec3 n);
// Do the arcs cross? 1 yes, 0 no, -1 undecided (nearly co-circular: use arc_gap).
int arcs_cross(Vec3 u1, Vec3 w1, Vec3 u2, Vec3 w2);
// Angular gap between two arcs shorter than pi (0 when they cross).
double arc_gap(Vec3 u1, Vec3 w1, Vec3 u2, Vec3 w2);
// Rotate unit vector u towards unit vector w by angle eps (along their great circle).
Vec3 towards(Vec3 u, Vec3 w, double eps);
// The corner arc of a triangle at its corner k, shortened by eps at both ends (at most a
// quarter of its length).
void corner_arc(const Triangle3& t, int k, double eps, Vec3& u, Vec3& w);

}  // namespace foldkit
