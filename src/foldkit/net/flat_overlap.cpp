#include "foldkit/net/flat_overlap.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

namespace foldkit {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
K::Point_2 P(Vec2 v) { return {v.x, v.y}; }

// True when every corner of `other` lies on or right of the directed edge a->b, i.e. the
// edge's line separates the two interiors.
bool separates(const K::Point_2& a, const K::Point_2& b, const FlatTriangle& other) {
  for (const Vec2& q : other)
    if (CGAL::orientation(a, b, P(q)) == CGAL::LEFT_TURN) return false;
  return true;
}
}  // namespace

bool flat_triangles_overlap(const FlatTriangle& a, const FlatTriangle& b) {
  // Separating-axis theorem for convex polygons: the interiors are disjoint iff the line of
  // some edge of one triangle has the whole other triangle on its closed outer side.
  for (int k = 0; k < 3; ++k) {
    if (separates(P(a[k]), P(a[(k + 1) % 3]), b)) return false;
    if (separates(P(b[k]), P(b[(k + 1) % 3]), a)) return false;
  }
  return true;
}

FlatTriangle shrink_flat_triangle(const FlatTriangle& t, double offset) {
  const double la = norm(t[1] - t[2]), lb = norm(t[2] - t[0]), lc = norm(t[0] - t[1]);
  const double perimeter = la + lb + lc;
  if (perimeter <= 0) return t;
  const Vec2 incentre = (1.0 / perimeter) * (la * t[0] + lb * t[1] + lc * t[2]);
  const double area = 0.5 * std::abs(cross(t[1] - t[0], t[2] - t[0]));
  const double inradius = 2 * area / perimeter;
  if (inradius <= 0) return t;
  const double d = offset < inradius ? offset : 0.25 * inradius;
  const double s = (inradius - d) / inradius;
  FlatTriangle out;
  for (int k = 0; k < 3; ++k) out[k] = incentre + s * (t[k] - incentre);
  return out;
}

std::vector<std::pair<int, int>> flat_overlaps(const Net& net, const FlatOverlapOptions& options) {
  const int nf = net.num_faces();
  std::vector<std::pair<int, int>> out;
  if (nf == 0) return out;
  double minx = std::numeric_limits<double>::infinity(), maxx = -minx, miny = minx, maxy = -minx;
  for (const FlatTriangle& t : net.flat)
    for (const Vec2& p : t)
      minx = std::min(minx, p.x), maxx = std::max(maxx, p.x), miny = std::min(miny, p.y), maxy = std::max(maxy, p.y);
  const double offset = options.shrink_relative * std::max(maxx - minx, maxy - miny);
  std::vector<FlatTriangle> tri(nf);
  struct Box {
    double x0, x1, y0, y1;
  };
  std::vector<Box> box(nf);
  for (int f = 0; f < nf; ++f) {
    tri[f] = offset > 0 ? shrink_flat_triangle(net.flat[f], offset) : net.flat[f];
    const auto& t = tri[f];
    box[f] = {std::min({t[0].x, t[1].x, t[2].x}), std::max({t[0].x, t[1].x, t[2].x}),
              std::min({t[0].y, t[1].y, t[2].y}), std::max({t[0].y, t[1].y, t[2].y})};
  }
  const std::vector<int> piece = net.piece_of_face();
  std::vector<int> order(nf);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return box[a].x0 < box[b].x0; });
  // Sort-and-sweep on x, then y-interval and exact tests.
  for (int i = 0; i < nf; ++i) {
    const int a = order[i];
    for (int j = i + 1; j < nf; ++j) {
      const int b = order[j];
      if (box[b].x0 >= box[a].x1) break;
      if (box[b].y0 >= box[a].y1 || box[a].y0 >= box[b].y1) continue;
      if (piece[a] != piece[b]) continue;
      if (flat_triangles_overlap(tri[a], tri[b])) {
        out.emplace_back(std::min(a, b), std::max(a, b));
        if (static_cast<int>(out.size()) >= options.max_pairs) {
          std::sort(out.begin(), out.end());
          return out;
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<int, int>> flat_overlaps_across(const Net& net, const std::vector<int>& side,
                                                      const FlatOverlapOptions& options) {
  if (static_cast<int>(net.flat.size()) != net.num_faces()) return {};
  return flat_overlaps_across(net.flat, side, options);
}

std::vector<std::pair<int, int>> flat_overlaps_across(const std::vector<FlatTriangle>& flat,
                                                      const std::vector<int>& side, const FlatOverlapOptions& options) {
  const int nf = static_cast<int>(flat.size());
  std::vector<std::pair<int, int>> out;
  if (nf == 0 || static_cast<int>(side.size()) != nf) return out;
  struct Box {
    double x0, x1, y0, y1;
  };
  auto box_of = [](const FlatTriangle& t) {
    return Box{std::min({t[0].x, t[1].x, t[2].x}), std::max({t[0].x, t[1].x, t[2].x}),
               std::min({t[0].y, t[1].y, t[2].y}), std::max({t[0].y, t[1].y, t[2].y})};
  };
  double minx = std::numeric_limits<double>::infinity(), maxx = -minx, miny = minx, maxy = -minx;
  std::array<std::vector<int>, 2> faces;
  std::array<Box, 2> extent;
  for (Box& b : extent) b = {minx, maxx, miny, maxy};
  for (int f = 0; f < nf; ++f) {
    const Box b = box_of(flat[f]);
    minx = std::min(minx, b.x0), maxx = std::max(maxx, b.x1), miny = std::min(miny, b.y0), maxy = std::max(maxy, b.y1);
    const int s = side[f];
    if (s != 0 && s != 1) continue;
    faces[s].push_back(f);
    Box& e = extent[s];
    e = {std::min(e.x0, b.x0), std::max(e.x1, b.x1), std::min(e.y0, b.y0), std::max(e.y1, b.y1)};
  }
  if (faces[0].empty() || faces[1].empty()) return out;
  const double offset = options.shrink_relative * std::max(maxx - minx, maxy - miny);
  // Faces of the larger side that lie outside the smaller side's box cannot overlap it.
  const int small = faces[0].size() <= faces[1].size() ? 0 : 1;
  const Box& reach = extent[small];
  std::vector<int> candidates = faces[small];
  for (int f : faces[1 - small]) {
    const Box b = box_of(flat[f]);
    if (b.x0 < reach.x1 && reach.x0 < b.x1 && b.y0 < reach.y1 && reach.y0 < b.y1) candidates.push_back(f);
  }
  const int n = static_cast<int>(candidates.size());
  std::vector<FlatTriangle> tri(n);
  std::vector<Box> box(n);
  for (int i = 0; i < n; ++i) {
    const FlatTriangle& t = flat[candidates[i]];
    tri[i] = offset > 0 ? shrink_flat_triangle(t, offset) : t;
    box[i] = box_of(tri[i]);
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return box[a].x0 < box[b].x0; });
  for (int i = 0; i < n; ++i) {
    const int a = order[i];
    for (int j = i + 1; j < n; ++j) {
      const int b = order[j];
      if (box[b].x0 >= box[a].x1) break;
      if (side[candidates[a]] == side[candidates[b]]) continue;
      if (box[b].y0 >= box[a].y1 || box[a].y0 >= box[b].y1) continue;
      if (flat_triangles_overlap(tri[a], tri[b])) {
        out.emplace_back(std::min(candidates[a], candidates[b]), std::max(candidates[a], candidates[b]));
        if (static_cast<int>(out.size()) >= options.max_pairs) {
          std::sort(out.begin(), out.end());
          return out;
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace foldkit
