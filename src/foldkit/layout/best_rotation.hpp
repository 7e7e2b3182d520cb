// Rotating a flat piece for the best fit on a page: the bounding box of the piece's convex hull
// is measured at every `step_deg` rotation in [0, 180) (180 degrees more gives the same box).
#pragma once

#include <vector>

#include "foldkit/geometry/vec.hpp"

namespace foldkit {

struct RotationFit {
  double angle_deg = 0;          // counter-clockwise rotation (y up) applied to the points
  double width = 0, height = 0;  // bounding box of the rotated points (at the given scale)
  double scale = 1;              // the scale the box was measured at
  bool fits = false;             // the box fits the target box
};

// Convex hull (CGAL) of the points, counter-clockwise; what every fit below measures.
std::vector<Vec2> convex_hull_points(const std::vector<Vec2>& points);

// Bounding box size of `points` scaled by `scale` and rotated by `angle_deg`.
RotationFit rotated_box(const std::vector<Vec2>& points, double angle_deg, double scale = 1);

// The rotation giving the largest scale at which the points fit a box_w x box_h box; `scale` of
// the result is that scale (fits is true).
RotationFit max_scale_rotation(const std::vector<Vec2>& points, double box_w, double box_h, double step_deg = 5);

// At a fixed scale: among the rotations at which the points fit the box, the one with the
// smallest bounding-box area (ties: the smallest angle). When none fits, the smallest-area
// rotation with fits = false.
RotationFit fit_rotation(const std::vector<Vec2>& points, double scale, double box_w, double box_h,
                         double step_deg = 5);

}  // namespace foldkit
