#include "foldkit/plotter/blade_offset.hpp"

#include <cmath>
#include <numbers>

namespace foldkit::plotter {

std::vector<Vec2> compensate_blade_offset(const std::vector<Vec2>& stroke, const BladeOffsetOptions& options) {
  // Distinct consecutive points and the unit direction of each segment between them.
  std::vector<Vec2> pts;
  for (const Vec2& p : stroke)
    if (pts.empty() || norm(p - pts.back()) > 1e-9) pts.push_back(p);
  if (pts.size() < 2 || options.offset_mm <= 0) return stroke;
  std::vector<Vec2> dir;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 d = pts[i] - pts[i - 1];
    dir.push_back((1.0 / norm(d)) * d);
  }
  const double r = options.offset_mm;
  const double threshold = options.corner_threshold_deg * std::numbers::pi / 180;
  const double step = std::max(1.0, options.arc_step_deg) * std::numbers::pi / 180;

  std::vector<Vec2> out;
  out.push_back(pts[0] + r * dir[0]);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 corner = pts[i];
    out.push_back(corner + r * dir[i - 1]);
    if (i == dir.size()) break;  // last point: no next segment
    const double turn = std::atan2(cross(dir[i - 1], dir[i]), dot(dir[i - 1], dir[i]));
    if (std::abs(turn) > threshold) {
      // Swivel: the holder axis circles the corner (where the tip stays) from the old
      // direction to the new one, turning the short way as the blade itself does.
      const double a0 = std::atan2(dir[i - 1].y, dir[i - 1].x);
      const int n = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / step)));
      for (int k = 1; k < n; ++k) {
        const double a = a0 + turn * k / n;
        out.push_back(corner + r * Vec2{std::cos(a), std::sin(a)});
      }
    }
    out.push_back(corner + r * dir[i]);
  }
  return out;
}

}  // namespace foldkit::plotter
