#include "foldkit/fold/triangle_distance.hpp"

#include <algorithm>
#include <cmath>

namespace foldkit {

bool segment_intersects_triangle(Vec3 p, Vec3 q, const Triangle3& t) {
  const Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
  const double dp = dot(n, p - t[0]), dq = dot(n, q - t[0]);
  if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0)) return false;
  if (dp == 0 && dq == 0) {
    // Coplanar segment: it meets the triangle iff an endpoint is inside or it crosses an edge;
    // the distance routine covers that case exactly enough (distance 0 up to rounding).
    return point_triangle_squared_distance(p, t) == 0 || point_triangle_squared_distance(q, t) == 0 ||
           segment_segment_squared_distance(p, q, t[0], t[1]) == 0 ||
           segment_segment_squared_distance(p, q, t[1], t[2]) == 0 ||
           segment_segment_squared_distance(p, q, t[2], t[0]) == 0;
  }
  const double s = dp / (dp - dq);
  const Vec3 x = p + s * (q - p);
  // x in the plane: inside iff on the inner side of all three edges.
  const Vec3 c0 = cross(t[1] - t[0], x - t[0]);
  const Vec3 c1 = cross(t[2] - t[1], x - t[1]);
  const Vec3 c2 = cross(t[0] - t[2], x - t[2]);
  return dot(c0, n) >= 0 && dot(c1, n) >= 0 && dot(c2, n) >= 0;
}

bool triangles_intersect(const Triangle3& a, const Triangle3& b) {
  for (int k = 0; k < 3; ++k) {
    if (segment_intersects_triangle(a[k], a[(k + 1) % 3], b)) return true;
    if (segment_intersects_triangle(b[k], b[(k + 1) % 3], a)) return true;
  }
  return false;
}

double point_triangle_squared_distance(Vec3 p, const Triangle3& t) {
  const Vec3 a = t[0], b = t[1], c = t[2];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return squared_norm(ap);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return squared_norm(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return squared_norm(p - (a + v * ab));
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return squared_norm(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return squared_norm(p - (a + w * ac));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return squared_norm(p - (b + w * (c - b)));
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return squared_norm(p - (a + v * ab + w * ac));
}

double segment_segment_squared_distance(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s, t;
  if (a <= 0 && e <= 0) return squared_norm(r);
  if (a <= 0) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= 0) {
      t = 0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2);
      const double denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return squared_norm((p1 + s * d1) - (p2 + t * d2));
}

double triangle_distance(const Triangle3& a, const Triangle3& b) {
  if (triangles_intersect(a, b)) return 0.0;
  double best = std::min({point_triangle_squared_distance(a[0], b), point_triangle_squared_distance(a[1], b),
                          point_triangle_squared_distance(a[2], b), point_triangle_squared_distance(b[0], a),
                          point_triangle_squared_distance(b[1], a), point_triangle_squared_distance(b[2], a)});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      best = std::min(best, segment_segment_squared_distance(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]));
  return std::sqrt(best);
}

Triangle3 shrink_triangle(const Triangle3& t, double offset) {
  const double la = norm(t[1] - t[2]), lb = norm(t[2] - t[0]), lc = norm(t[0] - t[1]);
  const double perimeter = la + lb + lc;
  if (perimeter <= 0) return t;
  const Vec3 incentre = (1.0 / perimeter) * (la * t[0] + lb * t[1] + lc * t[2]);
  const double area = 0.5 * norm(cross(t[1] - t[0], t[2] - t[0]));
  const double inradius = 2 * area / perimeter;
  if (inradius <= 0) return t;
  const double d = offset < inradius ? offset : 0.25 * inradius;
  const double s = (inradius - d) / inradius;
  return {incentre + s * (t[0] - incentre), incentre + s * (t[1] - incentre), incentre + s * (t[2] - incentre)};
}

}  // namespace foldkit
