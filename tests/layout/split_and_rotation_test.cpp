#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "foldkit/error.hpp"
#include "foldkit/layout/best_rotation.hpp"
#include "foldkit/layout/split_to_fit.hpp"

namespace foldkit {
namespace {

TEST(SplitToFit, CutsAPathIntoTheFewestFittingSubtrees) {
  // A path 0 <- 1 <- ... <- 9; a piece fits when it has at most 3 faces.
  std::vector<int> parent{-1};
  for (int i = 1; i < 10; ++i) parent.push_back(i - 1);
  int cuts = 0;
  const auto fits = [](const std::vector<int>& faces) { return faces.size() <= 3; };
  const std::vector<int> out = split_to_fit(parent, fits, &cuts);
  EXPECT_EQ(cuts, 3);  // ceil(10 / 3) = 4 pieces
  // Every remaining link is an original link; every piece fits.
  std::vector<int> size(10, 0);
  for (int f = 0; f < 10; ++f) {
    if (out[f] >= 0) {
      EXPECT_EQ(out[f], parent[f]);
    }
    int r = f;
    while (out[r] >= 0) r = out[r];
    ++size[r];
  }
  for (int s : size) EXPECT_LE(s, 3);
}

TEST(SplitToFit, MakesOneCutWhenItLeavesTwoFittingParts) {
  // Faces on a line: the root at 0, a chain of four near it (0.1 .. 0.4), a chain of two far away
  // (3, 3.1); a piece fits when it spans at most 2. Cutting the largest fitting subtree (the
  // near chain) would leave the root with the far chain, which does not fit: three pieces.
  const std::vector<int> parent{-1, 0, 0, 1, 3, 2, 4};
  const std::vector<double> x{0, 0.1, 3, 0.2, 0.3, 3.1, 0.4};
  const auto fits = [&](const std::vector<int>& faces) {
    double lo = 1e9, hi = -1e9;
    for (int f : faces) lo = std::min(lo, x[f]), hi = std::max(hi, x[f]);
    return hi - lo <= 2;
  };
  int cuts = 0;
  const std::vector<int> out = split_to_fit(parent, fits, &cuts);
  EXPECT_EQ(cuts, 1);
  EXPECT_EQ(out[2], -1);  // the far chain is the piece cut off
}

TEST(SplitToFit, LeavesFittingTreesAloneAndRefusesHugeFaces) {
  const std::vector<int> parent{-1, 0, 0, 1};
  int cuts = -1;
  EXPECT_EQ(split_to_fit(
                parent, [](const std::vector<int>&) { return true; }, &cuts),
            parent);
  EXPECT_EQ(cuts, 0);
  EXPECT_THROW(split_to_fit(parent, [](const std::vector<int>& f) { return f.size() < 1; }), UsageError);
}

TEST(BestRotation, TurnsADiagonalStripToFit) {
  // A 100 x 10 strip at 30 degrees: its axis-aligned box is ~91.6 x 58.7.
  std::vector<Vec2> pts;
  const double a = 30 * M_PI / 180;
  for (Vec2 p : {Vec2{0, 0}, Vec2{100, 0}, Vec2{100, 10}, Vec2{0, 10}})
    pts.push_back({std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y});
  const RotationFit at0 = fit_rotation(pts, 1.0, 120, 20, 180);  // only 0 degrees tried
  EXPECT_FALSE(at0.fits);
  const RotationFit best = fit_rotation(pts, 1.0, 120, 20, 5);
  EXPECT_TRUE(best.fits);
  EXPECT_NEAR(best.angle_deg, 150, 1e-9);  // -30 degrees
  EXPECT_NEAR(best.width, 100, 1e-9);
  EXPECT_NEAR(best.height, 10, 1e-9);
  // The largest scale with rotation is at least the one without.
  const RotationFit s0 = max_scale_rotation(pts, 120, 20, 180), s5 = max_scale_rotation(pts, 120, 20, 5);
  EXPECT_GE(s5.scale, s0.scale);
  EXPECT_NEAR(s5.scale, 1.2, 1e-9);
  EXPECT_LE(s5.width, 120 + 1e-9);
  EXPECT_LE(s5.height, 20 + 1e-9);
}

}  // namespace
}  // namespace foldkit
