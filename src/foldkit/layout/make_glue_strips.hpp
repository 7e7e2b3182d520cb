// Step 5b of layout_net: a glue strip for every seam still without a tab, a separate small
// piece whose two halves are tabs glued under the seam's two faces, its fold line on the seam
// (docs/layout.md). Each strip is made in a frame of its own (the fold from (0, 0) to (len, 0),
// y down); packing then moves it onto a page.
#pragma once

#include <vector>

#include "foldkit/layout/layout_net.hpp"
#include "foldkit/mesh/mesh_topology.hpp"

namespace foldkit {

// Fills result.strips, each untabbed seam's strip and result.glue_strips (nothing with
// options.glue_strips off or no tabs at all). Returns, per strip, the apex of each half in the
// strip's frame: where the labels on that half lean towards.
std::vector<std::vector<Vec2>> make_glue_strips(const Net& net, const MeshTopology& topo, const LayoutOptions& options,
                                                LayoutResult& result);

}  // namespace foldkit
