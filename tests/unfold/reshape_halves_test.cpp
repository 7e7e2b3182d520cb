// reshape_halves: ear moves keep the halves leafless (one cut cycle through every vertex), and
// the hill climb lowers the cost it is given; the search's use of it (fewer pieces on the page)
// is held by the organ kit's test.
#include "foldkit/unfold/reshape_halves.hpp"

#include <gtest/gtest.h>

#include <random>

#include "foldkit/layout/best_rotation.hpp"
#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/unfold/leafless_halves.hpp"
#include "one_cycle_check.hpp"

namespace foldkit {
namespace {

// The side of the smallest square each half fits at any rotation, summed: smaller is more
// compact, as the search's page cost is.
double square_sides(const TriangleMesh& mesh, const MeshTopology& topo, const std::vector<int>& forest) {
  const Net net = build_net(mesh, topo, forest);
  const std::vector<int> piece = net.piece_of_face();
  std::vector<std::vector<Vec2>> points(net.roots().size());
  for (int f = 0; f < net.num_faces(); ++f)
    for (const Vec2& p : net.flat[f]) points[piece[f]].push_back(p);
  double sides = 0;
  for (const auto& pts : points) sides += 1 / max_scale_rotation(pts, 1, 1).scale;
  return sides;
}

TEST(ReshapeHalves, EarMovesKeepOneCycleThroughEveryVertex) {
  for (const TriangleMesh& mesh : {make_icosphere(1), make_icosphere(2), make_grid_box(3)}) {
    const MeshTopology topo = build_topology(mesh);
    const EarMoves ears(mesh, topo);
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      std::mt19937_64 rng(seed);
      const std::vector<int> halves = leafless_halves(mesh, topo, rng);
      ASSERT_FALSE(halves.empty());
      std::vector<char> in_half = first_half_of(halves);
      ASSERT_EQ(halves_forest(topo, in_half).size(), mesh.faces.size());
      int moved = 0;
      for (int m = 0; m < 300; ++m) {
        const std::vector<char> before = in_half;
        if (!ears.move(in_half, rng)) {
          EXPECT_EQ(in_half, before) << "a move that failed changed the halves";
          continue;
        }
        ++moved;
        EXPECT_EQ(std::count(in_half.begin(), in_half.end(), 1), std::count(before.begin(), before.end(), 1));
        const std::vector<int> forest = halves_forest(topo, in_half);
        ASSERT_EQ(forest.size(), mesh.faces.size()) << "seed " << seed << ", move " << m;
        test::expect_one_cycle_through_every_vertex(mesh, topo, forest);
        if (::testing::Test::HasFailure()) return;
      }
      EXPECT_GT(moved, 30) << mesh.faces.size() << " faces, seed " << seed;
    }
  }
}

// Statistical over seeds: never worse than the halves grown, and better by over 3 % on most
// (4-11 % on these five with this budget).
TEST(ReshapeHalves, LowersTheCostItIsGiven) {
  const TriangleMesh sphere = make_icosphere(2, 60);
  const MeshTopology topo = build_topology(sphere);
  const auto cost = [&](const std::vector<int>& forest) { return square_sides(sphere, topo, forest); };
  int clearly = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    const std::vector<int> halves = leafless_halves(sphere, topo, rng);
    ASSERT_FALSE(halves.empty());
    ReshapeOptions o;
    o.max_moves = 20000;
    o.stall_moves = 2500;
    double reported = 0;
    const std::vector<int> shaped = reshape_halves(sphere, topo, halves, cost, rng, o, &reported);
    test::expect_one_cycle_through_every_vertex(sphere, topo, shaped);
    EXPECT_DOUBLE_EQ(reported, cost(shaped));
    EXPECT_LE(reported, cost(halves)) << "seed " << seed;
    clearly += reported < 0.97 * cost(halves);
  }
  EXPECT_GE(clearly, 4);
}

// The goal reached or the stop requested: the halves come back as they were.
TEST(ReshapeHalves, StopsAtTheGoalAndOnCancel) {
  const TriangleMesh sphere = make_icosphere(2, 60);
  const MeshTopology topo = build_topology(sphere);
  const auto cost = [&](const std::vector<int>& forest) { return square_sides(sphere, topo, forest); };
  std::mt19937_64 rng(3);
  const std::vector<int> halves = leafless_halves(sphere, topo, rng);
  ReshapeOptions reached;
  reached.goal = 1e9;
  EXPECT_EQ(reshape_halves(sphere, topo, halves, cost, rng, reached), halves);
  CancelToken token;
  token.request();
  ReshapeOptions cancelled;
  cancelled.stop.cancel = &token;
  EXPECT_EQ(reshape_halves(sphere, topo, halves, cost, rng, cancelled), halves);
}

}  // namespace
}  // namespace foldkit
