#include "foldkit/layout/make_glue_strips.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "foldkit/layout/glue_tab.hpp"

namespace foldkit {

namespace {

// Mountain or valley as the seam itself: the strip's printed side faces out, under the faces.
CreaseKind seam_crease_kind(const TriangleMesh& mesh, const Seam& s, const MeshEdge& me) {
  const Vec3 p0 = mesh.vertices[me.v0];
  int c1 = -1;
  for (int v : mesh.faces[s.faces[1]])
    if (v != me.v0 && v != me.v1) c1 = v;
  const auto& f0 = mesh.faces[s.faces[0]];
  const Vec3 n0 = cross(mesh.vertices[f0[1]] - mesh.vertices[f0[0]], mesh.vertices[f0[2]] - mesh.vertices[f0[0]]);
  return c1 >= 0 && dot(n0, mesh.vertices[c1] - p0) > 0 ? CreaseKind::Valley : CreaseKind::Mountain;
}

// The apex of a half with side angles ha and hb over the fold (0, 0)-(len, 0), on the side `sign`.
Vec2 half_apex(double len, double ha, double hb, double sign) {
  const double h = len / (1 / std::tan(ha) + 1 / std::tan(hb));
  return Vec2{h / std::tan(ha), sign * h};
}

}  // namespace

std::vector<std::vector<Vec2>> make_glue_strips(const Net& net, const MeshTopology& topo, const LayoutOptions& o,
                                                LayoutResult& res) {
  const TriangleMesh& mesh = net.mesh;
  const double max_angle = o.tab_max_angle_deg * M_PI / 180.0;
  std::vector<std::vector<Vec2>> strip_apex;
  for (Seam& s : res.seams) {
    if (s.tab >= 0 || !o.glue_strips || o.tab_width_mm <= 0) continue;
    const MeshEdge& me = topo.edges[s.edge];
    // The glue region's angle at each end of each half: a fraction of the face's corner.
    auto region = [&](int face, int v) {
      for (int i = 0; i < 3; ++i)
        if (mesh.faces[face][i] == v) return o.tab_corner_fraction * corner_angle(net.flat[face], i);
      return 0.0;
    };
    const double r0a = region(s.faces[0], me.v0), r0b = region(s.faces[0], me.v1);
    const double r1a = region(s.faces[1], me.v0), r1b = region(s.faces[1], me.v1);
    if (!(r0a > 0 && r0b > 0 && r1a > 0 && r1b > 0)) continue;
    const double len = res.scale * norm(mesh.vertices[me.v1] - mesh.vertices[me.v0]);
    double a0 = 0, b0 = 0, a1 = 0, b1 = 0;
    StripShape shape;
    // Halves at the tabs' side angles first; on a short seam, where those are lower than the
    // smallest tab worth printing, steeper ones (still inside each face's glue region).
    for (double cap : {max_angle, kShortSeamSideAngle}) {
      a0 = std::min(cap, r0a), b0 = std::min(cap, r0b), a1 = std::min(cap, r1a), b1 = std::min(cap, r1b);
      shape = glue_strip_shape(len, a0, b0, a1, b1, o.tab_width_mm);
      if (std::min(shape.height0, shape.height1) >= o.min_tab_mm) break;
    }
    // A strip whose halves are lower than the smallest tab worth printing would not hold
    // either (and a net printed that small has thousands of such seams to pack).
    if (std::min(shape.height0, shape.height1) < o.min_tab_mm) continue;
    GlueStrip strip;
    strip.seam = s.index;
    strip.edge = s.edge;
    strip.faces = s.faces;
    strip.height_mm = {shape.height0, shape.height1};
    // Page frame (y down): the half glued under the first face ends up below the fold.
    for (const Vec2& q : shape.outline) strip.outline.push_back({q.x, -q.y});
    strip.fold = {Vec2{0, 0}, Vec2{len, 0}};
    strip.kind = seam_crease_kind(mesh, s, me);
    strip_apex.push_back({half_apex(len, a0, b0, 1), half_apex(len, a1, b1, -1)});
    s.strip = static_cast<int>(res.strips.size());
    res.strips.push_back(std::move(strip));
  }
  res.glue_strips = static_cast<int>(res.strips.size());
  return strip_apex;
}

}  // namespace foldkit
