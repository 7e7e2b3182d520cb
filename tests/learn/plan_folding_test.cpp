#include "foldkit/learn/plan_folding.hpp"

#include <gtest/gtest.h>

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/fold/certify_segment.hpp"
#include "foldkit/learn/configuration_checker.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include <cmath>
#include "learn_test_models.hpp"

namespace foldkit {
namespace {

Net tetra_star() {
  const TriangleMesh m = testing_models::tetrahedron();
  return build_net(m, build_topology(m), {3, 3, 3, -1});
}

TEST(ConfigurationChecker, FlatAndFoldedAreFreeOverRotationCollides) {
  const Net net = tetra_star();
  const ConfigurationChecker c(net);
  ASSERT_EQ(c.num_hinges(), 3);
  std::vector<double> q(3, 0.0);
  EXPECT_FALSE(c.collides(q.data()));
  q = c.folded();
  EXPECT_FALSE(c.collides(q.data()));
  // Halfway is free too (the linear path of the big-triangle net is free).
  for (double& x : q) x *= 0.5;
  EXPECT_FALSE(c.collides(q.data()));
  // Turning one flap 0.5 rad past its target pokes its apex out through the other flaps.
  q = c.folded();
  q[1] += q[1] > 0 ? 0.5 : -0.5;
  EXPECT_TRUE(c.collides(q.data()));
}

TEST(ConfigurationChecker, PoseMatchesArticulatedNetOnTheLinearPath) {
  const TriangleMesh m = testing_models::shared_model("classic/cube.off");
  const MeshTopology topo = build_topology(m);
  const Net net = build_net(m, topo, spanning_tree(m, topo));
  const ConfigurationChecker c(net);
  const ArticulatedNet an = make_articulated_net(net, 0.0);
  std::vector<Rigid> a, b;
  for (double t : {0.0, 0.3, 1.0}) {
    std::vector<double> q = c.folded();
    for (double& x : q) x *= t;
    c.pose(q.data(), a);
    an.pose(FoldPath::Linear, t, b);
    for (int f = 0; f < net.num_faces(); ++f) {
      for (int k = 0; k < 9; ++k) EXPECT_NEAR(a[f].R[k], b[f].R[k], 1e-12);
      EXPECT_NEAR(a[f].T.x, b[f].T.x, 1e-12);
      EXPECT_NEAR(a[f].T.y, b[f].T.y, 1e-12);
      EXPECT_NEAR(a[f].T.z, b[f].T.z, 1e-12);
    }
  }
}

TEST(PlanFolding, LinearNetIsSolvedByTheStraightLine) {
  const Net net = tetra_star();
  ASSERT_EQ(certify_path(net, FoldPath::Linear).verdict.status, PathVerdict::Status::Free);
  const PlanResult r = plan_folding(net);
  EXPECT_EQ(r.status, PlanResult::Status::StraightLine);
  EXPECT_DOUBLE_EQ(r.foldability, 1.0);
  ASSERT_EQ(r.keyframes.size(), 2u);
  for (double x : r.keyframes.front()) EXPECT_EQ(x, 0.0);
  const ConfigurationChecker c(net);
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(r.keyframes.back()[i], c.folded()[i], 1e-12);
}

TEST(PlanFolding, RrtConnectFindsAValidatedPath) {
  const Net net = tetra_star();
  PlanOptions o;
  o.try_straight_line = false;
  o.stop.seconds = 20;
  const PlanResult r = plan_folding(net, o);
  ASSERT_EQ(r.status, PlanResult::Status::Planned) << r.note;
  EXPECT_TRUE(r.note.empty()) << r.note;
  EXPECT_GT(r.foldability, 0.0);
  EXPECT_LE(r.foldability, 1.0);
  ASSERT_GE(r.keyframes.size(), 2u);
  const ConfigurationChecker c(net);
  for (const auto& k : r.keyframes) EXPECT_FALSE(c.collides(k.data()));
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(r.keyframes.back()[i], c.folded()[i], 1e-9);
}

// Non-linear nets of the cube planned with the certified motion check: every segment of the
// returned path is certified again and free at 200 samples of the planner's state check.
TEST(PlanFolding, CertifiedPlansAreFreeBetweenKeyframes) {
  const TriangleMesh m = testing_models::shared_model("classic/cube.off");
  const MeshTopology topo = build_topology(m);
  int planned = 0;
  for (std::uint64_t seed = 1; seed <= 40 && planned < 2; ++seed) {
    SpanningTreeOptions so;
    so.kind = TreeKind::Random;
    so.seed = seed;
    const Net net = build_net(m, topo, spanning_tree(m, topo, so));
    const ConfigurationChecker c(net);
    if (c.flat_overlaps() || certify_path(net, FoldPath::Linear).verdict.status == PathVerdict::Status::Free) continue;
    PlanOptions o;
    o.stop.seconds = 20;
    o.seed = seed;
    const PlanResult r = plan_folding(net, o);
    if (r.status != PlanResult::Status::Planned) continue;
    ++planned;
    EXPECT_TRUE(r.note.empty()) << r.note;
    const SegmentCertifier sc(net);
    for (size_t i = 0; i + 1 < r.keyframes.size(); ++i) {
      const auto& a = r.keyframes[i];
      const auto& b = r.keyframes[i + 1];
      EXPECT_EQ(sc.certify(a.data(), b.data()).status, SegmentVerdict::Status::Free);
      std::vector<double> q(a.size());
      for (int k = 0; k <= 200; ++k) {
        for (size_t j = 0; j < q.size(); ++j) q[j] = a[j] + (b[j] - a[j]) * k / 200.0;
        EXPECT_FALSE(c.collides(q.data())) << "seed " << seed << " segment " << i << " sample " << k;
      }
    }
  }
  EXPECT_EQ(planned, 2);
}

TEST(PlanFolding, OverlappingNetIsRejected) {
  // A random tree of the star that overlaps flat is not planned.
  const TriangleMesh m = testing_models::shared_model("classic/star.off");
  const MeshTopology topo = build_topology(m);
  int tried = 0;
  for (std::uint64_t s = 1; s <= 50; ++s) {
    SpanningTreeOptions so;
    so.kind = TreeKind::Random;
    so.seed = s;
    const Net net = build_net(m, topo, spanning_tree(m, topo, so));
    const ConfigurationChecker c(net);
    if (!c.flat_overlaps()) continue;
    ++tried;
    EXPECT_EQ(plan_folding(net).status, PlanResult::Status::InvalidNet);
    break;
  }
  EXPECT_EQ(tried, 1);
}

}  // namespace
}  // namespace foldkit
