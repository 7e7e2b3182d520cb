// A random edge swap as the unfold search makes one (src/foldkit/unfold/unfold.cpp): a crease on
// the tree path between the two faces of a random pair that collides or overlaps, else any
// crease, swapped for a random reconnecting cut edge. For tests that compare incremental
// checks of the swapped net with full ones.
#pragma once

#include <random>
#include <utility>
#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/unfold/crease_forest.hpp"

namespace foldkit::test {

// `next` becomes `forest` after the swap; false when the chosen crease had no reconnecting edge.
inline bool search_swap(const CreaseForest& forest, const MeshTopology& topo,
                        const std::vector<std::pair<int, int>>& pairs, std::mt19937_64& rng, CreaseForest& next) {
  std::vector<int> edges;
  if (!pairs.empty()) {
    const auto& [a, b] = pairs[rng() % pairs.size()];
    edges = forest.path_edges(a, b);
  }
  if (edges.empty())
    for (int e = 0; e < topo.num_edges(); ++e)
      if (forest.is_crease(e)) edges.push_back(e);
  next = forest;
  return next.swap_random(edges[rng() % edges.size()], rng);
}

}  // namespace foldkit::test
