// Spanning forests of the dual graph: the simple trees of `foldkit net` and the
// minimum-spanning-tree decoding used by the genetic unfolders.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"

namespace foldkit {

enum class TreeKind { BreadthFirst, DepthFirst, Random, SteepestEdge };
TreeKind tree_kind_from_string(const std::string& s);  // "bfs", "dfs", "random", "steepest-edge"

struct SpanningTreeOptions {
  TreeKind kind = TreeKind::BreadthFirst;
  std::uint64_t seed = 1;  // used by Random (and to break ties)
  int root = -1;           // root face of the first piece; -1 picks the face nearest the
                           // mesh centroid's projection (a central root keeps branches short)
};

// One tree per connected component of the dual graph; returns parent per face (-1 at roots).
std::vector<int> spanning_tree(const TriangleMesh& mesh, const MeshTopology& topo,
                               const SpanningTreeOptions& options = {});

// Minimum spanning forest of the dual graph under per-edge weights (size topo.num_edges()),
// rooted at `root` (or, when -1, at the tree's centre: the face minimising the tree depth).
// This is the genome decoding of the genetic unfolders.
std::vector<int> tree_from_edge_weights(const MeshTopology& topo, const std::vector<double>& weights, int root = -1);

// Re-roots a forest given as undirected tree edges (mesh edge indices that are creases).
std::vector<int> tree_from_crease_edges(const MeshTopology& topo, const std::vector<int>& crease_edges, int root = -1);

}  // namespace foldkit
