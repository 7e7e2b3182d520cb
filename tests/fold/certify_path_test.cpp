#include "foldkit/fold/certify_path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "test_meshes.hpp"

namespace foldkit {
namespace {

Net net_of(const TriangleMesh& mesh, TreeKind kind, std::uint64_t seed) {
  const MeshTopology topo = build_topology(mesh);
  return build_net(mesh, topo, spanning_tree(mesh, topo, {kind, seed, -1}));
}

TEST(Pose, EndsOnTheMeshAndStartsFlat) {
  const Net net = net_of(test::l_prism_mesh(), TreeKind::BreadthFirst, 1);
  const ArticulatedNet an = make_articulated_net(net, 0);
  for (FoldPath path : {FoldPath::Linear, FoldPath::Uniform}) {
    std::vector<Rigid> pose;
    an.pose(path, 1.0, pose);
    for (int f = 0; f < net.num_faces(); ++f) {
      const Triangle3 t = transform(pose[f], an.rest[f]);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(norm(t[k] - an.rest[f][k]), 0, 1e-9);
    }
    an.pose(path, 0.0, pose);
    // Flat: every corner in the root's plane, and distances between corners match the layout.
    const int root = net.roots()[0];
    const Vec3 n = normalized(cross(an.rest[root][1] - an.rest[root][0], an.rest[root][2] - an.rest[root][0]));
    for (int f = 0; f < net.num_faces(); ++f) {
      const Triangle3 t = transform(pose[f], an.rest[f]);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(dot(t[k] - an.rest[root][0], n), 0, 1e-9);
        const Vec3 d3 = t[k] - transform(pose[root], an.rest[root])[0];
        const Vec2 d2 = net.flat[f][k] - net.flat[root][0];
        EXPECT_NEAR(norm(d3), norm(d2), 1e-9);
      }
    }
  }
}

TEST(Pose, UniformPathStopsEachHingeAtItsTarget) {
  const Net net = net_of(test::l_prism_mesh(), TreeKind::DepthFirst, 1);
  const ArticulatedNet an = make_articulated_net(net, 0);
  for (int f = 0; f < net.num_faces(); ++f) {
    if (net.parent[f] < 0) continue;
    const double stop = std::abs(an.theta[f]) / an.max_abs_theta;
    EXPECT_NEAR(an.progress(FoldPath::Uniform, f, stop), 1.0, 1e-12);
    if (stop > 0.01) {
      EXPECT_LT(an.progress(FoldPath::Uniform, f, 0.5 * stop), 1.0);
    }
    EXPECT_DOUBLE_EQ(an.rate(FoldPath::Uniform, f, std::min(1.0, stop + 1e-9), 1.0), 0.0);
  }
}

TEST(CertifyPath, ConvexBoxNetsFoldLinearly) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Net net = net_of(test::box_mesh(10, 15, 20), TreeKind::SteepestEdge, seed);
    const CertifyResult r = certify_path(net, FoldPath::Linear);
    if (!r.flat_overlaps.empty()) continue;
    EXPECT_EQ(r.verdict.status, PathVerdict::Status::Free) << "seed " << seed << " " << r.verdict.note;
    EXPECT_GT(r.verdict.intervals, 0);
  }
}

TEST(CertifyPath, FlatOverlapIsACollisionAtTimeZero) {
  const TriangleMesh mesh = test::l_prism_mesh();
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Net net = net_of(mesh, TreeKind::Random, seed);
    const CertifyResult r = certify_path(net, FoldPath::Linear);
    if (r.flat_overlaps.empty()) continue;
    EXPECT_EQ(r.verdict.status, PathVerdict::Status::Collides);
    EXPECT_EQ(r.verdict.time, 0.0);
    return;
  }
  FAIL() << "no overlapping L-prism net among 50 random trees";
}

// A net that folds through itself: a strip of the box unfolded so that two flaps swing
// into the same space. Built from a DFS tree of a long box; searched over seeds so the test
// does not depend on one tree.
TEST(CertifyPath, FindsMidPathCollisionsThatSamplingAlsoSees) {
  const TriangleMesh mesh = test::l_prism_mesh(40, 8);
  int mid_path = 0;
  for (std::uint64_t seed = 1; seed <= 200 && mid_path < 3; ++seed) {
    const Net net = net_of(mesh, TreeKind::Random, seed);
    const CertifyResult s = sample_path(net, FoldPath::Linear, 400);
    if (s.verdict.status != PathVerdict::Status::Collides || s.verdict.time == 0) continue;
    const CertifyResult c = certify_path(net, FoldPath::Linear);
    EXPECT_EQ(c.verdict.status, PathVerdict::Status::Collides) << "seed " << seed;
    EXPECT_GT(c.verdict.time, 0);
    ++mid_path;
  }
  EXPECT_GT(mid_path, 0);
}

TEST(CertifyPath, CountsCollidingPairsWhenAsked) {
  const TriangleMesh mesh = test::l_prism_mesh(40, 8);
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Net net = net_of(mesh, TreeKind::Random, seed);
    CertifyOptions all;
    all.stop_at_first_collision = false;
    const CertifyResult many = certify_path(net, FoldPath::Linear, all);
    if (many.flat_overlaps.size() || many.collisions.size() < 2) continue;
    const CertifyResult first = certify_path(net, FoldPath::Linear);
    EXPECT_GE(first.collisions.size(), 1u);
    EXPECT_LT(first.collisions.size(), many.collisions.size());
    EXPECT_LE(many.verdict.time, first.verdict.time + 1e-12);
    return;
  }
  FAIL() << "no net with two colliding pairs among 200 random trees";
}

}  // namespace
}  // namespace foldkit
