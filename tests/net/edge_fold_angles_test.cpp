// build_net with the per-edge fold angles of a search (edge_fold_angles) must build the very net
// it builds without them: same angles to the bit, same flat layout.
#include <gtest/gtest.h>

#include <random>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"

namespace foldkit {
namespace {

TEST(EdgeFoldAngles, BuildTheSameNetsAsAnglesComputedPerCrease) {
  for (const TriangleMesh& mesh : {make_icosphere(2), make_grid_box(3), make_fish()}) {
    const MeshTopology topo = build_topology(mesh);
    const std::vector<double> angles = edge_fold_angles(mesh, topo);
    ASSERT_EQ(angles.size(), static_cast<size_t>(topo.num_edges()));
    std::mt19937_64 rng(3);
    for (int trial = 0; trial < 10; ++trial) {
      SpanningTreeOptions so;
      so.kind = trial % 2 ? TreeKind::Random : TreeKind::SteepestEdge;
      so.seed = rng();
      const std::vector<int> parent = spanning_tree(mesh, topo, so);
      const Net plain = build_net(mesh, topo, parent);
      const Net cached = build_net(mesh, topo, parent, 10.0, &angles);
      EXPECT_EQ(plain.fold_angle, cached.fold_angle);
      EXPECT_EQ(plain.parent_edge, cached.parent_edge);
      for (int f = 0; f < mesh.num_faces(); ++f)
        for (int k = 0; k < 3; ++k) {
          EXPECT_EQ(plain.flat[f][k].x, cached.flat[f][k].x);
          EXPECT_EQ(plain.flat[f][k].y, cached.flat[f][k].y);
        }
    }
  }
}

// The angle does not depend on which face is the parent (the lookup relies on it).
TEST(EdgeFoldAngles, AreTheSameEitherWayRound) {
  const TriangleMesh mesh = make_fish();
  const MeshTopology topo = build_topology(mesh);
  for (const MeshEdge& e : topo.edges)
    EXPECT_EQ(signed_fold_angle(mesh, e.f0, e.f1), signed_fold_angle(mesh, e.f1, e.f0));
}

}  // namespace
}  // namespace foldkit
