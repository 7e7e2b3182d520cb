#include "foldkit/layout/glue_tab.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foldkit {
namespace {

TEST(ConvexInteriorsOverlap, TouchingIsNotOverlap) {
  const std::vector<Vec2> a{{0, 0}, {1, 0}, {0, 1}};
  const std::vector<Vec2> shares_edge{{1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vec2> shares_corner{{1, 0}, {2, 0}, {2, 1}};
  EXPECT_FALSE(convex_interiors_overlap(a, shares_edge));
  EXPECT_FALSE(convex_interiors_overlap(a, shares_corner));
  const std::vector<Vec2> far{{5, 5}, {6, 5}, {5, 6}};
  EXPECT_FALSE(convex_interiors_overlap(a, far));
}

TEST(ConvexInteriorsOverlap, DetectsOverlapInEitherOrientation) {
  const std::vector<Vec2> a{{0, 0}, {1, 0}, {0, 1}};
  const std::vector<Vec2> b{{0.4, 0.4}, {2, 0.4}, {0.4, 2}};
  EXPECT_TRUE(convex_interiors_overlap(a, b));
  const std::vector<Vec2> b_cw{{0.4, 0.4}, {0.4, 2}, {2, 0.4}};
  EXPECT_TRUE(convex_interiors_overlap(a, b_cw));
  const std::vector<Vec2> inside{{0.1, 0.1}, {0.2, 0.1}, {0.1, 0.2}};
  EXPECT_TRUE(convex_interiors_overlap(a, inside));
  EXPECT_TRUE(convex_interiors_overlap(inside, a));
  // A hair across the shared edge is an overlap: the test is exact, not toleranced.
  const std::vector<Vec2> hair{{1 - 1e-12, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(convex_interiors_overlap(a, hair));
}

TEST(TabTrapezoid, PointsAwayFromItsFaceWithTheGivenAngles) {
  const Vec2 a{0, 0}, b{10, 0}, inside{4, 5};
  const double angle = 40 * M_PI / 180;
  const auto t = tab_trapezoid(a, b, inside, 3, angle, angle);
  EXPECT_DOUBLE_EQ(t[0].x, 0);
  EXPECT_DOUBLE_EQ(t[3].x, 10);
  EXPECT_NEAR(t[1].y, -3, 1e-12);
  EXPECT_NEAR(t[2].y, -3, 1e-12);
  EXPECT_NEAR(std::atan2(-t[1].y, t[1].x), angle, 1e-12);
  EXPECT_NEAR(std::atan2(-t[2].y, 10 - t[2].x), angle, 1e-12);
  // Flipping the face flips the tab.
  const auto u = tab_trapezoid(a, b, Vec2{4, -5}, 3, angle, angle);
  EXPECT_NEAR(u[1].y, 3, 1e-12);
}

TEST(TabTrapezoid, MaxHeightKeepsTheTop) {
  const double a = 45 * M_PI / 180;
  const double h = max_tab_height(10, a, a, 0.15);
  EXPECT_NEAR(h, 10 * 0.85 / 2, 1e-12);
  const auto t = tab_trapezoid({0, 0}, {10, 0}, {5, 5}, h, a, a);
  EXPECT_NEAR(norm(t[2] - t[1]), 1.5, 1e-9);
}

TEST(InsetConvex, MovesEveryEdgeInwards) {
  const std::vector<Vec2> sq{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  for (const auto& poly : {sq, std::vector<Vec2>(sq.rbegin(), sq.rend())}) {
    const auto in = inset_convex(poly, 0.1);
    ASSERT_EQ(in.size(), 4u);
    for (const Vec2& p : in) {
      EXPECT_NEAR(std::min(p.x, 2 - p.x), 0.1, 1e-12);
      EXPECT_NEAR(std::min(p.y, 2 - p.y), 0.1, 1e-12);
    }
  }
}

TEST(CornerAngle, OfARightTriangle) {
  const std::array<Vec2, 3> t{Vec2{0, 0}, Vec2{1, 0}, Vec2{0, 1}};
  EXPECT_NEAR(corner_angle(t, 0), M_PI / 2, 1e-12);
  EXPECT_NEAR(corner_angle(t, 1), M_PI / 4, 1e-12);
}

}  // namespace
}  // namespace foldkit
