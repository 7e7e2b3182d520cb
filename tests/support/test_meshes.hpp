// Small meshes built in code for tests (no files needed).
#pragma once

#include <cmath>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit::test {

// Axis-aligned box [0,sx]x[0,sy]x[0,sz], 12 triangles, counter-clockwise from outside.
inline TriangleMesh box_mesh(double sx = 10, double sy = 10, double sz = 10) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {sx, 0, 0}, {sx, sy, 0}, {0, sy, 0}, {0, 0, sz}, {sx, 0, sz}, {sx, sy, sz}, {0, sy, sz}};
  m.faces = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
             {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  m.name = "box";
  return m;
}

inline TriangleMesh tetrahedron_mesh(double s = 10) {
  TriangleMesh m;
  m.vertices = {{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}};
  m.faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  m.name = "tetrahedron";
  return m;
}

inline TriangleMesh octahedron_mesh(double s = 10) {
  TriangleMesh m;
  m.vertices = {{s, 0, 0}, {-s, 0, 0}, {0, s, 0}, {0, -s, 0}, {0, 0, s}, {0, 0, -s}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  m.name = "octahedron";
  return m;
}

// An L-shaped prism: the L cross-section (6 corners) extruded along z; 28 triangles
// (two L caps of 4 triangles each, and 6 side walls of which the long ones are split).
inline TriangleMesh l_prism_mesh(double size = 30, double depth = 10) {
  const double a = size, b = size / 2;
  // Cross-section corners, counter-clockwise seen from +z.
  const double cx[6] = {0, a, a, b, b, 0}, cy[6] = {0, 0, b, b, a, a};
  TriangleMesh m;
  // Each wall is split into 2 columns of 2 triangles when long (a), 1 column when short (b).
  std::vector<int> ring;  // indices of the bottom-ring vertices including mid-points
  std::vector<double> rx, ry;
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    rx.push_back(cx[i]);
    ry.push_back(cy[i]);
    const double len = std::hypot(cx[j] - cx[i], cy[j] - cy[i]);
    if (len > 0.75 * a) {
      rx.push_back(0.5 * (cx[i] + cx[j]));
      ry.push_back(0.5 * (cy[i] + cy[j]));
    }
  }
  const int n = static_cast<int>(rx.size());
  for (int i = 0; i < n; ++i) m.vertices.push_back({rx[i], ry[i], 0});
  for (int i = 0; i < n; ++i) m.vertices.push_back({rx[i], ry[i], depth});
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.faces.push_back({i, j, n + j});
    m.faces.push_back({i, n + j, n + i});
  }
  // Caps: fan triangulation of the L polygon from the inner corner, bottom reversed.
  // Ring order: 0:(0,0) 1:(b,0) 2:(a,0) 3:(a,b) 4:(b,b) 5:(b,a) 6:(0,a) 7:(0,b)
  const int cap[6][3] = {{4, 0, 1}, {4, 1, 2}, {4, 2, 3}, {4, 5, 6}, {4, 6, 7}, {4, 7, 0}};
  for (const auto& t : cap) {
    m.faces.push_back({n + t[0], n + t[1], n + t[2]});
    m.faces.push_back({t[0], t[2], t[1]});
  }
  m.name = "l-prism";
  return m;
}

}  // namespace foldkit::test
