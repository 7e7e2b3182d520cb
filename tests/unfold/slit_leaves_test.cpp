#include "foldkit/unfold/slit_leaves.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <optional>
#include <random>

#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "foldkit/unfold/crease_forest.hpp"
#include "foldkit/unfold/unfold.hpp"
#include "shared_model.hpp"

namespace foldkit {
namespace {

// Counts by brute force what SlitCounter counts: cut-graph leaves whose wedge has no room.
int count_by_hand(const TriangleMesh& mesh, const MeshTopology& topo, const std::vector<char>& crease, double height) {
  const std::vector<double> defect = vertex_defects(mesh);
  std::vector<int> cuts(mesh.vertices.size(), 0), last(mesh.vertices.size(), -1);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (!crease[e])
      for (int v : {topo.edges[e].v0, topo.edges[e].v1}) ++cuts[v], last[v] = e;
  int n = 0;
  for (std::size_t v = 0; v < cuts.size(); ++v) {
    if (cuts[v] != 1) continue;
    const MeshEdge& me = topo.edges[last[v]];
    n += slit_tab_room(defect[v], norm(mesh.vertices[me.v1] - mesh.vertices[me.v0])) < height;
  }
  return n;
}

TEST(VertexDefects, SumToFourPiOnAClosedGenusZeroMesh) {
  const TriangleMesh ico = make_icosphere(2);
  const std::vector<double> d = vertex_defects(ico);
  EXPECT_NEAR(std::accumulate(d.begin(), d.end(), 0.0), 4 * M_PI, 1e-9);
  const std::vector<double> cube = vertex_defects(make_grid_box(1));
  for (double x : cube) EXPECT_NEAR(x, M_PI / 2, 1e-12);  // three right angles meet at each corner
}

TEST(SlitTabRoom, ClosedWedgesTakeNoTabAndWiderWedgesTakeTallerOnes) {
  EXPECT_EQ(slit_tab_room(0, 10), 0);
  EXPECT_EQ(slit_tab_room(-0.2, 10), 0);
  EXPECT_NEAR(slit_tab_room(M_PI / 4, 10), 4.25, 1e-12);  // the full 45-degree tab
  EXPECT_NEAR(slit_tab_room(M_PI / 2, 10), 4.25, 1e-12);
  double previous = 0;
  for (double deg = 1; deg < 45; deg += 1) {
    const double room = slit_tab_room(deg * M_PI / 180, 10);
    EXPECT_GT(room, previous);
    EXPECT_LT(room, 4.25);
    previous = room;
  }
  EXPECT_NEAR(slit_tab_room(0.3, 20), 2 * slit_tab_room(0.3, 10), 1e-12);  // scales with the edge
  // The tab it promises fits: its near top corner lies inside the wedge.
  const double defect = 10 * M_PI / 180, h = slit_tab_room(defect, 20);
  const double s0 = 20 - h / 0.425;  // where its base starts (base = h / 0.425)
  EXPECT_LE(h, (s0 + h) * std::tan(defect) + 1e-9);
}

TEST(SlitCounter, AgreesWithACountByHandAndPredictsEverySwap) {
  const TriangleMesh mesh = make_icosphere(2);
  const MeshTopology topo = build_topology(mesh);
  const SlitCounter counter(mesh, topo);
  EXPECT_GT(counter.tab_height(), 0);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 6; ++trial) {
    SpanningTreeOptions so;
    so.seed = rng();
    so.kind = trial % 2 ? TreeKind::Random : TreeKind::SteepestEdge;
    CreaseForest forest(topo, spanning_tree(mesh, topo, so));
    for (int step = 0; step < 40; ++step) {
      const int before = counter.count_narrow(forest.creases());
      ASSERT_EQ(before, count_by_hand(mesh, topo, forest.creases(), counter.tab_height()));
      ASSERT_EQ(static_cast<int>(counter.narrow_slits(forest.creases()).size()), before);
      std::vector<int> creases;
      for (int e = 0; e < topo.num_edges(); ++e)
        if (forest.is_crease(e)) creases.push_back(e);
      const int open = creases[rng() % creases.size()];
      const std::vector<int> reconnect = forest.reconnecting_edges(open);
      ASSERT_FALSE(reconnect.empty());
      const int close = reconnect[rng() % reconnect.size()];
      const int delta = counter.swap_delta(forest.creases(), open, close);
      forest.swap(open, close);
      ASSERT_EQ(counter.count_narrow(forest.creases()), before + delta);
    }
  }
}

TEST(SlitCounter, OnACubeEveryCornerTakesATab) {
  // 90-degree wedges: any leaf of any cut tree has room.
  const TriangleMesh mesh = make_grid_box(1);
  const MeshTopology topo = build_topology(mesh);
  CreaseForest forest(topo, spanning_tree(mesh, topo, {}));
  EXPECT_EQ(SlitCounter(mesh, topo).count_narrow(forest.creases()), 0);
}

// On a smooth organ most leaves of the search's cut tree are narrow slits; widening must leave
// far fewer, and the net must stay certified. Statistical over seeds.
TEST(Unfold, WideningSlitsLeavesFewerNarrowSlitsAndKeepsTheNetCertified) {
  const std::optional<TriangleMesh> organ = test::simplified_shared_model("organs/kidney_left.obj", 150);
  if (!organ) GTEST_SKIP() << "organs/kidney_left.obj not present";
  const TriangleMesh& mesh = *organ;
  int found = 0, before = 0, after = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    UnfoldOptions o;
    o.seed = seed;
    o.jobs = 1;
    o.stop.seconds = 30;
    o.slit_seconds = 2;
    o.polish_seconds = 0.2;
    const UnfoldResult r = unfold_mesh(mesh, o);
    if (r.status != Outcome::Found) continue;
    ++found;
    EXPECT_EQ(certify_path(r.net, FoldPath::Linear).verdict.status, PathVerdict::Status::Free);
    EXPECT_LE(r.narrow_slits, r.narrow_slits_found);
    before += r.narrow_slits_found;
    after += r.narrow_slits;
  }
  ASSERT_GE(found, 3);
  EXPECT_GT(before, 0);
  EXPECT_LE(2 * after, before) << "narrow slits before " << before << ", after " << after;
}

}  // namespace
}  // namespace foldkit
