// merge_pieces: joining two neighbouring pieces of a forest keeps every crease and makes one tree
// of the two; the climb moves faces between pieces until the caller's goal and check are met.
// The search's use of it (fewer pieces on the page) is held by PrintFit's tests.
#include "foldkit/unfold/merge_pieces.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/net/spanning_tree.hpp"

namespace foldkit {
namespace {

std::vector<int> root_of_each(const std::vector<int>& forest) {
  std::vector<int> root(forest.size());
  for (std::size_t f = 0; f < forest.size(); ++f) {
    int up = static_cast<int>(f);
    for (std::size_t steps = 0; forest[up] >= 0 && steps <= forest.size(); ++steps) up = forest[up];
    root[f] = up;
  }
  return root;
}

bool is_forest_link(const MeshTopology& topo, const std::vector<int>& forest, int f) {
  for (int k = 0; k < 3; ++k)
    if (topo.neighbor(f, k) == forest[f]) return true;
  return false;
}

// A spanning tree of the icosphere cut at `cuts` links into that many more pieces.
std::vector<int> cut_tree(const TriangleMesh& mesh, const MeshTopology& topo, int cuts, std::uint64_t seed) {
  SpanningTreeOptions so;
  so.seed = seed;
  std::vector<int> forest = spanning_tree(mesh, topo, so);
  std::mt19937_64 rng(seed);
  for (int c = 0; c < cuts;) {
    const int f = static_cast<int>(rng() % forest.size());
    if (forest[f] >= 0) forest[f] = -1, ++c;
  }
  return forest;
}

int pieces(const std::vector<int>& forest) { return static_cast<int>(std::count(forest.begin(), forest.end(), -1)); }

TEST(MergePieces, JoiningTwoNeighboursKeepsEveryCreaseAndMakesOneTreeOfThem) {
  const TriangleMesh mesh = make_icosphere(2);
  const MeshTopology topo = build_topology(mesh);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const std::vector<int> forest = cut_tree(mesh, topo, 3, seed);
    const std::vector<int> root = root_of_each(forest);
    const std::vector<int> between = edges_between_pieces(topo, forest);
    ASSERT_FALSE(between.empty());
    for (int e : between) EXPECT_NE(root[topo.edges[e].f0], root[topo.edges[e].f1]);
    const int a = topo.edges[between.front()].f0, b = topo.edges[between.front()].f1;
    const std::vector<int> joined = join_pieces(topo, forest, a, b);
    ASSERT_EQ(joined.size(), forest.size());
    EXPECT_EQ(pieces(joined), pieces(forest) - 1);
    const std::vector<int> joined_root = root_of_each(joined);
    EXPECT_EQ(joined_root[a], joined_root[b]);
    for (int f = 0; f < static_cast<int>(forest.size()); ++f) {
      ASSERT_NE(joined[f], -2) << "face " << f << " left out";
      if (joined[f] >= 0) {
        EXPECT_TRUE(is_forest_link(topo, joined, f));
      }
      // Faces of other pieces keep their root; the two joined pieces share one.
      if (root[f] != root[a] && root[f] != root[b]) {
        EXPECT_EQ(joined_root[f], root[f]);
      }
    }
    // Every crease of the forest is still one (a crease links f and its parent either way).
    for (int f = 0; f < static_cast<int>(forest.size()); ++f) {
      if (forest[f] >= 0) {
        EXPECT_TRUE(joined[f] == forest[f] || joined[forest[f]] == f) << "face " << f;
      }
    }
    EXPECT_TRUE(join_pieces(topo, forest, a, a).empty());
  }
}

// The cost: faces in the piece of face 0. The climb hands them to the other pieces.
TEST(MergePieces, TheClimbReachesTheGoalOnlyWhereTheCheckAccepts) {
  const TriangleMesh mesh = make_icosphere(2);
  const MeshTopology topo = build_topology(mesh);
  const auto piece_of_face_0 = [](const std::vector<int>& forest) {
    const std::vector<int> root = root_of_each(forest);
    return static_cast<double>(std::count(root.begin(), root.end(), root[0]));
  };
  // ... with every face in the climb's focus.
  const auto cost = [&](const std::vector<int>& forest, std::vector<int>& focus) {
    focus.resize(forest.size());
    for (std::size_t f = 0; f < focus.size(); ++f) focus[f] = static_cast<int>(f);
    return piece_of_face_0(forest);
  };
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const std::vector<int> forest = cut_tree(mesh, topo, 2, seed);
    const double start = piece_of_face_0(forest);
    MergeClimbOptions mo;
    mo.goal = std::max(1.0, std::floor(start / 2));
    std::mt19937_64 rng(seed);
    int checked = 0;
    const std::vector<int> reached = climb_to_goal(
        topo, forest, cost, [&](const std::vector<int>&) { return ++checked > 0; }, rng, mo);
    ASSERT_EQ(reached.size(), forest.size()) << "seed " << seed << ": from " << start << " to " << mo.goal;
    EXPECT_LE(piece_of_face_0(reached), mo.goal);
    EXPECT_EQ(pieces(reached), pieces(forest));
    EXPECT_EQ(checked, 1);
    const std::vector<int> refused = climb_to_goal(
        topo, forest, cost, [](const std::vector<int>&) { return false; }, rng, mo);
    EXPECT_TRUE(refused.empty());
  }
}

}  // namespace
}  // namespace foldkit
