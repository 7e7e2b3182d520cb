// Glue tab geometry and the exact 2D overlap test that keeps tabs off the faces and off each
// other. A tab is a trapezoid on a cut edge a-b, pointing away from its own face; its side
// angles stay below those of the face it is glued under, so that it hides inside that face.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "foldkit/geometry/vec.hpp"

namespace foldkit {

// Steepest side angle (rad, from the edge) of a tab or a glue strip's half on a short seam,
// where one at LayoutOptions::tab_max_angle_deg would be lower than the smallest tab worth
// printing (still within the glue region of the face it goes under). A 45-degree trapezoid on
// a 1.6 mm edge is 0.7 mm tall; at 80 degrees it is a 1.6 mm wide strip up to the full height.
constexpr double kShortSeamSideAngle = 80 * M_PI / 180;

// Corner angle (rad) at corner `i` of triangle t.
double corner_angle(const std::array<Vec2, 3>& t, int i);

// Largest tab height on an edge of length `edge_len` with side angles (rad, from the edge)
// angle_a and angle_b such that the outer side keeps `min_top_fraction` of the edge length.
double max_tab_height(double edge_len, double angle_a, double angle_b, double min_top_fraction = 0.15);

// The trapezoid {a, top near a, top near b, b} on edge a-b, on the side away from `inside`
// (a point of the tab's own face), `height` tall, with side angles angle_a / angle_b (rad).
std::array<Vec2, 4> tab_trapezoid(Vec2 a, Vec2 b, Vec2 inside, double height, double angle_a, double angle_b);

// The trapezoid {base start, top near a, top near b, base end} on the part [s0, s1] (fractions
// from a to b) of edge a-b, away from `inside`, `height` tall, both sides at `side_angle` (rad).
// A shorter tab fits where the net leaves room along only part of an edge.
std::array<Vec2, 4> partial_tab(Vec2 a, Vec2 b, Vec2 inside, double s0, double s1, double height, double side_angle);

// Whether `q` lies in the triangle over edge a-b on the side away from `inside` whose angles
// at a and b are alpha_a and alpha_b (rad): the part of the face a tab is glued under that the
// tab may cover.
bool inside_glue_region(Vec2 a, Vec2 b, Vec2 inside, Vec2 q, double alpha_a, double alpha_b);

// Exact test (CGAL orientation predicates on the given double coordinates) whether the
// interiors of two convex polygons overlap. Touching along an edge or at a point is not an
// overlap. Either orientation is accepted; polygons need at least three corners.
bool convex_interiors_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

// The convex polygon with every edge moved inwards by `d` (d small against the polygon).
// Used to ignore the sub-micron mismatch of corners that the net shares between faces.
std::vector<Vec2> inset_convex(const std::vector<Vec2>& poly, double d);

}  // namespace foldkit

namespace foldkit {

// A glue strip for a seam that takes no tab: a separate small piece glued under both faces of
// the seam, its fold line on the seam. In its own frame the fold runs from (0, 0) to (len, 0);
// the half glued under the first face lies at y < 0 with side angles angle0_a (at x = 0) and
// angle0_b, the other half at y > 0 with angle1_a and angle1_b; each half is a tab under its
// face (height at most max_height, the top keeping 15 % of the edge). Convex, counter-clockwise
// in a y-up frame: (0,0), the two corners of the y < 0 half, (len,0), the two of the y > 0 half.
struct StripShape {
  std::vector<Vec2> outline;
  double height0 = 0, height1 = 0;
};
StripShape glue_strip_shape(double len, double angle0_a, double angle0_b, double angle1_a, double angle1_b,
                            double max_height);

}  // namespace foldkit
