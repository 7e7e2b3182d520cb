// Overlap of the flat layout, decided with CGAL's exact orientation predicate: two faces
// overlap when their interiors intersect. Touching (shared creases, shared corners, an edge
// resting on an edge) does not count.
#pragma once

#include <utility>
#include <vector>

#include "foldkit/net/net.hpp"

namespace foldkit {

struct FlatOverlapOptions {
  // Each flat triangle is first shrunk towards its incentre by this fraction of the layout's
  // size, so that corners which coincide only up to rounding (a fan of faces around a flat
  // vertex) do not count as overlapping. 0 tests the triangles exactly as stored.
  double shrink_relative = 1e-9;
  int max_pairs = 1 << 20;  // stop collecting after this many overlapping pairs
};

// Overlapping face pairs (a < b) within each piece, sorted.
std::vector<std::pair<int, int>> flat_overlaps(const Net& net, const FlatOverlapOptions& options = {});

// The overlapping pairs (a < b, sorted) between the faces with side[f] == 0 and those with
// side[f] == 1; faces with any other side are left out. For a search move (issue 19): an edge
// swap moves one side of a piece rigidly in the flat layout too, so the pairs within a side
// overlap exactly as before, and only the pairs across need a test. Same tests, same shrink
// (from the whole layout's size) as flat_overlaps.
std::vector<std::pair<int, int>> flat_overlaps_across(const Net& net, const std::vector<int>& side,
                                                      const FlatOverlapOptions& options = {});
// The same on a flat layout alone (one triangle per face), without a net built around it.
std::vector<std::pair<int, int>> flat_overlaps_across(const std::vector<FlatTriangle>& flat,
                                                      const std::vector<int>& side,
                                                      const FlatOverlapOptions& options = {});

// Exact test on two counter-clockwise triangles: do their interiors intersect?
bool flat_triangles_overlap(const FlatTriangle& a, const FlatTriangle& b);

// A triangle moved inwards by `offset` on every side (towards its incentre); a triangle whose
// inradius is not larger than `offset` is shrunk to a quarter of its inradius instead.
FlatTriangle shrink_flat_triangle(const FlatTriangle& t, double offset);

}  // namespace foldkit
