// Step 7 of layout_net: the printed pages of a packed layout. Each page gets, for its pieces,
// the cut outline with the glue tabs, the creases by kind (numbered by step for a planned net)
// and a label per seam side (with the glue order number and, when the other side is on another
// page, where it is); for its glue strips, their outline, fold line and labels; and a title.
#pragma once

#include <optional>
#include <vector>

#include "foldkit/layout/layout_net.hpp"
#include "foldkit/mesh/mesh_topology.hpp"

namespace foldkit {

struct PageInputs {
  const Net& net;
  const MeshTopology& topo;
  const std::vector<bool>& crease;                   // by mesh edge: a crease of the laid-out forest
  const std::vector<std::vector<Vec2>>& strip_apex;  // per glue strip, the apex of each half (page mm)
  const std::vector<int>& fold_steps;                // planned_fold_steps(net), may be empty
  const std::optional<RegistrationMarks>& marks;
};

// Appends result.pages (`pages` of them) and counts result.labels_not_fitting.
void assemble_pages(const PageInputs& in, int pages, const LayoutOptions& options, LayoutResult& result);

}  // namespace foldkit
