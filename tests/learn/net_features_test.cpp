#include "foldkit/learn/net_features.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "learn_test_models.hpp"
#include "search_tests.hpp"

namespace foldkit {
namespace {

// Regular tetrahedron, edge a = 2√2: face area 2√3, centroid-to-centroid distance across an
// edge a/√3, height √6, dihedral arccos(1/3).
const double kA = 2 * std::sqrt(2.0);
const double kCentroidStep = kA / std::sqrt(3.0);

TEST(NetFeatures, TetrahedronStarNetByHand) {
  const TriangleMesh m = testing_models::tetrahedron();
  const MeshTopology topo = build_topology(m);
  // Face 3 in the middle, the other three hinged on its edges: the big-triangle net.
  const Net net = build_net(m, topo, {3, 3, 3, -1});
  const NetFeatures f = compute_net_features(net, topo);
  EXPECT_EQ(f.leaf_nodes, 3);
  EXPECT_EQ(f.one_degree_nodes, 0);
  EXPECT_EQ(f.two_degree_nodes, 0);
  EXPECT_DOUBLE_EQ(f.avg_node_degree, 3.0);
  EXPECT_DOUBLE_EQ(f.avg_branch_length, 1.0);
  EXPECT_NEAR(f.avg_geodesic_branch_length, kCentroidStep, 1e-9);
  EXPECT_DOUBLE_EQ(f.avg_node_distance, 0.75);
  EXPECT_NEAR(f.avg_node_geodesic_distance, 0.75 * kCentroidStep, 1e-9);
  EXPECT_EQ(f.diameter, 2);
  EXPECT_EQ(f.cut_edges, 3);
  EXPECT_NEAR(f.cut_length_mm, 3 * kA, 1e-9);
  // Every cut edge meets its partner at a corner of face 3: all zippable.
  EXPECT_EQ(f.border_cut_edges, 0);
  EXPECT_NEAR(f.border_cut_length_mm, 0, 1e-12);
  EXPECT_NEAR(f.net_area_mm2, 8 * std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(f.hull_area_mm2, 8 * std::sqrt(3.0), 1e-9);  // a triangle of side 2a
  // Apex copies turn about their hinge by π − arccos(1/3) at distance √6: chord 4 each.
  EXPECT_NEAR(f.total_vertex_travel_mm, 12.0, 1e-9);
  EXPECT_NEAR(f.fitness[kLeafRatio], 0.75, 1e-12);
  EXPECT_NEAR(f.fitness[kCutLength], 0.0, 1e-12);  // all edges equal: no range
  EXPECT_NEAR(f.fitness[kBorderCutRatio], 0.0, 1e-12);
  EXPECT_NEAR(f.fitness[kHullAreaRatio], 1.0, 1e-9);
}

TEST(NetFeatures, TetrahedronPathNetByHand) {
  const TriangleMesh m = testing_models::tetrahedron();
  const MeshTopology topo = build_topology(m);
  // Path 0 - 3 - 1 - 2 rooted at 3: the parallelogram strip.
  const Net net = build_net(m, topo, {3, 3, 1, -1});
  const NetFeatures f = compute_net_features(net, topo);
  EXPECT_EQ(f.leaf_nodes, 2);
  EXPECT_EQ(f.one_degree_nodes, 1);
  EXPECT_EQ(f.two_degree_nodes, 1);
  EXPECT_DOUBLE_EQ(f.avg_node_degree, 1.5);
  EXPECT_DOUBLE_EQ(f.avg_branch_length, 1.5);  // leaf 0: 1 hop to face 3; leaf 2: 2 hops
  EXPECT_NEAR(f.avg_geodesic_branch_length, 1.5 * kCentroidStep, 1e-9);
  EXPECT_DOUBLE_EQ(f.avg_node_distance, 1.0);
  EXPECT_NEAR(f.avg_node_geodesic_distance, kCentroidStep, 1e-9);
  EXPECT_EQ(f.diameter, 3);
  EXPECT_EQ(f.cut_edges, 3);
  // Cut edge v0-v2 (faces 0 and 2) has no uncut fan at either end: the only border cut.
  EXPECT_EQ(f.border_cut_edges, 1);
  EXPECT_NEAR(f.border_cut_length_mm, kA, 1e-9);
  EXPECT_NEAR(f.fitness[kBorderCutRatio], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(f.hull_area_mm2, 8 * std::sqrt(3.0), 1e-9);  // a parallelogram: convex
  EXPECT_NEAR(f.fitness[kLeafRatio], 0.5, 1e-12);
}

TEST(NetFeatures, OctahedronStripAndInvariants) {
  const TriangleMesh m = testing_models::shared_model("classic/octahedron.off");
  const MeshTopology topo = build_topology(m);
  ASSERT_EQ(m.num_faces(), 8);
  const double a = std::sqrt(2.0) * 2;  // vertices at ±2 on the axes
  for (auto kind : {TreeKind::BreadthFirst, TreeKind::DepthFirst, TreeKind::Random}) {
    SpanningTreeOptions so;
    so.kind = kind;
    const Net net = build_net(m, topo, spanning_tree(m, topo, so));
    const NetFeatures f = compute_net_features(net, topo);
    EXPECT_EQ(f.cut_edges, 12 - 8 + 1);
    EXPECT_NEAR(f.cut_length_mm, 5 * a, 1e-9);
    EXPECT_NEAR(f.net_area_mm2, 8 * std::sqrt(3.0) / 4 * a * a, 1e-9);
    EXPECT_GE(f.hull_area_mm2, f.net_area_mm2 - 1e-9);
    EXPECT_LE(f.border_cut_length_mm, f.cut_length_mm + 1e-12);
    int three = 0;
    for (int v = 0; v < 8; ++v) {
      int c = 0;
      for (int g = 0; g < 8; ++g) c += net.parent[g] == v ? 1 : 0;
      three += c == 3 ? 1 : 0;
    }
    EXPECT_EQ(f.leaf_nodes + f.one_degree_nodes + f.two_degree_nodes + three, 8);
    for (double x : f.fitness) EXPECT_TRUE(x >= 0 && x <= 1);
  }
}

TEST(NetFeatures, CubeCutLengthNormalisation) {
  // Cube of side 2 split into 12 right triangles: 12 sides 2 and 6 diagonals 2√2. A net has 7 cut
  // edges, so the bounds are 7 × 2 = 14 and 6 × 2√2 + 2 = 18.97.
  const TriangleMesh m = testing_models::shared_model("classic/cube.off");
  const MeshTopology topo = build_topology(m);
  ASSERT_EQ(topo.num_edges(), 18);
  const double lo = 14, hi = 6 * 2 * std::sqrt(2.0) + 2;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Net net = test::random_tree_net(m, topo, seed);
    const NetFeatures f = compute_net_features(net, topo);
    EXPECT_EQ(f.cut_edges, 7);
    EXPECT_NEAR(f.fitness[kCutLength], (f.cut_length_mm - lo) / (hi - lo), 1e-9);
    int diagonals_cut = 0;
    for (int e = 0; e < topo.num_edges(); ++e) {
      bool crease = false;
      for (int pe : net.parent_edge) crease = crease || pe == e;
      const Vec3 d = m.vertices[topo.edges[e].v1] - m.vertices[topo.edges[e].v0];
      if (!crease && norm(d) > 2.5) ++diagonals_cut;
    }
    EXPECT_NEAR(f.cut_length_mm, 2 * (7 - diagonals_cut) + 2 * std::sqrt(2.0) * diagonals_cut, 1e-9);
  }
}

}  // namespace
}  // namespace foldkit
