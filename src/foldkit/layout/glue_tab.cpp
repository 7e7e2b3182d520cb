#include "foldkit/layout/glue_tab.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace foldkit {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

double corner_angle(const std::array<Vec2, 3>& t, int i) {
  const Vec2 p = t[i], u = t[(i + 1) % 3] - p, v = t[(i + 2) % 3] - p;
  return std::atan2(std::abs(cross(u, v)), dot(u, v));
}

double max_tab_height(double edge_len, double angle_a, double angle_b, double min_top_fraction) {
  const double cots = 1.0 / std::tan(angle_a) + 1.0 / std::tan(angle_b);
  return cots > 0 ? edge_len * (1.0 - min_top_fraction) / cots : 0.0;
}

std::array<Vec2, 4> tab_trapezoid(Vec2 a, Vec2 b, Vec2 inside, double height, double angle_a, double angle_b) {
  const Vec2 d = b - a;
  const double len = norm(d);
  const Vec2 u = (1.0 / len) * d;
  Vec2 n{-u.y, u.x};
  if (dot(n, inside - a) > 0) n = -1.0 * n;
  const Vec2 ta = a + (height / std::tan(angle_a)) * u + height * n;
  const Vec2 tb = b - (height / std::tan(angle_b)) * u + height * n;
  return {a, ta, tb, b};
}

namespace {
Vec2 outward_normal(Vec2 a, Vec2 b, Vec2 inside) {
  const Vec2 d = b - a;
  const Vec2 u = (1.0 / norm(d)) * d;
  Vec2 n{-u.y, u.x};
  if (dot(n, inside - a) > 0) n = -1.0 * n;
  return n;
}
}  // namespace

std::array<Vec2, 4> partial_tab(Vec2 a, Vec2 b, Vec2 inside, double s0, double s1, double height, double side_angle) {
  const Vec2 d = b - a;
  const Vec2 u = (1.0 / norm(d)) * d, n = outward_normal(a, b, inside);
  const Vec2 p = a + s0 * d, q = a + s1 * d;
  const double run = height / std::tan(side_angle);
  return {p, p + run * u + height * n, q - run * u + height * n, q};
}

bool inside_glue_region(Vec2 a, Vec2 b, Vec2 inside, Vec2 q, double alpha_a, double alpha_b) {
  const Vec2 d = b - a;
  const double len = norm(d);
  const Vec2 u = (1.0 / len) * d, n = outward_normal(a, b, inside);
  const double x = dot(q - a, u), y = dot(q - a, n);
  // Inside both wedges (at a and at b, opening away from the face) is inside the triangle,
  // obtuse corners included, since alpha_a + alpha_b < pi.
  return y >= 0 && std::atan2(y, x) <= alpha_a && std::atan2(y, len - x) <= alpha_b;
}

namespace {
K::Point_2 P(Vec2 v) { return {v.x, v.y}; }

double signed_area(const std::vector<Vec2>& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) s += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * s;
}

// True when some edge line of `a` (counter-clockwise) has all of `b` on its closed outer side.
bool has_separating_edge(const std::vector<K::Point_2>& a, const std::vector<K::Point_2>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const K::Point_2& p = a[i];
    const K::Point_2& q = a[(i + 1) % a.size()];
    if (p == q) continue;
    bool all_outside = true;
    for (const K::Point_2& v : b)
      if (CGAL::orientation(p, q, v) == CGAL::LEFT_TURN) {
        all_outside = false;
        break;
      }
    if (all_outside) return true;
  }
  return false;
}

std::vector<K::Point_2> ccw_points(const std::vector<Vec2>& poly) {
  std::vector<K::Point_2> pts;
  pts.reserve(poly.size());
  for (const Vec2& v : poly) pts.push_back(P(v));
  // The orientation of a convex polygon is the sign of its area. Three consecutive corners do
  // not tell it when they lie on one line in exact arithmetic but not in doubles (the convex
  // hull of rounded points, e.g. a grown polygon): their exact orientation may then be either.
  // Only for slivers of (nearly) no area does the exact predicate on three corners decide.
  const double area = signed_area(poly);
  if (std::abs(area) > 1e-9) {
    if (area < 0) std::reverse(pts.begin(), pts.end());
    return pts;
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto o = CGAL::orientation(pts[i], pts[(i + 1) % pts.size()], pts[(i + 2) % pts.size()]);
    if (o == CGAL::COLLINEAR) continue;
    if (o == CGAL::RIGHT_TURN) std::reverse(pts.begin(), pts.end());
    return pts;
  }
  if (signed_area(poly) < 0) std::reverse(pts.begin(), pts.end());
  return pts;
}
}  // namespace

// Two convex sets have disjoint interiors exactly when a line separates them weakly, and such
// a line can be taken through an edge of one of them (separating axis theorem).
bool convex_interiors_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  const std::vector<K::Point_2> pa = ccw_points(a), pb = ccw_points(b);
  return !has_separating_edge(pa, pb) && !has_separating_edge(pb, pa);
}

std::vector<Vec2> inset_convex(const std::vector<Vec2>& poly, double d) {
  const std::size_t n = poly.size();
  const double sign = signed_area(poly) >= 0 ? 1.0 : -1.0;
  // Each edge line moved towards the interior (left of a counter-clockwise edge).
  std::vector<Vec2> origin(n), dir(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = poly[(i + 1) % n] - poly[i];
    const double len = norm(e);
    const Vec2 u = len > 0 ? (1.0 / len) * e : Vec2{1, 0};
    const Vec2 left{-u.y * sign, u.x * sign};
    origin[i] = poly[i] + d * left;
    dir[i] = u;
  }
  std::vector<Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    const double den = cross(dir[prev], dir[i]);
    if (std::abs(den) < 1e-12) {
      out[i] = origin[i];
      continue;
    }
    const double t = cross(origin[i] - origin[prev], dir[i]) / den;
    out[i] = origin[prev] + t * dir[prev];
  }
  return out;
}

}  // namespace foldkit

namespace foldkit {

StripShape glue_strip_shape(double len, double angle0_a, double angle0_b, double angle1_a, double angle1_b,
                            double max_height) {
  StripShape s;
  s.height0 = std::min(max_height, max_tab_height(len, angle0_a, angle0_b));
  s.height1 = std::min(max_height, max_tab_height(len, angle1_a, angle1_b));
  const double h0 = s.height0, h1 = s.height1;
  s.outline = {Vec2{0, 0},   Vec2{h0 / std::tan(angle0_a), -h0},      Vec2{len - h0 / std::tan(angle0_b), -h0},
               Vec2{len, 0}, Vec2{len - h1 / std::tan(angle1_b), h1}, Vec2{h1 / std::tan(angle1_a), h1}};
  return s;
}

}  // namespace foldkit
