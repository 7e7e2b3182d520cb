// Approximate signed distance primitives and smooth CSG for building organ shapes as implicit
// surfaces: negative inside, positive outside, zero on the surface. Only the sign and a
// roughly distance-like gradient matter to the surface mesher, so cheap approximations
// (Quilez's ellipsoid bound, linearly tapered tubes) are good enough.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "foldkit/geometry/vec.hpp"

namespace foldkit::examples {

// A shape as a function of a point in mm.
using SignedDistance = std::function<double(Vec3)>;

inline double clamp01(double t) { return std::clamp(t, 0.0, 1.0); }
inline double smoothstep(double e0, double e1, double x) {
  const double t = clamp01((x - e0) / (e1 - e0));
  return t * t * (3 - 2 * t);
}

// Ellipsoid with semi-axes r centred at c (Quilez's first-order distance bound).
inline double ellipsoid(Vec3 p, Vec3 c, Vec3 r) {
  const Vec3 q = p - c;
  const double k0 = norm(Vec3{q.x / r.x, q.y / r.y, q.z / r.z});
  const double k1 = norm(Vec3{q.x / (r.x * r.x), q.y / (r.y * r.y), q.z / (r.z * r.z)});
  if (k1 == 0) return -std::min({r.x, r.y, r.z});
  return k0 * (k0 - 1) / k1;
}

inline double sphere(Vec3 p, Vec3 c, double r) { return norm(p - c) - r; }

// A tube from a (radius ra) to b (radius rb) with rounded ends.
inline double tapered_tube(Vec3 p, Vec3 a, Vec3 b, double ra, double rb) {
  const Vec3 ab = b - a;
  const double t = clamp01(dot(p - a, ab) / dot(ab, ab));
  return norm(p - (a + t * ab)) - (ra + t * (rb - ra));
}

// Polynomial smooth minimum / maximum: blends within a band of width k (mm).
inline double smooth_union(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}
inline double smooth_intersection(double a, double b, double k) { return -smooth_union(-a, -b, k); }
inline double smooth_subtraction(double a, double cut, double k) { return smooth_intersection(a, -cut, k); }

// A tube through a polyline of centres with a radius at each (rounded at both ends).
struct TubePoint {
  Vec3 centre;
  double radius_mm;
};
inline double tube_path(Vec3 p, const std::vector<TubePoint>& path, double blend_mm) {
  double d = 1e30;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double di = tapered_tube(p, path[i].centre, path[i + 1].centre, path[i].radius_mm, path[i + 1].radius_mm);
    d = i == 0 ? di : smooth_union(d, di, blend_mm);
  }
  return d;
}

// Rotation about the z axis (a positive angle turns x towards y).
inline Vec3 rotate_z(Vec3 p, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
}
inline Vec3 rotate_x(Vec3 p, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  return {p.x, c * p.y - s * p.z, s * p.y + c * p.z};
}

}  // namespace foldkit::examples
