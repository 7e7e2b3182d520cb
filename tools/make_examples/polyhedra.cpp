#include "polyhedra.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "foldkit/mesh/shape_generators.hpp"

namespace foldkit::examples {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// A convex solid from its vertices. CGAL's hull finds the faces and their outward
// orientation, but how it splits a planar polygon face into triangles varies from run to run,
// so coplanar hull triangles are merged back into their polygon and fanned from the polygon's
// lowest vertex index: the files then regenerate identically.
TriangleMesh convex_solid(const std::vector<Vec3>& points) {
  std::vector<Point> pts;
  for (const Vec3& p : points) pts.emplace_back(p.x, p.y, p.z);
  SurfaceMesh hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  std::map<std::array<double, 3>, int> input_index;
  for (std::size_t i = 0; i < points.size(); ++i)
    input_index[{points[i].x, points[i].y, points[i].z}] = static_cast<int>(i);
  // Polygon faces keyed by their outward unit normal, rounded so coplanar triangles meet.
  std::map<std::array<long, 3>, std::vector<int>> polygons;
  std::map<std::array<long, 3>, Vec3> polygon_normal;
  for (auto f : hull.faces()) {
    std::array<int, 3> tri{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
      const Point& p = hull.point(v);
      auto it = input_index.find({p.x(), p.y(), p.z()});
      if (it == input_index.end() || k == 3) throw std::runtime_error("hull vertex not an input");
      tri[k++] = it->second;
    }
    const Vec3 n = normalized(cross(points[tri[1]] - points[tri[0]], points[tri[2]] - points[tri[0]]));
    const std::array<long, 3> key{std::lround(n.x * 1e6), std::lround(n.y * 1e6), std::lround(n.z * 1e6)};
    auto& poly = polygons[key];
    polygon_normal[key] = n;
    for (int v : tri)
      if (std::find(poly.begin(), poly.end(), v) == poly.end()) poly.push_back(v);
  }
  TriangleMesh mesh;
  mesh.vertices = points;
  for (auto& [key, poly] : polygons) {
    const Vec3 n = polygon_normal[key];
    Vec3 c{};
    for (int v : poly) c += points[v];
    c = (1.0 / poly.size()) * c;
    const Vec3 u = normalized(points[poly[0]] - c), w = cross(n, u);
    // Counter-clockwise around the outward normal.
    std::sort(poly.begin(), poly.end(), [&](int a, int b) {
      return std::atan2(dot(points[a] - c, w), dot(points[a] - c, u)) <
             std::atan2(dot(points[b] - c, w), dot(points[b] - c, u));
    });
    std::rotate(poly.begin(), std::min_element(poly.begin(), poly.end()), poly.end());
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) mesh.faces.push_back({poly[0], poly[i], poly[i + 1]});
  }
  if (mesh.faces.size() != 2 * points.size() - 4)
    throw std::runtime_error("hull dropped a vertex");  // Euler: F = 2V - 4 for a triangulated sphere
  return mesh;
}

std::vector<Vec3> scaled(std::vector<Vec3> points, double factor) {
  for (Vec3& p : points) p = factor * p;
  return points;
}

// Scale so that the first edge (between points a and b) is edge_mm long.
std::vector<Vec3> with_edge(std::vector<Vec3> points, int a, int b, double edge_mm) {
  return scaled(points, edge_mm / norm(points[a] - points[b]));
}

TriangleMesh tetrahedron() {
  return convex_solid(with_edge({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, 0, 1, 70));
}

TriangleMesh cube() {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i) p.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  return convex_solid(with_edge(p, 0, 1, 50));
}

TriangleMesh octahedron() {
  return convex_solid(with_edge({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, 0, 2, 50));
}

TriangleMesh icosahedron() {
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> p;
  for (double s : {-1.0, 1.0})
    for (double t : {-1.0, 1.0}) {
      p.push_back({0, s, t * g});
      p.push_back({s, t * g, 0});
      p.push_back({t * g, 0, s});
    }
  // Edge length of this icosahedron is 2.
  return convex_solid(scaled(p, 35.0 / 2.0));
}

TriangleMesh dodecahedron() {
  const double g = (1 + std::sqrt(5.0)) / 2, h = 1 / g;
  std::vector<Vec3> p;
  for (double a : {-1.0, 1.0})
    for (double b : {-1.0, 1.0})
      for (double c : {-1.0, 1.0}) p.push_back({a, b, c});
  for (double a : {-1.0, 1.0})
    for (double b : {-1.0, 1.0}) {
      p.push_back({0, a * h, b * g});
      p.push_back({a * h, b * g, 0});
      p.push_back({a * g, 0, b * h});
    }
  // Edge length of this dodecahedron is 2/g.
  return convex_solid(scaled(p, 30.0 / (2 * h)));
}

// Three 40 mm cubes in an L: the outline (8 vertices, counting the collinear ones the squares
// share) is extruded; top and bottom are three squares of two triangles each.
TriangleMesh l_shape() {
  const double s = 40;
  const std::array<std::array<double, 2>, 8> outline{{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 1}}};
  TriangleMesh mesh;
  for (double z : {0.0, 1.0})
    for (const auto& o : outline) mesh.vertices.push_back({s * o[0], s * o[1], s * z});
  const int top = 8;
  // Squares (counter-clockwise seen from +z) by outline index.
  const std::array<std::array<int, 4>, 3> squares{{{0, 1, 4, 7}, {1, 2, 3, 4}, {7, 4, 5, 6}}};
  for (const auto& q : squares) {
    mesh.faces.push_back({top + q[0], top + q[1], top + q[2]});
    mesh.faces.push_back({top + q[0], top + q[2], top + q[3]});
    mesh.faces.push_back({q[0], q[2], q[1]});
    mesh.faces.push_back({q[0], q[3], q[2]});
  }
  // The outline runs counter-clockwise seen from +z, so each side quad a, b, b', a' faces out.
  for (int i = 0; i < 8; ++i) {
    const int a = i, b = (i + 1) % 8;
    mesh.faces.push_back({a, b, top + b});
    mesh.faces.push_back({a, top + b, top + a});
  }
  return mesh;
}

// A pyramid on every face of an octahedron, apexes at the cube corners: the stella octangula
// (two interpenetrating tetrahedra) as one closed genus-0 surface.
TriangleMesh star() {
  const double s = 30;
  TriangleMesh mesh;
  mesh.vertices = {{s, 0, 0}, {-s, 0, 0}, {0, s, 0}, {0, -s, 0}, {0, 0, s}, {0, 0, -s}};
  for (int i = 0; i < 8; ++i) {
    const double x = i & 1 ? -1 : 1, y = i & 2 ? -1 : 1, z = i & 4 ? -1 : 1;
    int a = x > 0 ? 0 : 1, b = y > 0 ? 2 : 3;
    const int c = z > 0 ? 4 : 5;
    // (a, b, c) is counter-clockwise from outside when the octant has an even number of
    // negative coordinates.
    if (x * y * z < 0) std::swap(a, b);
    const int apex = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back({s * x, s * y, s * z});
    mesh.faces.push_back({a, b, apex});
    mesh.faces.push_back({b, c, apex});
    mesh.faces.push_back({c, a, apex});
  }
  return mesh;
}

}  // namespace

std::vector<NamedMesh> geometry_solids() {
  return {{"tetrahedron", tetrahedron()},
          {"cube", cube()},
          {"octahedron", octahedron()},
          {"icosahedron", icosahedron()},
          {"dodecahedron", dodecahedron()},
          {"l-shape", l_shape()},
          {"star", star()},
          // Benchmark stand-ins for the paper's Moneybox-48 and Fish-96 (docs/benchmarks.md).
          {"moneybox-48", make_slotted_box()},
          {"fish-96", make_fish()}};
}

}  // namespace foldkit::examples
