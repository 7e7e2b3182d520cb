#include "foldkit/unfold/net_quality.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <cmath>
#include <vector>

#include "foldkit/net/build_net.hpp"

namespace foldkit {

std::map<std::string, double> NetQuality::as_map() const {
  return {{"hull_area_ratio", hull_area_ratio},
          {"cut_length_mm", cut_length_mm},
          {"leaf_ratio", leaf_ratio},
          {"max_depth", static_cast<double>(max_depth)},
          {"pieces", static_cast<double>(pieces)}};
}

NetQuality net_quality(const Net& net, const MeshTopology& topo) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  NetQuality q;
  const int nf = net.num_faces();
  const std::vector<int> piece = net.piece_of_face();
  q.pieces = static_cast<int>(net.roots().size());
  std::vector<std::vector<K::Point_2>> points(q.pieces);
  double area = 0;
  for (int f = 0; f < nf; ++f) {
    const FlatTriangle& t = net.flat[f];
    area += 0.5 * cross(t[1] - t[0], t[2] - t[0]);
    for (const Vec2& p : t) points[piece[f]].emplace_back(p.x, p.y);
  }
  double hull_area = 0;
  for (auto& pts : points) {
    std::vector<K::Point_2> hull;
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
    for (size_t i = 0; i < hull.size(); ++i) {
      const auto& a = hull[i];
      const auto& b = hull[(i + 1) % hull.size()];
      hull_area += 0.5 * (a.x() * b.y() - a.y() * b.x());
    }
  }
  q.hull_area_ratio = hull_area > 0 ? area / hull_area : 0;
  const std::vector<bool> crease = crease_mask(net, topo);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (!crease[e]) q.cut_length_mm += norm(net.mesh.vertices[topo.edges[e].v1] - net.mesh.vertices[topo.edges[e].v0]);
  std::vector<int> children(nf, 0), depth(nf, 0);
  for (int f = 0; f < nf; ++f)
    if (net.parent[f] >= 0) ++children[net.parent[f]];
  int leaves = 0;
  for (int f = 0; f < nf; ++f) {
    if (children[f] == 0) ++leaves;
    int d = 0;
    for (int g = f; net.parent[g] >= 0; g = net.parent[g]) ++d;
    q.max_depth = std::max(q.max_depth, d);
  }
  q.leaf_ratio = nf ? static_cast<double>(leaves) / nf : 0;
  return q;
}

}  // namespace foldkit
