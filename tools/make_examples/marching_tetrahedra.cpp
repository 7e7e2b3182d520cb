#include "marching_tetrahedra.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace foldkit::examples {

TriangleMesh marching_tetrahedra(const SignedDistance& distance, Vec3 centre, double half_extent_mm,
                                 const MarchingOptions& options) {
  const double h = options.spacing_mm;
  const int n = static_cast<int>(std::ceil(2 * half_extent_mm / h)) + 1;  // points per axis
  const Vec3 origin = centre - Vec3{half_extent_mm, half_extent_mm, half_extent_mm};
  auto index = [n](int i, int j, int k) { return (static_cast<std::int64_t>(k) * n + j) * n + i; };
  auto position = [&](std::int64_t id) {
    const int i = static_cast<int>(id % n), j = static_cast<int>((id / n) % n),
              k = static_cast<int>(id / (static_cast<std::int64_t>(n) * n));
    return origin + Vec3{i * h, j * h, k * h};
  };
  std::vector<double> value(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double v = distance(position(index(i, j, k)));
        const bool border = i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1;
        if (border && v <= 0) throw std::runtime_error("the shape reaches the sampling box");
        value[index(i, j, k)] = v;
      }

  TriangleMesh mesh;
  std::unordered_map<std::uint64_t, int> edge_vertex;  // grid edge (a < b) -> mesh vertex
  const std::uint64_t total = static_cast<std::uint64_t>(value.size());
  auto crossing = [&](std::int64_t a, std::int64_t b) {
    if (a > b) std::swap(a, b);
    const std::uint64_t key = static_cast<std::uint64_t>(a) * total + static_cast<std::uint64_t>(b);
    auto [it, inserted] = edge_vertex.emplace(key, mesh.num_vertices());
    if (inserted) {
      const double fa = value[a], fb = value[b];
      // Kept off the grid points so no triangle collapses to zero area.
      const double t = std::clamp(fa / (fa - fb), 1e-3, 1 - 1e-3);
      mesh.vertices.push_back(position(a) + t * (position(b) - position(a)));
    }
    return it->second;
  };
  auto emit = [&](int p, int q, int r, Vec3 outward) {
    const Vec3 normal = cross(mesh.vertices[q] - mesh.vertices[p], mesh.vertices[r] - mesh.vertices[p]);
    if (dot(normal, outward) < 0) std::swap(q, r);
    mesh.faces.push_back({p, q, r});
  };

  // Kuhn triangulation: the six paths 0 -> e_a -> e_a + e_b -> 7 through the cube corners
  // (corner bit 1 = +x, 2 = +y, 4 = +z); neighbouring cubes agree on their shared faces.
  static constexpr std::array<std::array<int, 4>, 6> kTets{
      {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}}};
  for (int k = 0; k + 1 < n; ++k)
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        std::array<std::int64_t, 8> corner{};
        bool any_in = false, any_out = false;
        for (int c = 0; c < 8; ++c) {
          corner[c] = index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          (value[corner[c]] < 0 ? any_in : any_out) = true;
        }
        if (!any_in || !any_out) continue;
        for (const auto& tet : kTets) {
          std::array<std::int64_t, 4> in{}, out{};
          int nin = 0, nout = 0;
          for (int c : tet) (value[corner[c]] < 0 ? in[nin++] : out[nout++]) = corner[c];
          if (nin == 0 || nout == 0) continue;
          Vec3 in_mean{}, out_mean{};
          for (int a = 0; a < nin; ++a) in_mean += position(in[a]);
          for (int a = 0; a < nout; ++a) out_mean += position(out[a]);
          const Vec3 outward = (1.0 / nout) * out_mean - (1.0 / nin) * in_mean;
          if (nin == 1) {
            emit(crossing(in[0], out[0]), crossing(in[0], out[1]), crossing(in[0], out[2]), outward);
          } else if (nout == 1) {
            emit(crossing(in[0], out[0]), crossing(in[1], out[0]), crossing(in[2], out[0]), outward);
          } else {  // a quad through the four edges between the two inside and two outside corners
            const int ac = crossing(in[0], out[0]), ad = crossing(in[0], out[1]), bd = crossing(in[1], out[1]),
                      bc = crossing(in[1], out[0]);
            emit(ac, ad, bd, outward);
            emit(ac, bd, bc, outward);
          }
        }
      }
  return mesh;
}

}  // namespace foldkit::examples
