#include "foldkit/net/build_net.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foldkit/error.hpp"
#include "foldkit/net/flat_overlap.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "test_meshes.hpp"

namespace foldkit {
namespace {

void expect_exact_unfolding(const Net& net, const MeshTopology& topo) {
  for (int f = 0; f < net.num_faces(); ++f) {
    const auto& face = net.mesh.faces[f];
    for (int k = 0; k < 3; ++k) {
      const double l3 = norm(net.mesh.vertices[face[(k + 1) % 3]] - net.mesh.vertices[face[k]]);
      const double l2 = norm(net.flat[f][(k + 1) % 3] - net.flat[f][k]);
      EXPECT_NEAR(l3, l2, 1e-9 * (1 + l3)) << "face " << f;
    }
    EXPECT_GT(cross(net.flat[f][1] - net.flat[f][0], net.flat[f][2] - net.flat[f][0]), 0)
        << "face " << f << " mirrored";
    const int p = net.parent[f];
    if (p < 0) continue;
    const int e = net.parent_edge[f];
    const int kp = topo.local_index(e, p), kc = topo.local_index(e, f);
    EXPECT_EQ(net.flat[p][kp].x, net.flat[f][(kc + 1) % 3].x);
    EXPECT_EQ(net.flat[p][(kp + 1) % 3].y, net.flat[f][kc].y);
    // Parent and child lie on opposite sides of their crease.
    const Vec2 a = net.flat[p][kp], b = net.flat[p][(kp + 1) % 3];
    EXPECT_GT(cross(b - a, net.flat[p][(kp + 2) % 3] - a), 0);
    EXPECT_LT(cross(b - a, net.flat[f][(kc + 2) % 3] - a), 0);
  }
}

TEST(BuildNet, BoxNetsAreExactUnfoldingsWithMountainFolds) {
  const TriangleMesh mesh = test::box_mesh(10, 20, 30);
  const MeshTopology topo = build_topology(mesh);
  for (TreeKind kind : {TreeKind::BreadthFirst, TreeKind::DepthFirst, TreeKind::Random, TreeKind::SteepestEdge}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Net net = build_net(mesh, topo, spanning_tree(mesh, topo, {kind, seed, -1}));
      ASSERT_EQ(net.roots().size(), 1u);
      expect_exact_unfolding(net, topo);
      for (int f = 0; f < net.num_faces(); ++f) {
        if (net.parent[f] < 0) continue;
        const double angle = net.fold_angle[f];
        // A box has right-angle convex edges and flat diagonals: never a valley fold.
        EXPECT_TRUE(std::abs(angle) < 1e-9 || std::abs(angle - M_PI / 2) < 1e-9) << angle;
      }
    }
  }
}

TEST(BuildNet, ConcaveEdgeOfTheLPrismIsAValley) {
  const TriangleMesh mesh = test::l_prism_mesh();
  const MeshTopology topo = build_topology(mesh);
  ASSERT_EQ(mesh.num_faces(), 28);
  int valleys = 0;
  for (const MeshEdge& e : topo.edges) {
    const double a = signed_fold_angle(mesh, e.f0, e.f1);
    EXPECT_NEAR(a, signed_fold_angle(mesh, e.f1, e.f0), 1e-12);  // symmetric in the pair
    if (a < -1e-9) {
      ++valleys;
      EXPECT_NEAR(a, -M_PI / 2, 1e-9);
    }
  }
  EXPECT_EQ(valleys, 1);  // the inner corner of the L
}

TEST(BuildNet, RejectsParentsThatAreNotNeighboursOrFormCycles) {
  const TriangleMesh mesh = test::octahedron_mesh();
  const MeshTopology topo = build_topology(mesh);
  std::vector<int> parent = spanning_tree(mesh, topo, {});
  std::vector<int> far = parent;
  // Face 0 and face 6 of the octahedron share no edge.
  far[6] = 0;
  far[0] = -1;
  EXPECT_THROW(build_net(mesh, topo, far), InputError);
  std::vector<int> cycle(mesh.num_faces(), -1);
  cycle[0] = 1;
  cycle[1] = 0;
  EXPECT_THROW(build_net(mesh, topo, cycle), InputError);
}

TEST(BuildNet, PiecesArePlacedApart) {
  const TriangleMesh mesh = test::box_mesh();
  const MeshTopology topo = build_topology(mesh);
  std::vector<int> parent = spanning_tree(mesh, topo, {});
  // Cut the tree into two pieces.
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (parent[f] >= 0) {
      parent[f] = -1;
      break;
    }
  const Net net = build_net(mesh, topo, parent);
  EXPECT_EQ(net.roots().size(), 2u);
  expect_exact_unfolding(net, topo);
  EXPECT_TRUE(flat_overlaps(net).empty());
}

TEST(FlatOverlap, DetectsOverlapAndIgnoresTouching) {
  const FlatTriangle a{Vec2{0, 0}, Vec2{1, 0}, Vec2{0, 1}};
  const FlatTriangle shares_edge{Vec2{1, 0}, Vec2{1, 1}, Vec2{0, 1}};
  const FlatTriangle shares_corner{Vec2{1, 0}, Vec2{2, 0}, Vec2{2, 1}};
  const FlatTriangle overlapping{Vec2{0.2, 0.2}, Vec2{2, 0.2}, Vec2{0.2, 2}};
  const FlatTriangle inside{Vec2{0.1, 0.1}, Vec2{0.3, 0.1}, Vec2{0.1, 0.3}};
  EXPECT_FALSE(flat_triangles_overlap(a, shares_edge));
  EXPECT_FALSE(flat_triangles_overlap(a, shares_corner));
  EXPECT_TRUE(flat_triangles_overlap(a, overlapping));
  EXPECT_TRUE(flat_triangles_overlap(a, inside));
  EXPECT_TRUE(flat_triangles_overlap(inside, a));
}

TEST(FlatOverlap, FindsTheOverlapsOfAnOverlappingNet) {
  // A DFS net of the L-prism winds around and overlaps; every reported pair really overlaps
  // and every unreported pair really does not (brute force).
  const TriangleMesh mesh = test::l_prism_mesh();
  const MeshTopology topo = build_topology(mesh);
  int nets_with_overlaps = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Net net = build_net(mesh, topo, spanning_tree(mesh, topo, {TreeKind::Random, seed, -1}));
    FlatOverlapOptions o;
    o.shrink_relative = 0;
    const auto pairs = flat_overlaps(net, o);
    if (!pairs.empty()) ++nets_with_overlaps;
    size_t brute = 0;
    for (int a = 0; a < net.num_faces(); ++a)
      for (int b = a + 1; b < net.num_faces(); ++b)
        if (flat_triangles_overlap(net.flat[a], net.flat[b])) ++brute;
    EXPECT_EQ(pairs.size(), brute) << "seed " << seed;
  }
  EXPECT_GT(nets_with_overlaps, 0);
}

}  // namespace
}  // namespace foldkit
