// Spanning forest of the dual graph -> net: crease/cut edges, signed fold angles, and the flat
// layout obtained by unfolding every face into its piece root's plane along the tree.
#pragma once

#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

// `parent[f]` is the parent face of f (-1 for the root of each piece); parent[f] must be a
// dual-graph neighbour of f and the parent links must form a forest. Throws InputError when
// they do not. Each piece's root lies with its own 3D shape in the plane; pieces are placed
// side by side along +x with a gap of `piece_gap_mm` so that they never overlap.
// `fold_angles` (edge_fold_angles of the same mesh), when given, is looked up instead of
// computing every crease's angle again: a search builds many nets of one mesh.
// `unshifted`, when given, receives the flat layout before the pieces are placed side by side
// (each piece in its root's frame), for relayout_after_swap.
Net build_net(const TriangleMesh& mesh, const MeshTopology& topo, const std::vector<int>& parent,
              double piece_gap_mm = 10.0, const std::vector<double>* fold_angles = nullptr,
              std::vector<FlatTriangle>* unshifted = nullptr);

// Net::flat of build_net(mesh, topo, parent, piece_gap_mm) without building the net, for a
// search move (issue 19): `unshifted` is the unshifted layout of a tree one swap away and
// `side` is swap_sides(that tree, parent). A face of side 1 (below the new crease) is unfolded
// again from its parent; every other face has the same walk up to its root in both trees, so
// it keeps its unshifted corners. `unshifted` becomes parent's, and the result is build_net's
// flat layout to the bit (the same operations on the same values).
std::vector<FlatTriangle> relayout_after_swap(const TriangleMesh& mesh, const MeshTopology& topo,
                                              const std::vector<int>& parent, const std::vector<int>& side,
                                              std::vector<FlatTriangle>& unshifted, double piece_gap_mm = 10.0);

// signed_fold_angle across every mesh edge (MeshTopology index): the angle is the same taken
// either way round, so one per edge serves every tree.
std::vector<double> edge_fold_angles(const TriangleMesh& mesh, const MeshTopology& topo);

// The signed fold angle (rad) that turns `child` from coplanar with `parent` to its mesh
// position: > 0 for a convex (mountain) crease, < 0 for a concave (valley) one.
double signed_fold_angle(const TriangleMesh& mesh, int parent, int child);

// Whether mesh edge e is a crease of the net (shared by a face and its parent).
std::vector<bool> crease_mask(const Net& net, const MeshTopology& topo);

}  // namespace foldkit
