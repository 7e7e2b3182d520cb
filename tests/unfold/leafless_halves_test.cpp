// leafless_halves: two pieces whose cut edges are one cycle through every vertex (so no cut edge
// ends at a leaf, and no slit can be narrow), and the search taking them on a sphere printed
// small, where no vertex has the defect a leaf's tab needs.
#include "foldkit/unfold/leafless_halves.hpp"

#include <gtest/gtest.h>

#include <random>

#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/unfold/crease_forest.hpp"
#include "foldkit/unfold/slit_leaves.hpp"
#include "foldkit/unfold/unfold.hpp"
#include "one_cycle_check.hpp"
#include "sanitizer_build.hpp"

namespace foldkit {
namespace {

// Statistical over seeds: most random growths succeed, and every success is such a forest.
TEST(LeaflessHalves, CutIsOneCycleThroughEveryVertex) {
  for (const TriangleMesh& mesh : {make_icosphere(1), make_icosphere(2), make_icosphere(3), make_grid_box(3)}) {
    const MeshTopology topo = build_topology(mesh);
    int made = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      std::mt19937_64 rng(seed);
      const std::vector<int> parent = leafless_halves(mesh, topo, rng);
      if (parent.empty()) continue;
      ++made;
      test::expect_one_cycle_through_every_vertex(mesh, topo, parent);
      const CreaseForest forest(topo, parent);  // accepts it as a forest
      EXPECT_EQ(SlitCounter(mesh, topo).count_narrow(forest.creases()), 0);
    }
    EXPECT_GE(made, 18) << mesh.faces.size() << " faces";
  }
}

// A torus has no such cut (its halves could not be disks): empty, not a wrong forest.
TEST(LeaflessHalves, NoneOnATorus) {
  TriangleMesh torus;
  const int rings = 8, around = 6;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < around; ++j) {
      const double u = 2 * M_PI * i / rings, v = 2 * M_PI * j / around;
      torus.vertices.push_back(
          {(30 + 10 * std::cos(v)) * std::cos(u), (30 + 10 * std::cos(v)) * std::sin(u), 10 * std::sin(v)});
    }
  const auto id = [&](int i, int j) { return ((i + rings) % rings) * around + (j + around) % around; };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < around; ++j) {
      torus.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      torus.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const MeshTopology topo = build_topology(torus);
  EXPECT_FALSE(can_cut_into_leafless_halves(torus));
  EXPECT_TRUE(can_cut_into_leafless_halves(make_icosphere(1)));
  std::mt19937_64 rng(1);
  EXPECT_TRUE(leafless_halves(torus, topo, rng).empty());
}

// A sphere printed small: no vertex can be a leaf with room for a tab, so every cut tree leaves
// narrow slits; the search ends on a certified net without any, in leafless halves (split to
// fit the page, which cuts only creases whose ends are on the cycle). Over two seeds (one in
// the sanitizer build, where each takes minutes).
TEST(LeaflessHalves, TheSearchTakesThemWhenNoVertexCanBeALeaf) {
  const TriangleMesh sphere = make_icosphere(2, 60);
  for (std::uint64_t seed = 1; seed <= (test::kSanitizerBuild ? 1u : 2u); ++seed) {
    UnfoldOptions o;
    o.seed = seed;
    o.jobs = 1;
    o.stop.seconds = 300;
    o.polish_seconds = 0;
    o.slit_seconds = 2;
    o.max_pieces = 8;
    o.print.scale = 1;  // 120 mm across on A4's printable area
    o.print.box_width_mm = 190;
    o.print.box_height_mm = 277;
    o.print.slit_search_nets = 300;
    const UnfoldResult r = unfold_mesh(sphere, o);
    ASSERT_EQ(r.status, Outcome::Found) << "seed " << seed;
    EXPECT_EQ(certify_path(r.net, FoldPath::Linear).verdict.status, PathVerdict::Status::Free) << "seed " << seed;
    EXPECT_EQ(r.narrow_slits, 0) << "seed " << seed;
    EXPECT_GT(r.narrow_slits_found, 0) << "seed " << seed << ": the sphere should need them";
    EXPECT_GE(r.pieces, 2);
    UnfoldOptions without = o;
    without.print.leafless_nets = 0;
    EXPECT_GT(unfold_mesh(sphere, without).narrow_slits, 0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace foldkit
