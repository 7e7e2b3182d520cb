// The hand-written triangle distance (the certifier's narrow phase) against CGAL's exact
// triangle-triangle squared distance and intersection test, on random and near-degenerate pairs.
#include "foldkit/fold/triangle_distance.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace foldkit {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

K::Triangle_3 to_cgal(const Triangle3& t) {
  return {K::Point_3(t[0].x, t[0].y, t[0].z), K::Point_3(t[1].x, t[1].y, t[1].z), K::Point_3(t[2].x, t[2].y, t[2].z)};
}

double exact_distance(const Triangle3& a, const Triangle3& b) {
  const K::Triangle_3 ca = to_cgal(a), cb = to_cgal(b);
  if (CGAL::do_intersect(ca, cb)) return 0.0;
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(ca, cb)));
}

// Pairs of every kind the certifier meets: far apart, interpenetrating, sharing a corner,
// coplanar, in parallel planes, with parallel or nearly parallel edges, small against big.
struct PairMaker {
  std::mt19937 rng;
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  explicit PairMaker(unsigned seed) : rng(seed) {}
  Vec3 point() { return {u(rng), u(rng), u(rng)}; }
  Triangle3 triangle() { return {point(), point(), point()}; }

  std::pair<Triangle3, Triangle3> make(int kind) {
    Triangle3 a = triangle(), b = triangle();
    switch (kind % 7) {
      case 0: break;  // generic, often overlapping
      case 1: {       // b moved away along a random direction
        const Vec3 d = point();
        for (Vec3& q : b) q = q + 2.0 * d;
        break;
      }
      case 2: b[0] = a[1]; break;  // shared corner (then offset a little)
      case 3: {                    // coplanar: both in z = 0, b shifted
        for (Vec3& q : a) q.z = 0;
        for (Vec3& q : b) q = Vec3{q.x + 1.2 * u(rng), q.y, 0};
        break;
      }
      case 4: {  // parallel planes, b above a
        for (Vec3& q : a) q.z = 0;
        const double z = 0.05 + 0.5 * std::abs(u(rng));
        for (Vec3& q : b) q.z = z;
        break;
      }
      case 5: {  // b's edge parallel to a's edge, offset
        const Vec3 off = 0.3 * point();
        b[0] = a[0] + off;
        b[1] = a[1] + off;
        break;
      }
      case 6: {  // nearly parallel edges, around the fast routine's switch to brute force
        const Vec3 off = 0.3 * point();
        const double tilt = std::pow(10.0, -1.0 - 5.0 * std::abs(u(rng)));
        b[0] = a[0] + off;
        b[1] = a[1] + off + tilt * point();
        break;
      }
    }
    if ((kind / 7) % 2 == 1) {  // shrink one towards its centroid: small against big, slivers
      const Vec3 c = (1.0 / 3.0) * (b[0] + b[1] + b[2]);
      for (Vec3& q : b) q = c + 0.05 * (q - c);
    }
    return {a, b};
  }
};

TEST(TriangleDistance, MatchesCgalExactDistanceOnRandomPairs) {
  int mismatches = 0, disjoint = 0, touching = 0;
  std::string first;
  for (int seed = 1; seed <= 4; ++seed) {
    PairMaker maker(static_cast<unsigned>(seed));
    for (int k = 0; k < 6000; ++k) {
      const auto [a, b] = maker.make(k);
      const double exact = exact_distance(a, b);
      const double fast = triangle_distance(a, b);
      const double reference = triangle_distance_reference(a, b);
      (exact > 0 ? disjoint : touching) += 1;
      // 1e-9 of the unit scale: far below the certifier's rounding margin and contact tolerance.
      if (std::abs(fast - exact) > 1e-9 || std::abs(reference - exact) > 1e-9) {
        if (first.empty())
          first = "seed " + std::to_string(seed) + " pair " + std::to_string(k) + ": exact " + std::to_string(exact) +
                  ", fast " + std::to_string(fast) + ", reference " + std::to_string(reference);
        ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << first;
  // The pair maker must really produce both kinds, or the comparison proves little.
  EXPECT_GT(disjoint, 5000);
  EXPECT_GT(touching, 2000);
}

TEST(TriangleDistance, TouchingAndSeparatedByHand) {
  const Triangle3 a{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}};
  // Straight above a's corner region: distance is the height.
  const Triangle3 above{Vec3{0.1, 0.1, 0.5}, Vec3{0.2, 0.1, 0.7}, Vec3{0.1, 0.2, 0.9}};
  EXPECT_NEAR(triangle_distance(a, above), 0.5, 1e-12);
  // Crossing a's interior (an X through the plane, no corner inside the other): 0.
  const Triangle3 through{Vec3{0.2, 0.2, -1}, Vec3{0.3, 0.2, 1}, Vec3{5, 5, 0.1}};
  EXPECT_EQ(triangle_distance(a, through), 0.0);
  // Sharing only a corner: 0.
  const Triangle3 corner{Vec3{1, 0, 0}, Vec3{2, 0, 1}, Vec3{2, 1, 0}};
  EXPECT_EQ(triangle_distance(a, corner), 0.0);
  // Edge to edge across a gap of 0.25 along x.
  const Triangle3 beside{Vec3{1.25, -0.5, 0.0}, Vec3{2, 0, 0.3}, Vec3{1.25, 0.5, 0.0}};
  EXPECT_NEAR(triangle_distance(a, beside), 0.25, 1e-12);
}

}  // namespace
}  // namespace foldkit
