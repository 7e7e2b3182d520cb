#include "foldkit/learn/genetic_unfolder.hpp"

#include <gtest/gtest.h>

#include "foldkit/learn/local_overlaps.hpp"
#include "foldkit/net/flat_overlap.hpp"
#include "learn_test_models.hpp"

namespace foldkit {
namespace {

GeneticOptions small_options(std::uint64_t seed) {
  GeneticOptions o;
  o.population = 60;
  o.generations = 40;
  o.seed = seed;
  o.threads = 2;
  o.stop_when_valid = true;
  return o;
}

int valid_in_ten_seeds(const TriangleMesh& mesh) {
  const MeshTopology topo = build_topology(mesh);
  int valid = 0;
  for (std::uint64_t s = 1; s <= 10; ++s) {
    const GeneticResult r = genetic_unfold(mesh, topo, small_options(s));
    // Independent check of the claimed validity with the exact 2D overlap test.
    if (r.valid) {
      EXPECT_TRUE(flat_overlaps(r.net).empty());
      ++valid;
    }
  }
  return valid;
}

TEST(GeneticUnfolder, FindsValidNetsOfConvexSolidsInMostSeeds) {
  EXPECT_GE(valid_in_ten_seeds(testing_models::tetrahedron()), 9);
  EXPECT_GE(valid_in_ten_seeds(testing_models::shared_model("classic/cube.off")), 9);
  EXPECT_GE(valid_in_ten_seeds(testing_models::shared_model("classic/octahedron.off")), 9);
}

TEST(GeneticUnfolder, FindsValidNetOfBunny128) {
  const TriangleMesh mesh = testing_models::shared_model("paper/bunny-128.off");
  const MeshTopology topo = build_topology(mesh);
  int valid = 0;
  for (std::uint64_t s = 1; s <= 3; ++s) {
    GeneticOptions o = small_options(s);
    o.population = 100;
    o.generations = 150;
    const GeneticResult r = genetic_unfold(mesh, topo, o);
    if (r.valid) {
      ++valid;
      EXPECT_TRUE(flat_overlaps(r.net).empty());
    }
  }
  EXPECT_GE(valid, 2);
}

TEST(GeneticUnfolder, DeterministicForSeedWhateverTheThreadCount) {
  const TriangleMesh mesh = testing_models::shared_model("classic/star.off");
  const MeshTopology topo = build_topology(mesh);
  GeneticOptions o = small_options(7);
  o.stop_when_valid = false;
  o.generations = 15;
  o.threads = 1;
  const GeneticResult a = genetic_unfold(mesh, topo, o);
  o.threads = 2;
  const GeneticResult b = genetic_unfold(mesh, topo, o);
  const GeneticResult c = genetic_unfold(mesh, topo, o);
  EXPECT_EQ(a.genome, b.genome);
  EXPECT_EQ(b.genome, c.genome);
  EXPECT_EQ(a.net.parent, b.net.parent);
  EXPECT_EQ(a.fitness, b.fitness);
  o.seed = 8;
  const GeneticResult d = genetic_unfold(mesh, topo, o);
  EXPECT_NE(a.genome, d.genome);
}

TEST(GeneticUnfolder, ValidScoreRanksValidNetsAboveInvalid) {
  const TriangleMesh mesh = testing_models::shared_model("classic/octahedron.off");
  const MeshTopology topo = build_topology(mesh);
  GeneticOptions o = small_options(3);
  o.stop_when_valid = false;
  o.generations = 10;
  const GeneticResult r = genetic_unfold(mesh, topo, o, [](const Net&) { return 5.0; });
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.fitness, 5.0);
}

TEST(GeneticUnfolder, CancelStopsEarly) {
  const TriangleMesh mesh = testing_models::shared_model("paper/bunny-128.off");
  const MeshTopology topo = build_topology(mesh);
  CancelToken cancel;
  cancel.request();
  GeneticOptions o = small_options(1);
  o.stop.cancel = &cancel;
  o.generations = 1000;
  const GeneticResult r = genetic_unfold(mesh, topo, o);
  EXPECT_EQ(r.outcome, Outcome::Cancelled);
  EXPECT_EQ(r.generations_run, 0);
}

TEST(LocalOverlaps, NoHyperbolicVerticesOnConvexSolids) {
  const TriangleMesh cube = testing_models::shared_model("classic/cube.off");
  EXPECT_TRUE(find_hyperbolic_vertices(cube, build_topology(cube)).vertices.empty());
}

TEST(LocalOverlaps, SaddleVertexWithOneCutOverlaps) {
  // A star-shaped (non-convex) model has hyperbolic vertices; with every edge a crease but one
  // around such a vertex, it must count.
  const TriangleMesh star = testing_models::shared_model("classic/star.off");
  const MeshTopology topo = build_topology(star);
  const HyperbolicVertices hv = find_hyperbolic_vertices(star, topo);
  ASSERT_FALSE(hv.vertices.empty());
  std::vector<char> crease(topo.num_edges(), 1);
  EXPECT_EQ(count_local_overlaps(hv, crease), static_cast<int>(hv.vertices.size()));
  std::vector<char> none(topo.num_edges(), 0);
  EXPECT_EQ(count_local_overlaps(hv, none), 0);
  // Exactly one cut edge at the first hyperbolic vertex still counts; two do not.
  std::vector<char> one = crease;
  one[hv.edges[0][0]] = 0;
  EXPECT_EQ(count_local_overlaps(hv, one), static_cast<int>(hv.vertices.size()) - 0);
  one[hv.edges[0][1]] = 0;
  EXPECT_LE(count_local_overlaps(hv, one), static_cast<int>(hv.vertices.size()) - 1);
}

}  // namespace
}  // namespace foldkit
