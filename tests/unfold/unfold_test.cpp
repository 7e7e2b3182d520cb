#include "foldkit/unfold/unfold.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/unfold/crease_forest.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "test_meshes.hpp"

namespace foldkit {
namespace {

// The search's claim is re-checked independently of its own bookkeeping.
void expect_certified(const UnfoldResult& r, FoldPath path) {
  ASSERT_EQ(r.status, Outcome::Found);
  EXPECT_EQ(certify_path(r.net, path).verdict.status, PathVerdict::Status::Free);
  EXPECT_EQ(r.net.verdicts.at(to_string(path)).status, PathVerdict::Status::Free);
  EXPECT_GT(r.net.quality.at("hull_area_ratio"), 0.0);
}

int successes(const TriangleMesh& mesh, FoldPath path, int seeds, double limit) {
  int ok = 0;
  for (int s = 1; s <= seeds; ++s) {
    UnfoldOptions o;
    o.seed = s;
    o.jobs = 1;
    o.path = path;
    o.stop.seconds = limit;
    o.polish_seconds = 0.2;
    const UnfoldResult r = unfold_mesh(mesh, o);
    if (r.status == Outcome::Found) {
      ++ok;
      expect_certified(r, path);
      EXPECT_EQ(r.net.seed, static_cast<std::uint64_t>(s));
    }
  }
  return ok;
}

TEST(Unfold, LPrismFoldsLinearlyInAtLeastNineOfTenSeeds) {
  EXPECT_GE(successes(test::l_prism_mesh(), FoldPath::Linear, 10, 20), 9);
}

TEST(Unfold, LPrismFoldsUniformlyInAtLeastNineOfTenSeeds) {
  EXPECT_GE(successes(test::l_prism_mesh(), FoldPath::Uniform, 10, 20), 9);
}

TEST(Unfold, GridBoxFoldsLinearlyInAtLeastNineOfTenSeeds) {
  EXPECT_GE(successes(make_grid_box(2), FoldPath::Linear, 10, 20), 9);
}

TEST(Unfold, Bunny128FoldsLinearlyInAtLeastFourOfFiveSeeds) {
  const std::string path = std::string(FOLDKIT_SHARED_MODELS) + "/paper/bunny-128.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const TriangleMesh mesh = prepare_closed_mesh(load_mesh(path), path);
  EXPECT_GE(successes(mesh, FoldPath::Linear, 5, 30), 4);
}

TEST(Unfold, StarEndsAtTheTimeLimitWithItsBestNetAndThenSplitsIntoFoldablePieces) {
  const std::string path = std::string(FOLDKIT_SHARED_MODELS) + "/classic/star.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const TriangleMesh mesh = prepare_closed_mesh(load_mesh(path), path);
  UnfoldOptions o;
  o.stop.seconds = 1.5;
  const auto t0 = std::chrono::steady_clock::now();
  const UnfoldResult single = unfold_mesh(mesh, o);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(took, 4.0);
  EXPECT_EQ(single.status, Outcome::OutOfBudget);
  EXPECT_EQ(single.verdict.status, PathVerdict::Status::Collides);
  EXPECT_GT(single.best_colliding_pairs, 0);
  EXPECT_EQ(single.pieces, 1);
  o.max_pieces = 8;
  const UnfoldResult pieces = unfold_mesh(mesh, o);
  EXPECT_EQ(pieces.status, Outcome::Found);
  EXPECT_GT(pieces.pieces, 1);
  EXPECT_LE(pieces.pieces, 8);
  EXPECT_EQ(certify_path(pieces.net, FoldPath::Linear).verdict.status, PathVerdict::Status::Free);
}

TEST(Unfold, CancelStopsTheSearchAtOnce) {
  CancelToken cancel;
  cancel.request();
  UnfoldOptions o;
  o.stop.cancel = &cancel;
  const UnfoldResult r = unfold_mesh(test::l_prism_mesh(), o);
  EXPECT_EQ(r.status, Outcome::Cancelled);
  EXPECT_EQ(r.net.num_faces(), 28);  // still a whole (BFS) net to write
}

TEST(CreaseForest, SwapKeepsASpanningTree) {
  const TriangleMesh mesh = test::l_prism_mesh();
  const MeshTopology topo = build_topology(mesh);
  CreaseForest forest(topo, spanning_tree(mesh, topo, {}));
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    std::vector<int> creases;
    for (int e = 0; e < topo.num_edges(); ++e)
      if (forest.is_crease(e)) creases.push_back(e);
    ASSERT_EQ(creases.size(), 27u);
    forest.swap_random(creases[rng() % creases.size()], rng);
    int roots = 0;
    for (int p : forest.parent()) roots += p == -1;
    ASSERT_EQ(roots, 1);
    for (int f = 0; f < 28; ++f) ASSERT_GE(forest.parent()[f], -1);  // every face reached
  }
  const auto path = forest.path_edges(0, 27);
  for (int e : path) EXPECT_TRUE(forest.is_crease(e));
}

}  // namespace
}  // namespace foldkit
