// The outline of one piece of a net: its boundary sides (cut-edge sides) in walking order.
#pragma once

#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"

namespace foldkit {

// Edge k of `face`, from its corner k to corner k+1.
struct BoundarySide {
  int face = -1;
  int k = -1;
};

// Walks the boundary of the piece containing `start_face`, where `crease[e]` says which mesh
// edges join faces of the piece. The walk keeps the piece on its left in the net's own
// (counter-clockwise, y up) frame. A piece is a tree of triangles, so its boundary is one loop.
std::vector<BoundarySide> piece_boundary(const MeshTopology& topo, const std::vector<bool>& crease, int start_face);

}  // namespace foldkit
