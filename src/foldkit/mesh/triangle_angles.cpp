#include "foldkit/mesh/triangle_angles.hpp"

#include <algorithm>
#include <cmath>

namespace foldkit {

double smallest_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 p[3] = {a, b, c};
  double best = 180;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
    const double nu = norm(u), nv = norm(v);
    if (!(nu > 0 && nv > 0)) return 0;
    best = std::min(best, std::acos(std::clamp(dot(u, v) / (nu * nv), -1.0, 1.0)) * 180.0 / M_PI);
  }
  return best;
}

double min_angle_deg(const TriangleMesh& mesh) {
  double best = 180;
  for (const Face& f : mesh.faces)
    best = std::min(best, smallest_angle_deg(mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]));
  return best;
}

}  // namespace foldkit
