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

std::vector<double> vertex_defects(const TriangleMesh& mesh) {
  std::vector<double> defect(mesh.vertices.size(), 2 * M_PI);
  for (const Face& f : mesh.faces)
    for (int i = 0; i < 3; ++i) {
      const Vec3 p = mesh.vertices[f[i]];
      const Vec3 u = mesh.vertices[f[(i + 1) % 3]] - p, v = mesh.vertices[f[(i + 2) % 3]] - p;
      defect[f[i]] -= std::atan2(norm(cross(u, v)), dot(u, v));  // the corner angle, exact near 0 and pi
    }
  return defect;
}

}  // namespace foldkit
