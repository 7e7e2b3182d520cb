#include "foldkit/plotter/plan_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "foldkit/plotter/blade_offset.hpp"
#include "test_helpers.hpp"

namespace foldkit::plotter {
namespace {

double length(const std::vector<Vec2>& pts) {
  double l = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) l += norm(pts[i] - pts[i - 1]);
  return l;
}

std::size_t position_of(const PlannedJob& job, int source_path) {
  for (std::size_t i = 0; i < job.paths.size(); ++i)
    if (job.paths[i].source_path == source_path) return i;
  return job.paths.size();
}

TEST(PlanPaths, ScoresFirstThenHolesBeforeTheirOutline) {
  const CutJob job = cut_job_from_layout(test::two_pieces(), 0, test::material("card-160gsm"));
  const PlannedJob plan = plan_paths(job);
  ASSERT_EQ(plan.paths.size(), job.paths.size());
  // All creases come before any cut.
  bool seen_cut = false;
  for (const PlannedPath& p : plan.paths) {
    if (p.op == PathOp::Cut) seen_cut = true;
    else EXPECT_FALSE(seen_cut) << "score after a cut";
  }
  // Path 2 (the hole) lies inside path 1 (its piece's outline).
  EXPECT_LT(position_of(plan, 2), position_of(plan, 1));
  EXPECT_LE(plan.travel_after_mm, plan.travel_before_mm);
}

TEST(PlanPaths, ClosedLoopsStartNearestAndOvercut) {
  CutJob job;
  job.width_mm = job.height_mm = 100;
  CutPath square;
  square.closed = true;
  square.points = {{10, 10}, {30, 10}, {30, 30}, {10, 30}};
  job.paths = {square};
  PlanOptions o;
  o.start_mm = {31, 31};
  const PlannedJob plan = plan_paths(job, o);
  ASSERT_EQ(plan.paths.size(), 1u);
  const auto& pts = plan.paths[0].points;
  EXPECT_DOUBLE_EQ(pts.front().x, 30);
  EXPECT_DOUBLE_EQ(pts.front().y, 30);
  EXPECT_NEAR(length(pts), 80 + 0.5, 1e-9);  // loop + overcut
  EXPECT_NEAR(plan.travel_after_mm, std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(plan.travel_before_mm, std::hypot(21, 21), 1e-9);
  o.overcut_mm = 0;
  EXPECT_NEAR(length(plan_paths(job, o).paths[0].points), 80, 1e-9);
}

TEST(PlanPaths, OpenPathsMayRunBackwards) {
  CutJob job;
  job.width_mm = job.height_mm = 100;
  CutPath a, b;
  a.op = b.op = PathOp::Score;
  a.points = {{50, 0}, {0, 0}};  // starts far from the origin
  b.points = {{50, 10}, {90, 10}};
  job.paths = {b, a};
  const PlannedJob plan = plan_paths(job);
  ASSERT_EQ(plan.paths.size(), 2u);
  EXPECT_DOUBLE_EQ(plan.paths[0].points.front().x, 0);  // a, reversed
  EXPECT_DOUBLE_EQ(plan.paths[1].points.front().x, 50);
  EXPECT_NEAR(plan.travel_after_mm, 10, 1e-9);
  EXPECT_NEAR(plan.travel_before_mm, std::hypot(50, 10) + std::hypot(40, 10), 1e-9);
  PlanOptions keep;
  keep.optimise_order = false;
  EXPECT_NEAR(plan_paths(job, keep).travel_after_mm, plan.travel_before_mm, 1e-9);
}

TEST(PlanPaths, ShortensTravelOnTheHexagonGrid) {
  const auto layout = read_layout_file(test::data("layout/hexagon-grid.layout.json"));
  const CutJob job = cut_job_from_layout(layout, 0, test::material("card-160gsm"));
  const PlannedJob plan = plan_paths(job);
  ASSERT_EQ(plan.paths.size(), job.paths.size());
  // Shuffled input: nearest neighbour should at least halve the travel.
  EXPECT_LT(plan.travel_after_mm, 0.5 * plan.travel_before_mm)
      << plan.travel_before_mm << " -> " << plan.travel_after_mm;
  // Every hole (12-gon) is cut before the hexagon that holds it.
  for (std::size_t i = 0; i < plan.paths.size(); ++i) {
    const PlannedPath& hole = plan.paths[i];
    if (hole.op != PathOp::Cut) continue;
    const auto& src = job.paths;
    const CutPath* s = nullptr;
    for (const auto& p : src)
      if (p.source_path == hole.source_path) s = &p;
    if (s->points.size() != 12) continue;
    // The outline whose centre is nearest to this hole's centre comes later.
    Vec2 c{0, 0};
    for (const Vec2& p : s->points) c = c + (1.0 / 12) * p;
    for (std::size_t j = 0; j < plan.paths.size(); ++j) {
      const CutPath* o = nullptr;
      for (const auto& p : src)
        if (p.source_path == plan.paths[j].source_path) o = &p;
      if (o->op != PathOp::Cut || o->points.size() != 8) continue;
      Vec2 oc{0, 0};
      for (const Vec2& p : o->points) oc = oc + (1.0 / 8) * p;
      if (norm(oc - c) < 10) {
        EXPECT_GT(j, i) << "outline cut before its hole";
      }
    }
  }
}

TEST(BladeOffset, StraightLineShiftsForward) {
  const auto out = compensate_blade_offset({{0, 0}, {10, 0}}, {0.5, 5, 15});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].x, 0.5, 1e-12);
  EXPECT_NEAR(out[1].x, 10.5, 1e-12);
  EXPECT_NEAR(out[1].y, 0, 1e-12);
}

TEST(BladeOffset, SharpCornerGetsAnArcAroundTheCorner) {
  // Right-angle turn at (10, 0) towards +y.
  const auto out = compensate_blade_offset({{0, 0}, {10, 0}, {10, 10}}, {0.5, 5, 15});
  // start, end of first segment, 5 arc points (90 deg / 15 deg = 6 steps), start of second, end.
  ASSERT_EQ(out.size(), 9u);
  const Vec2 corner{10, 0};
  for (std::size_t i = 1; i + 1 < out.size(); ++i) EXPECT_NEAR(norm(out[i] - corner), 0.5, 1e-9) << i;
  EXPECT_NEAR(out.back().x, 10, 1e-12);
  EXPECT_NEAR(out.back().y, 10.5, 1e-12);
  // Arc points turn monotonically from 0 to 90 degrees.
  double last = -1;
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    const double a = std::atan2(out[i].y - corner.y, out[i].x - corner.x);
    EXPECT_GT(a, last);
    last = a;
  }
}

TEST(BladeOffset, ShallowTurnHasNoArc) {
  const double a = 2.0 * std::numbers::pi / 180;  // 2 degrees, below the 5-degree threshold
  const auto out = compensate_blade_offset({{0, 0}, {10, 0}, {10 + 10 * std::cos(a), 10 * std::sin(a)}}, {0.5, 5, 15});
  EXPECT_EQ(out.size(), 4u);
}

TEST(PlanPaths, BladeOffsetOnlyForBlades) {
  CutJob job = cut_job_from_layout(test::two_pieces(), 0, test::material("card-160gsm"));
  PlanOptions o;
  o.blade_offset_mm = 0.25;
  o.overcut_mm = 0;
  const PlannedJob plan = plan_paths(job, o);
  for (const PlannedPath& p : plan.paths) {
    if (p.tool.kind == ToolKind::ScoringTool) {
      EXPECT_EQ(p.points.size(), 2u);
    }
    if (p.source_path == 2) {
      EXPECT_GT(p.points.size(), 5u);  // the square hole got corner arcs
    }
  }
}

}  // namespace
}  // namespace foldkit::plotter
