#include "foldkit/mesh/winding_number.hpp"

#include <cmath>
#include <numbers>

namespace foldkit {

double winding_number(const TriangleMesh& surface, Vec3 p) {
  double total = 0;
  for (const Face& f : surface.faces) {
    // Van Oosterom and Strackee: tan(omega / 2) = a . (b x c) / (|a||b||c| + (a.b)|c| + ...).
    const Vec3 a = surface.vertices[f[0]] - p, b = surface.vertices[f[1]] - p, c = surface.vertices[f[2]] - p;
    const double la = norm(a), lb = norm(b), lc = norm(c);
    const double numerator = dot(a, cross(b, c));
    const double denominator = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
    total += 2 * std::atan2(numerator, denominator);
  }
  return total / (4 * std::numbers::pi);
}

}  // namespace foldkit
