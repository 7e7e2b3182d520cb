// Packing the pieces of a net (faces, glue tabs) and the glue strips onto the fewest pages:
// first-fit decreasing by area, each item tried at a few rotations over a grid of positions,
// top-left first; the non-overlap test is exact (CGAL orientation predicates) on convex
// polygons, with every polygon of the item being placed grown by the blade gap first.
#pragma once

#include <vector>

#include "foldkit/geometry/vec.hpp"

namespace foldkit {

// One thing to place: convex polygons (any orientation) in its own frame (mm, y down).
struct PackItem {
  std::vector<std::vector<Vec2>> polygons;
  bool own_page = false;  // starts a new page and takes no other own_page item on it
};

struct PackOptions {
  double width = 0, height = 0;   // the region items go in: [0, width] x [0, height]
  double gap_mm = 2;              // at least this much paper between two items
  double rotation_step_deg = 30;  // rotations tried (0 first, then steps over [0, 360))
  double grid_mm = 1.5;           // step of the candidate positions
  bool centre = true;             // centre each page's items (their joint box) in the region
};

// Where an item goes: a page point is rotate(p, rotation_deg) + offset, rotate taking +x
// towards +y (clockwise on paper, y down).
struct PackPlacement {
  int page = -1;
  double rotation_deg = 0;
  Vec2 offset;
};

struct PackResult {
  std::vector<PackPlacement> placements;  // one per item, in the input order
  int pages = 0;
  int lower_bound = 0;  // ceil(sum of item areas / region area): no packing uses fewer pages
  double fill = 0;      // sum of item areas / (pages x region area)
};

// Throws UsageError when an item does not fit the region at any rotation tried.
PackResult pack_items(const std::vector<PackItem>& items, const PackOptions& options);

// `p` rotated by `deg` (from +x towards +y).
Vec2 rotate_deg(Vec2 p, double deg);

// The convex hull of the octagons of circumradius d / cos(22.5 deg) around every corner of a
// convex polygon: a convex polygon containing every point within `d` of it.
std::vector<Vec2> grow_convex(const std::vector<Vec2>& poly, double d);

}  // namespace foldkit
