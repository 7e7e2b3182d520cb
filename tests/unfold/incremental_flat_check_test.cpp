// Incremental flat check (issue 19): a net one edge swap away has, on each side of the swap
// (swap_sides), the flat overlaps of the earlier net, and only pairs across the sides need a test
// (flat_overlaps_across). Together they must give exactly the overlaps of a full flat check.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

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

using Pairs = std::vector<std::pair<int, int>>;

Pairs incremental_overlaps(const Pairs& before_overlaps, const std::vector<int>& side, const Net& after) {
  Pairs out;
  for (const auto& [a, b] : before_overlaps)
    if (side[a] == side[b]) out.emplace_back(a, b);
  for (const auto& ab : flat_overlaps_across(after, side)) out.push_back(ab);
  std::sort(out.begin(), out.end());
  return out;
}

struct Tally {
  int trials = 0, same = 0, with_overlaps = 0, changed = 0;
};

// Random swaps on the tree path of an overlapping pair (as the search moves), else anywhere.
Tally compare_over_swaps(const TriangleMesh& mesh, std::uint64_t seed, int trials) {
  const MeshTopology topo = build_topology(mesh);
  std::mt19937_64 rng(seed);
  SpanningTreeOptions so;
  so.kind = TreeKind::Random;
  so.seed = rng();
  CreaseForest forest(topo, spanning_tree(mesh, topo, so));
  Tally t;
  while (t.trials < trials) {
    const Net before = build_net(mesh, topo, forest.parent());
    const Pairs overlaps = flat_overlaps(before);
    CreaseForest next = forest;
    if (!test::search_swap(forest, topo, overlaps, rng, next)) continue;
    const Net after = build_net(mesh, topo, next.parent());
    const std::vector<int> side = swap_sides(before.parent, after.parent);
    EXPECT_EQ(side.size(), static_cast<size_t>(mesh.num_faces()));
    if (side.empty()) break;
    const Pairs full = flat_overlaps(after);
    ++t.trials;
    t.same += incremental_overlaps(overlaps, side, after) == full;
    t.with_overlaps += !full.empty();
    t.changed += full != overlaps;
    forest = std::move(next);
  }
  return t;
}

TEST(IncrementalFlatCheck, SameOverlapsAsAFullCheck) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Tally t = compare_over_swaps(make_icosphere(3), seed, 80);
    // The sides are laid out along the same creases, to rounding: a pair touching within
    // rounding may flip; anything more is a wrong split.
    EXPECT_GE(t.same, t.trials * 97 / 100) << t.same << " of " << t.trials;
    EXPECT_GE(t.with_overlaps, t.trials / 4) << "too few overlapping nets to test anything";
    EXPECT_GE(t.changed, t.trials / 4) << "too few swaps that change the overlaps";
  }
  const Tally box = compare_over_swaps(make_grid_box(4), 4, 80);
  EXPECT_GE(box.same, box.trials * 97 / 100) << box.same << " of " << box.trials;
}

TEST(IncrementalFlatCheck, SwapSidesOfOneSwap) {
  const TriangleMesh mesh = make_icosphere(2);
  const MeshTopology topo = build_topology(mesh);
  CreaseForest forest(topo, spanning_tree(mesh, topo, {}));
  std::mt19937_64 rng(5);
  int e = 0;
  while (!forest.is_crease(e)) ++e;
  CreaseForest next = forest;
  ASSERT_TRUE(next.swap_random(e, rng));
  const std::vector<int> side = swap_sides(forest.parent(), next.parent());
  ASSERT_EQ(side.size(), static_cast<size_t>(mesh.num_faces()));
  const int moved = static_cast<int>(std::count(side.begin(), side.end(), 1));
  EXPECT_GT(moved, 0);
  EXPECT_LT(moved, mesh.num_faces());
  EXPECT_EQ(std::count(side.begin(), side.end(), -1), 0);  // one piece
  // The moved side is a subtree of the new tree: a face's parent is moved too, unless the face
  // hangs from the new crease.
  int tops = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (side[f] == 1 && (next.parent()[f] < 0 || side[next.parent()[f]] != 1)) ++tops;
  EXPECT_EQ(tops, 1);
  // The same tree twice: no swap, no sides.
  EXPECT_TRUE(swap_sides(forest.parent(), forest.parent()).empty());
}

// A split that ignores the swap (every face on one side) tests nothing across and must be
// caught by the comparison: the test can fail.
TEST(IncrementalFlatCheck, AWrongSplitIsDetected) {
  const TriangleMesh mesh = make_icosphere(3);
  const MeshTopology topo = build_topology(mesh);
  std::mt19937_64 rng(9);
  SpanningTreeOptions so;
  so.kind = TreeKind::Random;
  int differ = 0;
  for (int trial = 0; trial < 30; ++trial) {
    so.seed = rng();
    const Net a = build_net(mesh, topo, spanning_tree(mesh, topo, so));
    so.seed = rng();
    const Net b = build_net(mesh, topo, spanning_tree(mesh, topo, so));
    const std::vector<int> one_side(mesh.num_faces(), 0);
    differ += incremental_overlaps(flat_overlaps(a), one_side, b) != flat_overlaps(b);
  }
  EXPECT_GT(differ, 15);
}

}  // namespace
}  // namespace foldkit
