#include "foldkit/layout/best_rotation.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace foldkit {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

std::vector<Vec2> convex_hull_points(const std::vector<Vec2>& points) {
  std::vector<K::Point_2> in, out;
  in.reserve(points.size());
  for (const Vec2& p : points) in.emplace_back(p.x, p.y);
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  std::vector<Vec2> hull;
  hull.reserve(out.size());
  for (const auto& p : out) hull.push_back({p.x(), p.y()});
  return hull;
}

RotationFit rotated_box(const std::vector<Vec2>& points, double angle_deg, double scale) {
  const double a = angle_deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  double minx = std::numeric_limits<double>::infinity(), maxx = -minx, miny = minx, maxy = -minx;
  for (const Vec2& p : points) {
    const double x = c * p.x - s * p.y, y = s * p.x + c * p.y;
    minx = std::min(minx, x), maxx = std::max(maxx, x);
    miny = std::min(miny, y), maxy = std::max(maxy, y);
  }
  RotationFit r;
  r.angle_deg = angle_deg;
  r.scale = scale;
  if (points.empty()) return r;
  r.width = (maxx - minx) * scale;
  r.height = (maxy - miny) * scale;
  return r;
}

namespace {
std::vector<double> angles(double step_deg) {
  std::vector<double> a;
  const double step = step_deg > 0 ? step_deg : 180.0;
  for (double t = 0; t < 180.0 - 1e-9; t += step) a.push_back(t);
  return a;
}
}  // namespace

RotationFit max_scale_rotation(const std::vector<Vec2>& points, double box_w, double box_h, double step_deg) {
  const std::vector<Vec2> hull = convex_hull_points(points);
  RotationFit best;
  best.scale = -1;
  for (double t : angles(step_deg)) {
    RotationFit r = rotated_box(hull, t);
    const double s = std::min(r.width > 0 ? box_w / r.width : std::numeric_limits<double>::infinity(),
                              r.height > 0 ? box_h / r.height : std::numeric_limits<double>::infinity());
    if (s > best.scale * (1 + 1e-12)) {
      best = r;
      best.scale = s;
    }
  }
  best.width *= best.scale;
  best.height *= best.scale;
  best.fits = true;
  return best;
}

RotationFit fit_rotation(const std::vector<Vec2>& points, double scale, double box_w, double box_h, double step_deg) {
  const std::vector<Vec2> hull = convex_hull_points(points);
  RotationFit best_fit, best_any;
  double area_fit = std::numeric_limits<double>::infinity(), area_any = area_fit;
  for (double t : angles(step_deg)) {
    RotationFit r = rotated_box(hull, t, scale);
    r.fits = r.width <= box_w && r.height <= box_h;
    const double area = r.width * r.height;
    if (r.fits && area < area_fit * (1 - 1e-12)) best_fit = r, area_fit = area;
    if (area < area_any * (1 - 1e-12)) best_any = r, area_any = area;
  }
  return best_fit.fits ? best_fit : best_any;
}

}  // namespace foldkit
