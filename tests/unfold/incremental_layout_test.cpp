// Incremental flat layout and orientation (issue 19): a search move re-lays out only the side
// of the swap below the new crease (relayout_after_swap) and re-orients only the faces it cut
// off (CreaseForest::swap_random), and those faces are swap_sides' side 1 (CreaseForest::moved).
// All must give what a fresh build gives, to the bit, so that the search evaluates the same nets
// as before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "foldkit/error.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/flat_overlap.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "foldkit/unfold/crease_forest.hpp"
#include "foldkit/unfold/swap_sides.hpp"
#include "search_swap.hpp"

namespace foldkit {
namespace {

bool same_bits(const std::vector<FlatTriangle>& a, const std::vector<FlatTriangle>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(FlatTriangle)) == 0;
}

// Swaps as the search makes them, from a random tree cut into `pieces` pieces; returns how many
// swaps were compared.
int compare_over_swaps(const TriangleMesh& mesh, std::uint64_t seed, int trials, int pieces) {
  const MeshTopology topo = build_topology(mesh);
  std::mt19937_64 rng(seed);
  SpanningTreeOptions so;
  so.kind = TreeKind::Random;
  so.seed = rng();
  std::vector<int> start = spanning_tree(mesh, topo, so);
  // More roots: build_net places the pieces side by side, and a move shifts the later ones.
  for (int k = 1; k < pieces; ++k) start[k * mesh.num_faces() / pieces] = -1;
  CreaseForest forest(topo, start);
  std::vector<FlatTriangle> unshifted;
  Net before = build_net(mesh, topo, forest.parent(), 10.0, nullptr, &unshifted);
  int compared = 0;
  for (int i = 0; i < 4 * trials && compared < trials; ++i) {
    CreaseForest next = forest;
    if (!test::search_swap(forest, topo, flat_overlaps(before), rng, next)) continue;
    // The re-oriented forest is the one a fresh orientation of its creases gives.
    const CreaseForest fresh(topo, next.parent());
    EXPECT_EQ(next.parent(), fresh.parent());
    EXPECT_EQ(next.parent_edge(), fresh.parent_edge());
    const std::vector<int> side = swap_sides(forest.parent(), next.parent());
    if (side.empty()) continue;  // the swap changed a root (not a search move)
    // The faces the swap moved (which the search takes instead of swap_sides on one tree) are
    // side 1, in face order.
    std::vector<int> below;
    for (int f = 0; f < static_cast<int>(side.size()); ++f)
      if (side[f] == 1) below.push_back(f);
    EXPECT_EQ(next.moved(), below) << "swap " << compared;
    std::vector<FlatTriangle> relaid = unshifted, next_unshifted;
    const std::vector<FlatTriangle> flat = relayout_after_swap(mesh, topo, next.parent(), side, relaid);
    Net after = build_net(mesh, topo, next.parent(), 10.0, nullptr, &next_unshifted);
    EXPECT_TRUE(same_bits(flat, after.flat)) << "swap " << compared;
    EXPECT_TRUE(same_bits(relaid, next_unshifted)) << "swap " << compared;
    ++compared;
    forest = std::move(next);
    before = std::move(after);
    unshifted = std::move(next_unshifted);
  }
  return compared;
}

TEST(IncrementalLayout, SameLayoutAndTreeAsAFreshBuild) {
  for (std::uint64_t seed : {1u, 2u, 3u}) EXPECT_GE(compare_over_swaps(make_icosphere(3), seed, 60, 1), 50);
  EXPECT_GE(compare_over_swaps(make_grid_box(4), 4, 60, 1), 50);
  EXPECT_GE(compare_over_swaps(make_icosphere(3), 5, 60, 3), 50);
}

TEST(IncrementalLayout, RejectsAMismatchedSide) {
  const TriangleMesh mesh = make_icosphere(1);
  const MeshTopology topo = build_topology(mesh);
  const std::vector<int> parent = spanning_tree(mesh, topo, {});
  std::vector<FlatTriangle> unshifted;
  build_net(mesh, topo, parent, 10.0, nullptr, &unshifted);
  std::vector<int> side(parent.size(), 0);
  EXPECT_THROW(relayout_after_swap(mesh, topo, parent, std::vector<int>(3, 0), unshifted), InputError);
  // A root cannot lie below the new crease.
  side[std::find(parent.begin(), parent.end(), -1) - parent.begin()] = 1;
  EXPECT_THROW(relayout_after_swap(mesh, topo, parent, side, unshifted), InputError);
}

}  // namespace
}  // namespace foldkit
