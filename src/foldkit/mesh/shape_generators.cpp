#include "foldkit/mesh/shape_generators.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <map>

namespace foldkit {

TriangleMesh make_icosphere(int levels, double radius_mm) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  m.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  m.faces = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
             {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.vertices.push_back(0.5 * (m.vertices[a] + m.vertices[b]));
      const int id = m.num_vertices() - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<Face> next;
    for (const Face& f : m.faces) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    m.faces = std::move(next);
  }
  for (Vec3& v : m.vertices) v = radius_mm * normalized(v);
  m.name = "icosphere-" + std::to_string(m.num_faces());
  return m;
}

TriangleMesh make_grid_box(int n, double sx, double sy, double sz) {
  TriangleMesh m;
  std::map<std::tuple<long, long, long>, int> index;
  auto vertex = [&](Vec3 p) {
    const auto key = std::make_tuple(std::lround(p.x * 1e6), std::lround(p.y * 1e6), std::lround(p.z * 1e6));
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    m.vertices.push_back(p);
    index.emplace(key, m.num_vertices() - 1);
    return m.num_vertices() - 1;
  };
  // Each side: origin o, axes u, v (u x v points outwards).
  const Vec3 X{sx, 0, 0}, Y{0, sy, 0}, Z{0, 0, sz}, O{0, 0, 0};
  const struct { Vec3 o, u, v; } sides[6] = {{O, Y, X}, {Z, X, Y}, {O, X, Z}, {X, Y, Z}, {Y + X, -1.0 * X, Z}, {Y, -1.0 * Y, Z}};
  for (const auto& s : sides)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        auto at = [&](int a, int b) { return vertex(s.o + (double(a) / n) * s.u + (double(b) / n) * s.v); };
        const int p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
        m.faces.push_back({p00, p10, p11});
        m.faces.push_back({p00, p11, p01});
      }
  m.name = "box-" + std::to_string(m.num_faces());
  return m;
}

}  // namespace foldkit
