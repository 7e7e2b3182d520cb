// pack_items: items never overlap (exact, with the blade gap), stay in the region, take no more
// pages than one each and no fewer than the area bound; own-page items get pages of their own.
#include "foldkit/layout/pack_pages.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "foldkit/error.hpp"
#include "foldkit/layout/best_rotation.hpp"
#include "foldkit/layout/glue_tab.hpp"

namespace foldkit {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;

// Exact (Epeck) test whether two convex polygons' interiors meet: fan triangles of both,
// intersections of positive area.
bool exact_interiors_meet(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  auto fan = [](const std::vector<Vec2>& p) {
    std::vector<EK::Triangle_2> out;
    for (std::size_t i = 1; i + 1 < p.size(); ++i)
      out.emplace_back(EK::Point_2(p[0].x, p[0].y), EK::Point_2(p[i].x, p[i].y), EK::Point_2(p[i + 1].x, p[i + 1].y));
    return out;
  };
  for (const auto& s : fan(a))
    for (const auto& t : fan(b)) {
      if (s.is_degenerate() || t.is_degenerate()) continue;
      const auto r = CGAL::intersection(s, t);
      if (!r) continue;
      if (const auto* tri = boost::get<EK::Triangle_2>(&*r); tri && tri->area() != 0) return true;
      if (const auto* v = boost::get<std::vector<EK::Point_2>>(&*r); v && v->size() >= 3) return true;
    }
  return false;
}

std::vector<Vec2> placed(const std::vector<Vec2>& poly, const PackPlacement& pl) {
  std::vector<Vec2> out;
  for (const Vec2& p : poly) out.push_back(rotate_deg(p, pl.rotation_deg) + pl.offset);
  return out;
}

std::vector<PackItem> random_items(std::uint32_t seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> size(5, 60), angle(0, 2 * M_PI), count(0, 1);
  std::vector<PackItem> items;
  for (int i = 0; i < n; ++i) {
    PackItem it;
    // An L of two convex parts, or a single convex blob.
    const double s = size(rng);
    std::vector<Vec2> pts;
    for (int k = 0; k < 7; ++k) {
      const double a = angle(rng);
      pts.push_back({s * std::cos(a), 0.6 * s * std::sin(a)});
    }
    it.polygons.push_back(convex_hull_points(pts));
    if (count(rng) < 0.5) it.polygons.push_back({{0, 0}, {s, 0}, {s, 0.2 * s}, {0.1 * s, 0.2 * s}});
    items.push_back(std::move(it));
  }
  return items;
}

void expect_packed(const std::vector<PackItem>& items, const PackOptions& o, const PackResult& r) {
  ASSERT_EQ(r.placements.size(), items.size());
  // Grown by the gap's inscribed part, no item meets another: they keep the gap apart.
  const double d = 0.999 * o.gap_mm * std::cos(M_PI / 8);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const PackPlacement& pi = r.placements[i];
    ASSERT_GE(pi.page, 0);
    ASSERT_LT(pi.page, r.pages);
    for (const auto& poly : items[i].polygons)
      for (const Vec2& q : placed(poly, pi)) {
        EXPECT_GE(q.x, -1e-9);
        EXPECT_GE(q.y, -1e-9);
        EXPECT_LE(q.x, o.width + 1e-9);
        EXPECT_LE(q.y, o.height + 1e-9);
      }
    for (std::size_t j = i + 1; j < items.size(); ++j) {
      if (r.placements[j].page != pi.page) continue;
      for (const auto& a : items[i].polygons)
        for (const auto& b : items[j].polygons)
          EXPECT_FALSE(exact_interiors_meet(grow_convex(placed(a, pi), d), placed(b, r.placements[j])))
              << "items " << i << " and " << j << " closer than the gap";
    }
  }
  EXPECT_GE(r.pages, r.lower_bound);
  EXPECT_LE(r.pages, static_cast<int>(items.size()));
}

TEST(PackItems, RandomItemsNeverOverlapAndSharepages) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const auto items = random_items(seed, 14);
    PackOptions o;
    o.width = 190;
    o.height = 250;
    const PackResult r = pack_items(items, o);
    expect_packed(items, o, r);
    EXPECT_LT(r.pages, static_cast<int>(items.size())) << "seed " << seed;
  }
}

TEST(PackItems, SmallItemsFillOnePageAndTheBoundIsMet) {
  // 40 hexagons of 13 x 10 mm (glue strips) on a 100 x 100 region: 20 % of it by area.
  std::vector<PackItem> items(40);
  for (auto& it : items) it.polygons.push_back({{0, 0}, {5, 5}, {8, 5}, {13, 0}, {8, -5}, {5, -5}});
  PackOptions o;
  o.width = 100;
  o.height = 100;
  const PackResult r = pack_items(items, o);
  expect_packed(items, o, r);
  EXPECT_EQ(r.pages, 1);
  EXPECT_EQ(r.lower_bound, 1);
}

TEST(PackItems, OwnPageItemsKeepAPageEachAndSmallOnesFillTheGaps) {
  std::vector<PackItem> items(3);
  for (auto& it : items) {
    it.polygons.push_back({{0, 0}, {60, 0}, {60, 40}, {0, 40}});
    it.own_page = true;
  }
  for (int k = 0; k < 5; ++k) items.push_back({{{{0, 0}, {10, 0}, {10, 6}, {0, 6}}}, false});
  PackOptions o;
  o.width = 100;
  o.height = 100;
  const PackResult r = pack_items(items, o);
  expect_packed(items, o, r);
  EXPECT_EQ(r.pages, 3);
  EXPECT_EQ(r.placements[0].page, 0);
  EXPECT_EQ(r.placements[1].page, 1);
  EXPECT_EQ(r.placements[2].page, 2);
}

TEST(PackItems, RotatesToFitAndRefusesWhatNeverFits) {
  // A 90 x 20 bar fits a 30 x 100 region only turned by 90 degrees.
  std::vector<PackItem> items{{{{{0, 0}, {90, 0}, {90, 20}, {0, 20}}}, false}};
  PackOptions o;
  o.width = 30;
  o.height = 100;
  const PackResult r = pack_items(items, o);
  expect_packed(items, o, r);
  EXPECT_NEAR(std::fmod(r.placements[0].rotation_deg, 180.0), 90.0, 1e-9);
  o.height = 50;
  EXPECT_THROW(pack_items(items, o), UsageError);
}

// Regression: the orientation of a grown polygon (a hull with nearly collinear corners) was
// read off its first three corners, which could flip it and report no overlap.
TEST(ConvexInteriorsOverlap, GrownPolygonsWithNearlyCollinearCorners) {
  const std::vector<Vec2> a{{0, 5}, {5, 10}, {8, 10}, {13, 5}, {8, 0}, {5, 0}};
  std::vector<Vec2> g, b;
  for (const Vec2& p : grow_convex(a, 2)) g.push_back({p.x + 66, p.y});
  for (const Vec2& p : a) b.push_back({p.x + 60, p.y});
  EXPECT_TRUE(convex_interiors_overlap(g, b));
  EXPECT_TRUE(convex_interiors_overlap(b, g));
}

}  // namespace
}  // namespace foldkit
