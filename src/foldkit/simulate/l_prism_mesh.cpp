#include "foldkit/simulate/l_prism_mesh.hpp"

#include <array>

namespace foldkit {

TriangleMesh make_l_prism_mesh(double unit_mm, double depth_mm) {
  // The L outline, counter-clockwise, with the midpoints that split it into unit squares.
  static constexpr std::array<std::array<int, 2>, 8> outline = {
      {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 1}}};
  TriangleMesh m;
  m.name = "l-prism";
  for (double z : {0.0, depth_mm})
    for (const auto& p : outline) m.vertices.push_back({p[0] * unit_mm, p[1] * unit_mm, z});
  const int n = static_cast<int>(outline.size());
  // Sides: outline edge i -> i+1 at z = 0 (i) and z = depth (n + i); outward is to the right.
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.faces.push_back({i, j, n + j});
    m.faces.push_back({i, n + j, n + i});
  }
  // Caps: the three squares (outline indices, counter-clockwise), two triangles each.
  static constexpr std::array<std::array<int, 4>, 3> squares = {{{0, 1, 4, 7}, {1, 2, 3, 4}, {7, 4, 5, 6}}};
  for (const auto& s : squares) {
    m.faces.push_back({n + s[0], n + s[1], n + s[2]});  // top, +z
    m.faces.push_back({n + s[0], n + s[2], n + s[3]});
    m.faces.push_back({s[0], s[2], s[1]});  // bottom, -z
    m.faces.push_back({s[0], s[3], s[2]});
  }
  return m;
}

}  // namespace foldkit
