// The two sides of a search move (issue 19). An edge swap removes one crease of a tree and adds
// another: the creases both trees share split the changed piece into the side that keeps the
// root and the subtree hanging from the new crease, and each side keeps its shape in the flat
// layout (it is laid out along the same creases), only the subtree moves rigidly relative to
// the rest. So a check of the new net need only test pairs across the two sides.
#pragma once

#include <vector>

namespace foldkit {

// Per face of `after` (parent per face, -1 at roots): 0 on the root's side of the changed piece,
// 1 in the subtree below the one crease `after` has and `before` has not, -1 in every other
// piece. Empty unless the two trees (same roots) differ by exactly one such swap.
std::vector<int> swap_sides(const std::vector<int>& before, const std::vector<int>& after);

}  // namespace foldkit
