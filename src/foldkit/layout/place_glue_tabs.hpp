// Step 5 of layout_net: a glue tab for each seam of the laid-out net, where one fits. Tabs are
// placed greedily in glue order, each checked exactly against every face and every tab already
// on its piece (pieces are packed apart later, with a gap), on the side of the seam that allows
// the taller tab first; then a repair pass moves an earlier tab out of the way of a seam left
// without one. Works in the pieces' own frames (LayoutResult::face_points before packing).
#pragma once

#include <array>
#include <vector>

#include "foldkit/layout/layout_net.hpp"
#include "foldkit/mesh/mesh_topology.hpp"

namespace foldkit {

// One side of a seam: the face whose edge would carry the tab, and the room there.
struct SeamSide {
  int face = -1, k = -1, other = -1;  // the face, its local edge index, the face across the seam
  double angle_a = 0, angle_b = 0;    // largest side angles of a tab (rad), at the edge's two ends
  double max_h = 0;                   // tallest tab at those angles (mm), at most the tab width
  double region_a = 0, region_b = 0;  // angles of the glue region (tab_corner_fraction of the corners)
};

// Both sides of every seam of `result` (by seam index), the side that allows the taller tab first.
std::vector<std::array<SeamSide, 2>> seam_sides(const Net& net, const MeshTopology& topo, const LayoutOptions& options,
                                                const LayoutResult& result);

// Fills result.tabs and each seam's tab and tab_on_face; counts tabs_moved and tabs_reduced.
void place_glue_tabs(const std::vector<std::array<SeamSide, 2>>& sides, const LayoutOptions& options,
                     LayoutResult& result);

}  // namespace foldkit
