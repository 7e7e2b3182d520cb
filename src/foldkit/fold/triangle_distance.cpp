#include "foldkit/fold/triangle_distance.hpp"

#include <algorithm>
#include <cmath>

namespace foldkit {

namespace {

// The segment test with t's normal n and the signed plane distances dp, dq of p and q given.
bool segment_meets_triangle(Vec3 p, Vec3 q, double dp, double dq, const Triangle3& t, const Vec3& n) {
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

Vec3 normal_of(const Triangle3& t) { return cross(t[1] - t[0], t[2] - t[0]); }

}  // namespace

bool segment_intersects_triangle(Vec3 p, Vec3 q, const Triangle3& t) {
  const Vec3 n = normal_of(t);
  return segment_meets_triangle(p, q, dot(n, p - t[0]), dot(n, q - t[0]), t, n);
}

bool triangles_intersect(const Triangle3& a, const Triangle3& b) {
  // Each plane and each corner's signed distance to the other's plane, once (the edge tests
  // share them).
  const Vec3 na = normal_of(a), nb = normal_of(b);
  double da[3], db[3];
  for (int k = 0; k < 3; ++k) {
    da[k] = dot(nb, a[k] - b[0]);
    db[k] = dot(na, b[k] - a[0]);
  }
  // A triangle strictly on one side of the other's plane: none of its edges meets the other
  // (the edge test would see the same signs, so the answer is the same, only sooner).
  auto one_side = [](const double* d) {
    return (d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0);
  };
  const bool a_off = one_side(da), b_off = one_side(db);
  if (a_off && b_off) return false;
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3;
    if (!a_off && segment_meets_triangle(a[k], a[k1], da[k], da[k1], b, nb)) return true;
    if (!b_off && segment_meets_triangle(b[k], b[k1], db[k], db[k1], a, na)) return true;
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

double triangle_distance_reference(const Triangle3& a, const Triangle3& b) {
  if (triangles_intersect(a, b)) return 0.0;
  double best = std::min({point_triangle_squared_distance(a[0], b), point_triangle_squared_distance(a[1], b),
                          point_triangle_squared_distance(a[2], b), point_triangle_squared_distance(b[0], a),
                          point_triangle_squared_distance(b[1], a), point_triangle_squared_distance(b[2], a)});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      best = std::min(best, segment_segment_squared_distance(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]));
  return std::sqrt(best);
}

namespace {

// Closest points x on segment p + s a and y on segment q + t b (s, t in [0,1]), and a direction
// `sep` from x towards y that separates the segments' slabs (E. Larsen's SegPoints, PQP).
// Returns false, with nothing computed, for nearly parallel segments: there the closest pair
// comes out of a cancelling difference and the slab test built on it can accept a pair that
// is not closest (found against CGAL in tests/fold/triangle_distance_test.cpp).
bool segment_closest_points(Vec3 p, Vec3 a, Vec3 q, Vec3 b, Vec3& sep, Vec3& x, Vec3& y) {
  Vec3 d = q - p;
  const double aa = dot(a, a), bb = dot(b, b), ab = dot(a, b), ad = dot(a, d), bd = dot(b, d);
  const double denom = aa * bb - ab * ab;
  // sin^2 of the angle between the segments below 1e-6 (about 0.06 degrees).
  if (!(denom > 1e-6 * aa * bb)) return false;
  double t = (ad * bb - bd * ab) / denom;
  if (t < 0 || std::isnan(t)) t = 0;
  else if (t > 1) t = 1;
  const double u = (t * ab - bd) / bb;
  if (u <= 0 || std::isnan(u) || u >= 1) {
    // The closest point of b is one of its ends; x is the point of a closest to that end.
    const bool far_end = u >= 1;
    y = far_end ? q + b : q;
    t = (far_end ? ab + ad : ad) / aa;
    if (t <= 0 || std::isnan(t)) {
      x = p;
      sep = y - p;
    } else if (t >= 1) {
      x = p + a;
      sep = y - x;
    } else {
      x = p + t * a;
      sep = cross(a, cross(y - p, a));
    }
  } else {
    y = q + u * b;
    if (t <= 0 || std::isnan(t)) {
      x = p;
      sep = cross(b, cross(d, b));
    } else if (t >= 1) {
      x = p + a;
      d = q - x;
      sep = cross(b, cross(d, b));
    } else {
      x = p + t * a;
      sep = cross(a, b);
      if (dot(sep, d) < 0) sep = -1.0 * sep;
    }
  }
  return true;
}

// When every corner of `t` lies strictly on one side of the plane of `s` (normal n, |n|^2 = nn)
// and the corner nearest that plane projects inside `s`, the distance is that corner's height.
// Returns it, or a negative value when the test does not apply. Sets `separated` when the
// plane separates the triangles.
double corner_over_face(const Triangle3& s, const Vec3 (&sv)[3], Vec3 n, double nn, const Triangle3& t,
                        bool& separated) {
  if (!(nn > 1e-15)) return -1;
  const double h[3] = {dot(s[0] - t[0], n), dot(s[0] - t[1], n), dot(s[0] - t[2], n)};
  int k = -1;
  if (h[0] > 0 && h[1] > 0 && h[2] > 0) {
    k = h[0] < h[1] ? 0 : 1;
    if (h[2] < h[k]) k = 2;
  } else if (h[0] < 0 && h[1] < 0 && h[2] < 0) {
    k = h[0] > h[1] ? 0 : 1;
    if (h[2] > h[k]) k = 2;
  }
  if (k < 0) return -1;
  separated = true;
  for (int i = 0; i < 3; ++i)
    if (!(dot(t[k] - s[i], cross(n, sv[i])) > 0)) return -1;
  return norm((h[k] / nn) * n);
}

}  // namespace

// E. Larsen's TriDist (PQP; also in FCL): the nine edge pairs first, each accepted as soon as
// its closest points are shown closest for the triangles (the two off-edge corners lie outside
// the slab between them), then a corner over the other face; when neither applies and no test
// separated the triangles, they overlap. Triangles with nearly parallel edges (boxes, prisms,
// degenerate slivers) go to the brute-force reference instead.
double triangle_distance(const Triangle3& a, const Triangle3& b) {
  const Vec3 av[3] = {a[1] - a[0], a[2] - a[1], a[0] - a[2]};
  const Vec3 bv[3] = {b[1] - b[0], b[2] - b[1], b[0] - b[2]};
  bool separated = false;
  double best = squared_norm(a[0] - b[0]) + 1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Vec3 sep, x, y;
      if (!segment_closest_points(a[i], av[i], b[j], bv[j], sep, x, y)) return triangle_distance_reference(a, b);
      const Vec3 v = y - x;
      const double dd = dot(v, v);
      if (dd > best) continue;
      best = dd;
      double s = dot(a[(i + 2) % 3] - x, sep);
      double t = dot(b[(j + 2) % 3] - y, sep);
      if (s <= 0 && t >= 0) return std::sqrt(dd);
      const double p = dot(v, sep);
      if (s < 0) s = 0;
      if (t > 0) t = 0;
      if (p - s + t > 0) separated = true;
    }
  const Vec3 na = cross(av[0], av[1]), nb = cross(bv[0], bv[1]);
  double d = corner_over_face(a, av, na, dot(na, na), b, separated);
  if (d >= 0) return d;
  d = corner_over_face(b, bv, nb, dot(nb, nb), a, separated);
  if (d >= 0) return d;
  return separated ? std::sqrt(best) : 0.0;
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
