#include "foldkit/mesh/shape_generators.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <map>
#include <array>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace foldkit {

TriangleMesh make_icosphere(int levels, double radius_mm) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  m.vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  m.faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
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
  const struct {
    Vec3 o, u, v;
  } sides[6] = {{O, Y, X}, {Z, X, Y}, {O, X, Z}, {X, Y, Z}, {Y + X, -1.0 * X, Z}, {Y, -1.0 * Y, Z}};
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

namespace foldkit {

TriangleMesh make_slotted_box(const SlottedBoxOptions& o) {
  if (o.side_rows < 1 || o.slot_rows < 1 || !(o.slot_x > 0 && o.slot_x < o.sx) || !(o.slot_y > 0 && o.slot_y < o.sy) ||
      !(o.slot_depth > 0 && o.slot_depth < o.sz))
    throw std::invalid_argument("make_slotted_box: the slot must fit inside the box");
  TriangleMesh m;
  auto add = [&m](Vec3 p) {
    m.vertices.push_back(p);
    return m.num_vertices() - 1;
  };
  // A rectangle's corners counter-clockwise seen from +z.
  auto ring = [&](double x0, double y0, double x1, double y1, double z) {
    return std::array<int, 4>{add({x0, y0, z}), add({x1, y0, z}), add({x1, y1, z}), add({x0, y1, z})};
  };
  // Quad a b c d (counter-clockwise seen from outside) as two triangles.
  auto quad = [&m](int a, int b, int c, int d) {
    m.faces.push_back({a, b, c});
    m.faces.push_back({a, c, d});
  };
  // Rows of the outer wall, bottom (z = 0) to top (z = sz).
  std::vector<std::array<int, 4>> outer;
  for (int r = 0; r <= o.side_rows; ++r) outer.push_back(ring(0, 0, o.sx, o.sy, o.sz * r / o.side_rows));
  const double x0 = 0.5 * (o.sx - o.slot_x), y0 = 0.5 * (o.sy - o.slot_y);
  // Rows of the slot wall, top (z = sz) down to the slot floor.
  std::vector<std::array<int, 4>> inner;
  for (int r = 0; r <= o.slot_rows; ++r)
    inner.push_back(ring(x0, y0, x0 + o.slot_x, y0 + o.slot_y, o.sz - o.slot_depth * r / o.slot_rows));
  for (int r = 0; r < o.side_rows; ++r)
    for (int k = 0; k < 4; ++k) {
      const int j = (k + 1) % 4;
      quad(outer[r][k], outer[r][j], outer[r + 1][j], outer[r + 1][k]);
    }
  // The top: the ring between the box's rim and the slot's rim.
  const auto& rim = outer.back();
  for (int k = 0; k < 4; ++k) {
    const int j = (k + 1) % 4;
    quad(rim[k], rim[j], inner[0][j], inner[0][k]);
  }
  // Slot walls face into the slot (towards its axis).
  for (int r = 0; r < o.slot_rows; ++r)
    for (int k = 0; k < 4; ++k) {
      const int j = (k + 1) % 4;
      quad(inner[r][k], inner[r][j], inner[r + 1][j], inner[r + 1][k]);
    }
  // Fans: the bottom faces -z, the slot floor +z.
  const int bc = add({0.5 * o.sx, 0.5 * o.sy, 0});
  for (int k = 0; k < 4; ++k) m.faces.push_back({bc, outer[0][(k + 1) % 4], outer[0][k]});
  const auto& floor = inner.back();
  const int fc = add({0.5 * o.sx, 0.5 * o.sy, o.sz - o.slot_depth});
  for (int k = 0; k < 4; ++k) m.faces.push_back({fc, floor[k], floor[(k + 1) % 4]});
  m.name = "moneybox-" + std::to_string(m.num_faces());
  return m;
}

TriangleMesh make_fish(const FishOptions& o) {
  const int k = o.segments;
  if (k < 3) throw std::invalid_argument("make_fish: at least 3 segments per ring");
  // Rings as fractions of the length: position along x, half-width (y), half-height (z) and
  // the height of the ring's centre. Body widest a third of the way back, a narrow caudal
  // peduncle, then a tall thin fin.
  struct Ring {
    double x, w, h, zc;
  };
  const Ring rings[] = {{0.06, 0.05, 0.06, 0.0},  {0.18, 0.09, 0.14, 0.01}, {0.34, 0.10, 0.17, 0.02},
                        {0.52, 0.08, 0.13, 0.01}, {0.68, 0.035, 0.06, 0.0}, {0.86, 0.015, 0.16, 0.0}};
  const double L = o.length_mm;
  TriangleMesh m;
  m.vertices.push_back({0, 0, 0});  // snout
  for (const Ring& r : rings)
    for (int j = 0; j < k; ++j) {
      const double a = 2 * 3.14159265358979323846 * j / k;
      m.vertices.push_back({L * r.x, L * r.w * std::cos(a), L * (r.zc + r.h * std::sin(a))});
    }
  m.vertices.push_back({L, 0, 0});  // tail tip
  const int nr = static_cast<int>(std::size(rings));
  auto at = [k](int ring, int j) { return 1 + ring * k + (j % k); };
  // Outward orientation: the rings run counter-clockwise seen from -x (the snout).
  for (int j = 0; j < k; ++j) m.faces.push_back({0, at(0, j + 1), at(0, j)});
  for (int r = 0; r + 1 < nr; ++r)
    for (int j = 0; j < k; ++j) {
      m.faces.push_back({at(r, j), at(r, j + 1), at(r + 1, j + 1)});
      m.faces.push_back({at(r, j), at(r + 1, j + 1), at(r + 1, j)});
    }
  const int tip = m.num_vertices() - 1;
  for (int j = 0; j < k; ++j) m.faces.push_back({tip, at(nr - 1, j), at(nr - 1, j + 1)});
  m.name = "fish-" + std::to_string(m.num_faces());
  return m;
}

}  // namespace foldkit
