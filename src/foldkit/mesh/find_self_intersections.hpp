// Pairs of faces of a mesh that cross each other (more than a shared vertex or edge), found with
// exact predicates. Works on any triangle mesh, open, non-manifold or a soup: `info` reports it
// for every model, and every stage that folds a mesh refuses one that intersects itself (no
// net can fold into it).
#pragma once

#include <array>
#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

struct SelfIntersections {
  long long pairs = 0;                    // crossing face pairs (counted up to max_pairs)
  bool count_capped = false;              // stopped counting at max_pairs
  std::vector<std::array<int, 2>> first;  // the first few pairs (face indices, lower first)
};

struct SelfIntersectionOptions {
  long long max_pairs = 1'000'000;  // stop counting here (a badly broken scan can have millions)
  int examples = 5;                 // how many pairs to keep in `first`
};

SelfIntersections find_self_intersections(const TriangleMesh& mesh, const SelfIntersectionOptions& options = {});

// "3 pairs of faces cross (faces 12 and 40, 13 and 40, ...)" for messages.
std::string describe_self_intersections(const SelfIntersections& s);

}  // namespace foldkit
