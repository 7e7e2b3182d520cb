#include "foldkit/mesh/faces_intersect.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace foldkit {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;

P pt(const Vec3& v) { return P(v.x, v.y, v.z); }

}  // namespace

bool is_degenerate_triangle(const std::array<Vec3, 3>& p) { return CGAL::collinear(pt(p[0]), pt(p[1]), pt(p[2])); }

bool faces_intersect(const IndexedTriangle& a, const IndexedTriangle& b) {
  if (is_degenerate_triangle(a.p) || is_degenerate_triangle(b.p)) return true;
  // Which corners are shared (by index).
  int shared = 0, ia[3], ib[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a.v[i] == b.v[j]) {
        ia[shared] = i, ib[shared] = j;
        ++shared;
      }
  const P pa[3] = {pt(a.p[0]), pt(a.p[1]), pt(a.p[2])}, pb[3] = {pt(b.p[0]), pt(b.p[1]), pt(b.p[2])};
  if (shared >= 3) return true;  // the same face twice
  if (shared == 2) {
    // Shared edge (s, t): they overlap only when coplanar with the far corners on the same side.
    const int ca = 3 - ia[0] - ia[1], cb = 3 - ib[0] - ib[1];
    const P &s = pa[ia[0]], &t = pa[ia[1]];
    if (!CGAL::coplanar(s, t, pa[ca], pb[cb])) return false;
    return CGAL::coplanar_orientation(s, t, pa[ca], pb[cb]) != CGAL::NEGATIVE;
  }
  const K::Triangle_3 ta(pa[0], pa[1], pa[2]), tb(pb[0], pb[1], pb[2]);
  if (shared == 1) {
    // Shared corner: they cross exactly when the edge opposite it in one meets the other.
    const K::Segment_3 sa(pa[(ia[0] + 1) % 3], pa[(ia[0] + 2) % 3]), sb(pb[(ib[0] + 1) % 3], pb[(ib[0] + 2) % 3]);
    return CGAL::do_intersect(ta, sb) || CGAL::do_intersect(tb, sa);
  }
  return CGAL::do_intersect(ta, tb);
}

}  // namespace foldkit
