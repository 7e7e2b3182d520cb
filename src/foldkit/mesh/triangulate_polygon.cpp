#include "foldkit/mesh/triangulate_polygon.hpp"

#include <cmath>

namespace foldkit {

namespace {
std::vector<Face> fan(const std::vector<int>& c) {
  std::vector<Face> out;
  for (size_t i = 1; i + 1 < c.size(); ++i) out.push_back({c[0], c[i], c[i + 1]});
  return out;
}
}  // namespace

std::vector<Face> triangulate_polygon(const std::vector<Vec3>& vertices, const std::vector<int>& corners) {
  const size_t n = corners.size();
  if (n < 3) return {};
  if (n == 3) return {{corners[0], corners[1], corners[2]}};
  // Newell normal: robust for non-planar and concave polygons.
  Vec3 normal;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 a = vertices[corners[i]], b = vertices[corners[(i + 1) % n]];
    normal.x += (a.y - b.y) * (a.z + b.z);
    normal.y += (a.z - b.z) * (a.x + b.x);
    normal.z += (a.x - b.x) * (a.y + b.y);
  }
  if (!(norm(normal) > 0) || !std::isfinite(norm(normal))) return fan(corners);
  normal = normalized(normal);
  // 2D frame in the plane.
  const Vec3 helper = std::fabs(normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized(cross(helper, normal));
  const Vec3 v = cross(normal, u);
  std::vector<Vec2> p(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 q = vertices[corners[i]];
    p[i] = {dot(q, u), dot(q, v)};
  }
  std::vector<size_t> ring(n);
  for (size_t i = 0; i < n; ++i) ring[i] = i;
  std::vector<Face> out;
  auto inside = [&](Vec2 a, Vec2 b, Vec2 c, Vec2 x) {
    return cross(b - a, x - a) >= 0 && cross(c - b, x - b) >= 0 && cross(a - c, x - c) >= 0;
  };
  // Each pass clips one ear; a polygon with n corners needs n-2 clips, so bound the passes.
  size_t guard = n * n;
  while (ring.size() > 3 && guard-- > 0) {
    bool clipped = false;
    const size_t m = ring.size();
    for (size_t i = 0; i < m; ++i) {
      const size_t ia = ring[(i + m - 1) % m], ib = ring[i], ic = ring[(i + 1) % m];
      const Vec2 a = p[ia], b = p[ib], c = p[ic];
      if (cross(b - a, c - b) <= 0) continue;  // reflex or flat corner: not an ear
      bool blocked = false;
      for (size_t j = 0; j < m && !blocked; ++j) {
        const size_t k = ring[j];
        if (k == ia || k == ib || k == ic) continue;
        blocked = inside(a, b, c, p[k]);
      }
      if (blocked) continue;
      out.push_back({corners[ia], corners[ib], corners[ic]});
      ring.erase(ring.begin() + static_cast<long>(i));
      clipped = true;
      break;
    }
    if (!clipped) return fan(corners);
  }
  if (ring.size() == 3) out.push_back({corners[ring[0]], corners[ring[1]], corners[ring[2]]});
  return out;
}

}  // namespace foldkit
