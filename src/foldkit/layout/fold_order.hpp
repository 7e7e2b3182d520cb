// The order in which to glue the seams: start near the root face and let every next seam close
// beside one already closed, so the model zips up rather than being glued in scattered spots.
#pragma once

#include <array>
#include <vector>

namespace foldkit {

// Depth of every face in the forest given by `parent` (-1 at roots): 0 at roots.
std::vector<int> tree_depth(const std::vector<int>& parent);

struct SeamForOrder {
  std::array<int, 2> faces;     // the faces on either side
  std::array<int, 2> vertices;  // mesh vertices of the edge
};

// Returns the seam indices in glue order. Greedy: the first seam is the one whose faces are
// nearest the roots (smallest depth sum); each next one is, among the seams sharing a mesh
// vertex with a closed seam, the one with the smallest depth sum; only when none is adjacent,
// the smallest overall. Ties go to the lower seam index, so the order is deterministic.
std::vector<int> glue_order(const std::vector<SeamForOrder>& seams, const std::vector<int>& depth);

}  // namespace foldkit
