#include "foldkit/layout/seam_label.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foldkit {
namespace {

TEST(SeamLabelText, LettersAreBijectiveBase26) {
  EXPECT_EQ(seam_label_text(0, true), "A");
  EXPECT_EQ(seam_label_text(25, true), "Z");
  EXPECT_EQ(seam_label_text(26, true), "AA");
  EXPECT_EQ(seam_label_text(51, true), "AZ");
  EXPECT_EQ(seam_label_text(52, true), "BA");
  EXPECT_EQ(seam_label_text(701, true), "ZZ");
  EXPECT_EQ(seam_label_text(702, true), "AAA");
  EXPECT_EQ(seam_label_text(0, false), "1");
  EXPECT_EQ(seam_label_text(41, false), "42");
}

TEST(ReadsDifferentlyRotated, FlagsOnlyLabelsThatTurnIntoAnother) {
  for (const char* s : {"6", "9", "66", "99", "18", "81", "86", "16", "M", "W", "MM", "NOW"})
    EXPECT_TRUE(reads_differently_rotated(s)) << s;
  EXPECT_FALSE(reads_differently_rotated("MW"));  // turns into itself
  for (const char* s : {"8", "88", "69", "96", "1", "11", "0", "7", "12", "A", "B", "SOS", "NOON", "10"})
    EXPECT_FALSE(reads_differently_rotated(s)) << s;
}

// The text box (estimated) lies inside the triangle.
void expect_inside(Vec2 a, Vec2 b, Vec2 c, const LabelPlacement& p, double width_em) {
  const double w = width_em * p.size_mm, h = kCapHeightEm * p.size_mm;
  const Vec2 up{p.along.y, -p.along.x};  // y-down frame: up is along rotated by -90 degrees
  auto side = [](Vec2 p0, Vec2 p1, Vec2 q) { return cross(p1 - p0, q - p0); };
  const double orient = side(a, b, c);
  for (double sx : {-0.5, 0.5})
    for (double sy : {-0.5, 0.5}) {
      const Vec2 q = p.center + (sx * w) * p.along + (sy * h) * up;
      EXPECT_GT(side(a, b, q) * orient, 0);
      EXPECT_GT(side(b, c, q) * orient, 0);
      EXPECT_GT(side(c, a, q) * orient, 0);
    }
}

TEST(PlaceLabel, FitsInsideTheFaceWithItsFootTowardsTheEdge) {
  const struct {
    Vec2 a, b, c;
  } tris[] = {
      {{0, 0}, {30, 0}, {15, 20}}, {{0, 0}, {30, 0}, {-10, 8}}, {{5, 5}, {5, 25}, {-10, 15}}, {{0, 0}, {8, 0}, {4, 3}}};
  for (const auto& t : tris) {
    const LabelPlacement p = place_label_along_edge(t.a, t.b, t.c, 1.5, 0.5, 4.5);
    ASSERT_TRUE(p.fits);
    expect_inside(t.a, t.b, t.c, p, 1.5);
    // Reading direction parallel to the edge; the text's up side points into the face.
    const Vec2 e = t.b - t.a;
    EXPECT_NEAR(std::abs(cross(e, p.along)) / norm(e), 0, 1e-9);
    const Vec2 up{p.along.y, -p.along.x};
    EXPECT_GT(dot(up, t.c - t.a), 0);
    EXPECT_NEAR(p.angle_deg, std::atan2(p.along.y, p.along.x) * 180 / M_PI, 1e-9);
  }
  // A big face gets the maximum size, a small one a smaller size.
  EXPECT_DOUBLE_EQ(place_label_along_edge({0, 0}, {100, 0}, {50, 80}, 1, 1, 4.5).size_mm, 4.5);
  const LabelPlacement small = place_label_along_edge({0, 0}, {8, 0}, {4, 3}, 1.5, 0.5, 4.5);
  EXPECT_LT(small.size_mm, 4.5);
  EXPECT_FALSE(place_label_along_edge({0, 0}, {1, 0}, {0.5, 0.2}, 2, 1.2, 4.5).fits);
}

}  // namespace
}  // namespace foldkit
