// Incremental screening (issue 19): a net one edge swap away, sampled only across the swap with
// the earlier net's other collisions taken as found, must report the same colliding pairs as a
// full sampling of it. (Screening only steers the search; certify_path never takes this path.)
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "foldkit/unfold/crease_forest.hpp"
#include "search_swap.hpp"
#include "search_tests.hpp"

namespace foldkit {
namespace {

using test::pairs_of;

struct Tally {
  int trials = 0, same = 0, with_collisions = 0;
  long long full_tests = 0, incremental_tests = 0;
};

Tally compare_over_swaps(const TriangleMesh& mesh, FoldPath path, std::uint64_t seed, int trials) {
  const MeshTopology topo = build_topology(mesh);
  const auto vertex_faces = faces_around_vertices(mesh);
  std::mt19937_64 rng(seed);
  CertifyOptions co;
  co.stop_at_first_collision = false;
  Tally t;
  SpanningTreeOptions so;
  so.kind = TreeKind::Random;
  so.seed = rng();
  CreaseForest forest(topo, spanning_tree(mesh, topo, so));
  while (t.trials < trials) {
    const Net before = build_net(mesh, topo, forest.parent());
    const ArticulatedNet an0 = articulated_net_for(before, co);
    const CertifyResult s0 = sample_path(before, an0, path, 24, co);
    // A random swap on the tree path of a colliding pair (as the search moves), else anywhere.
    std::vector<std::pair<int, int>> colliding;
    for (const Collision& c : s0.collisions) colliding.emplace_back(c.face_a, c.face_b);
    CreaseForest next = forest;
    if (!test::search_swap(forest, topo, colliding, rng, next)) continue;
    const Net after = build_net(mesh, topo, next.parent());
    const ArticulatedNet an1 = articulated_net_for(after, co);
    if (path == FoldPath::Uniform && an1.max_abs_theta != an0.max_abs_theta) {
      forest = std::move(next);
      continue;  // the search samples such a net in full
    }
    const CertifyResult full = sample_path(after, an1, path, 24, co);
    const std::vector<int> group = screening_groups(mesh, vertex_faces, before.parent, an1);
    SampleOrder order;
    order.group = &group;
    for (const Collision& c : s0.collisions)
      if (group[c.face_a] >= 0 && group[c.face_a] == group[c.face_b]) order.known.push_back(c);
    const CertifyResult inc = sample_path(after, an1, path, 24, co, order);
    ++t.trials;
    t.same += pairs_of(full) == pairs_of(inc);
    t.with_collisions += !full.collisions.empty();
    t.full_tests += full.pair_tests;
    t.incremental_tests += inc.pair_tests;
    forest = std::move(next);
  }
  return t;
}

void expect_same_pairs(const Tally& t) {
  // Poses of the re-hung side are computed from another root, so a pair touching within
  // rounding may flip; anything more than that is a wrong grouping.
  EXPECT_GE(t.same, t.trials * 97 / 100) << t.same << " of " << t.trials;
  EXPECT_GE(t.with_collisions, t.trials / 4) << "too few colliding nets to test anything";
  // And it is incremental: far fewer narrow-phase tests than sampling in full.
  EXPECT_LT(2 * t.incremental_tests, t.full_tests) << t.incremental_tests << " vs " << t.full_tests;
}

TEST(IncrementalScreening, SamePairsAsFullSamplingOnTheLinearPath) {
  for (std::uint64_t seed : {1u, 2u, 3u})
    expect_same_pairs(compare_over_swaps(make_icosphere(2), FoldPath::Linear, seed, 60));
  expect_same_pairs(compare_over_swaps(make_grid_box(3), FoldPath::Linear, 4, 60));
}

TEST(IncrementalScreening, SamePairsAsFullSamplingOnTheUniformPath) {
  expect_same_pairs(compare_over_swaps(make_icosphere(2), FoldPath::Uniform, 5, 60));
}

// A grouping that ignores the swap (every face on one side) must be caught by the comparison:
// the test can fail.
TEST(IncrementalScreening, AWrongGroupingIsDetected) {
  const TriangleMesh mesh = make_icosphere(2);
  const MeshTopology topo = build_topology(mesh);
  std::mt19937_64 rng(7);
  CertifyOptions co;
  co.stop_at_first_collision = false;
  int differ = 0;
  for (int trial = 0; trial < 40; ++trial) {
    SpanningTreeOptions so;
    so.kind = TreeKind::Random;
    so.seed = rng();
    const Net a = build_net(mesh, topo, spanning_tree(mesh, topo, so));
    so.seed = rng();
    const Net b = build_net(mesh, topo, spanning_tree(mesh, topo, so));
    const ArticulatedNet ana = articulated_net_for(a, co), anb = articulated_net_for(b, co);
    const CertifyResult sa = sample_path(a, ana, FoldPath::Linear, 24, co);
    const CertifyResult full = sample_path(b, anb, FoldPath::Linear, 24, co);
    const std::vector<int> one_side(mesh.num_faces(), 0);
    SampleOrder order;
    order.group = &one_side;
    order.known = sa.collisions;
    differ += pairs_of(sample_path(b, anb, FoldPath::Linear, 24, co, order)) != pairs_of(full);
  }
  EXPECT_GT(differ, 20);
}

}  // namespace
}  // namespace foldkit
