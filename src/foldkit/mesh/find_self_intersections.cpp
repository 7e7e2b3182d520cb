// Broad phase: CGAL's box_intersection_d over the faces' bounding boxes (the same one
// Polygon_mesh_processing::self_intersections uses); narrow phase: faces_intersect.
#include "foldkit/mesh/find_self_intersections.hpp"

#include <CGAL/Bbox_3.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <string>

#include "foldkit/mesh/faces_intersect.hpp"

namespace foldkit {

namespace {

struct StopCounting {};

}  // namespace

SelfIntersections find_self_intersections(const TriangleMesh& mesh, const SelfIntersectionOptions& options) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;
  SelfIntersections out;
  std::vector<Box> boxes;
  boxes.reserve(mesh.faces.size());
  auto tri = [&](int f) {
    const Face& t = mesh.faces[f];
    return IndexedTriangle{{t[0], t[1], t[2]}, {mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]}};
  };
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const IndexedTriangle t = tri(f);
    CGAL::Bbox_3 b(t.p[0].x, t.p[0].y, t.p[0].z, t.p[0].x, t.p[0].y, t.p[0].z);
    for (int k = 1; k < 3; ++k) b += CGAL::Bbox_3(t.p[k].x, t.p[k].y, t.p[k].z, t.p[k].x, t.p[k].y, t.p[k].z);
    boxes.emplace_back(b, f);
  }
  std::vector<Box*> ptrs;
  ptrs.reserve(boxes.size());
  for (Box& b : boxes) ptrs.push_back(&b);
  auto on_pair = [&](const Box* a, const Box* b) {
    const int fa = a->info(), fb = b->info();
    if (!faces_intersect(tri(fa), tri(fb))) return;
    if (static_cast<int>(out.first.size()) < options.examples)
      out.first.push_back({std::min(fa, fb), std::max(fa, fb)});
    if (++out.pairs >= options.max_pairs) throw StopCounting{};
  };
  try {
    // Closed boxes: faces that only touch are still tested (a touching corner is an intersection
    // unless it is a shared vertex, which faces_intersect sorts out).
    CGAL::box_self_intersection_d<CGAL::Sequential_tag>(ptrs.begin(), ptrs.end(), on_pair, std::ptrdiff_t(2000),
                                                        CGAL::Box_intersection_d::CLOSED);
  } catch (const StopCounting&) {
    out.count_capped = true;
  }
  std::sort(out.first.begin(), out.first.end());
  return out;
}

std::string describe_self_intersections(const SelfIntersections& s) {
  std::string text = std::to_string(s.pairs) + (s.count_capped ? "+" : "") +
                     (s.pairs == 1 ? " pair of faces crosses" : " pairs of faces cross");
  if (!s.first.empty()) {
    text += " (faces ";
    for (std::size_t i = 0; i < s.first.size(); ++i)
      text += (i ? ", " : "") + std::to_string(s.first[i][0]) + " and " + std::to_string(s.first[i][1]);
    if (static_cast<long long>(s.first.size()) < s.pairs) text += ", ...";
    text += ")";
  }
  return text;
}

}  // namespace foldkit
