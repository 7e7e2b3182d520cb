#include "foldkit/fold/corner_arcs.hpp"

#include <algorithm>
#include <cmath>

namespace foldkit {

// Angle between unit vectors, robust for small angles.
double angle_between(Vec3 u, Vec3 v) { return std::atan2(norm(cross(u, v)), dot(u, v)); }

// Angular distance from unit vector p to the great-circle arc u->w (arc shorter than pi).
double point_arc_distance(Vec3 p, Vec3 u, Vec3 w) {
  const Vec3 n = cross(u, w);
  const double nn = norm(n);
  if (nn > 1e-15) {
    const Vec3 nh = (1.0 / nn) * n;
    const Vec3 q = p - dot(p, nh) * nh;  // projection onto the arc's plane
    if (dot(cross(u, q), nh) >= 0 && dot(cross(q, w), nh) >= 0 && norm(q) > 0)
      return std::atan2(std::abs(dot(p, nh)), norm(q));
  }
  return std::min(angle_between(p, u), angle_between(p, w));
}

bool on_arc(Vec3 x, Vec3 u, Vec3 w, Vec3 n) { return dot(cross(u, x), n) >= 0 && dot(cross(x, w), n) >= 0; }

// Do the arcs cross? 1 yes, 0 no, -1 undecided (nearly co-circular: use arc_gap).
int arcs_cross(Vec3 u1, Vec3 w1, Vec3 u2, Vec3 w2) {
  const Vec3 n1 = cross(u1, w1), n2 = cross(u2, w2);
  const Vec3 d = cross(n1, n2);
  const double dn = norm(d);
  if (dn <= 1e-12) return -1;
  const Vec3 x = (1.0 / dn) * d;
  return (on_arc(x, u1, w1, n1) && on_arc(x, u2, w2, n2)) || (on_arc(-x, u1, w1, n1) && on_arc(-x, u2, w2, n2));
}

// Angular gap between two arcs (0 when they cross).
double arc_gap(Vec3 u1, Vec3 w1, Vec3 u2, Vec3 w2) {
  const Vec3 n1 = cross(u1, w1), n2 = cross(u2, w2);
  const Vec3 d = cross(n1, n2);
  const double dn = norm(d);
  if (dn > 1e-15) {
    const Vec3 x = (1.0 / dn) * d;
    if ((on_arc(x, u1, w1, n1) && on_arc(x, u2, w2, n2)) || (on_arc(-x, u1, w1, n1) && on_arc(-x, u2, w2, n2)))
      return 0.0;
  }
  return std::min({point_arc_distance(u1, u2, w2), point_arc_distance(w1, u2, w2), point_arc_distance(u2, u1, w1),
                   point_arc_distance(w2, u1, w1)});
}

// Rotate unit vector u towards unit vector w by angle eps (along their great circle).
Vec3 towards(Vec3 u, Vec3 w, double eps) {
  const Vec3 perp = w - dot(u, w) * u;
  const double pn = norm(perp);
  if (pn <= 0) return u;
  return std::cos(eps) * u + (std::sin(eps) / pn) * perp;
}

// The corner arc of a triangle at its corner k, shortened by eps at both ends.
void corner_arc(const Triangle3& t, int k, double eps, Vec3& u, Vec3& w) {
  const Vec3 v = t[k];
  u = normalized(t[(k + 1) % 3] - v);
  w = normalized(t[(k + 2) % 3] - v);
  const double len = angle_between(u, w);
  const double e = std::min(eps, 0.25 * len);
  const Vec3 u2 = towards(u, w, e), w2 = towards(w, u, e);
  u = u2;
  w = w2;
}

}  // namespace foldkit
