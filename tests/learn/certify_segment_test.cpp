// The planner's certified motion validator (fold/certify_segment.hpp). Lives with the learn
// tests because its only user is the planner; it is checked against ConfigurationChecker (the
// planner's state check) sampled densely along the same segments.
#include "foldkit/fold/certify_segment.hpp"

#include <gtest/gtest.h>

#include <random>

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/learn/configuration_checker.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "learn_test_models.hpp"

namespace foldkit {
namespace {

Net tetra_star() {
  const TriangleMesh m = testing_models::tetrahedron();
  return build_net(m, build_topology(m), {3, 3, 3, -1});
}

// Dense sampling with the planner's state check: any sampled collision refutes a Free verdict.
bool sampled_collision(const ConfigurationChecker& c, const std::vector<double>& q0, const std::vector<double>& q1,
                       int samples) {
  std::vector<double> q(q0.size());
  for (int k = 0; k <= samples; ++k) {
    const double s = double(k) / samples;
    for (size_t i = 0; i < q.size(); ++i) q[i] = q0[i] + s * (q1[i] - q0[i]);
    if (c.collides(q.data())) return true;
  }
  return false;
}

TEST(CertifySegment, LinearPathOfAFreeNetIsFree) {
  const Net net = tetra_star();
  ASSERT_EQ(certify_path(net, FoldPath::Linear).verdict.status, PathVerdict::Status::Free);
  const SegmentCertifier sc(net);
  const ConfigurationChecker c(net);
  const std::vector<double> flat(sc.num_hinges(), 0.0), folded = c.folded();
  const SegmentVerdict v = sc.certify(flat.data(), folded.data());
  EXPECT_EQ(v.status, SegmentVerdict::Status::Free) << to_string(v.status) << " at " << v.s;
  EXPECT_EQ(sc.hinge_faces(), c.hinge_faces());
}

TEST(CertifySegment, OverturningAFlapCollides) {
  const Net net = tetra_star();
  const SegmentCertifier sc(net);
  const ConfigurationChecker c(net);
  std::vector<double> q0 = c.folded(), q1 = q0;
  for (double& x : q0) x *= 0.5;
  q1[1] += q1[1] > 0 ? 0.5 : -0.5;  // past its target: pokes through the other flaps
  ASSERT_TRUE(c.collides(q1.data()));
  const SegmentVerdict v = sc.certify(q0.data(), q1.data());
  EXPECT_EQ(v.status, SegmentVerdict::Status::Collides);
  EXPECT_GT(v.s, 0.0);
  EXPECT_LE(v.s, 1.0);
}

// Random segments on a cube net: Free is never refuted by dense sampling, and a segment whose
// end collides is never Free. Over several seeds so the test does not hinge on one draw.
TEST(CertifySegment, NeverFreeWhereSamplingFindsACollision) {
  const TriangleMesh m = testing_models::shared_model("classic/cube.off");
  const MeshTopology topo = build_topology(m);
  const Net net = build_net(m, topo, spanning_tree(m, topo));
  const SegmentCertifier sc(net);
  const ConfigurationChecker c(net);
  const int h = sc.num_hinges();
  int free = 0, collides = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 15; ++trial) {
      std::vector<double> q0 = c.folded(), q1(h);
      const double t = 0.2 + 0.6 * (0.5 + 0.5 * u(rng));
      for (int i = 0; i < h; ++i) q0[i] *= t;
      for (int i = 0; i < h; ++i) q1[i] = q0[i] + 0.8 * u(rng);
      if (c.collides(q0.data())) continue;
      const SegmentVerdict v = sc.certify(q0.data(), q1.data());
      if (v.status == SegmentVerdict::Status::Free) {
        ++free;
        EXPECT_FALSE(sampled_collision(c, q0, q1, 400)) << "seed " << seed << " trial " << trial;
      } else if (v.status == SegmentVerdict::Status::Collides) {
        ++collides;
      }
      if (c.collides(q1.data())) {
        EXPECT_NE(v.status, SegmentVerdict::Status::Free);
      }
    }
  }
  // Both outcomes occur, or the test proves nothing.
  EXPECT_GT(free, 0);
  EXPECT_GT(collides, 0);
}

}  // namespace
}  // namespace foldkit
