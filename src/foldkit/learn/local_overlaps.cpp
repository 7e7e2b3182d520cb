#include "foldkit/learn/local_overlaps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace foldkit {

HyperbolicVertices find_hyperbolic_vertices(const TriangleMesh& mesh, const MeshTopology& topo,
                                            double tolerance_rad) {
  const int nv = mesh.num_vertices();
  std::vector<double> angle_sum(nv, 0.0);
  for (const Face& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = mesh.vertices[f[k]];
      const Vec3 a = normalized(mesh.vertices[f[(k + 1) % 3]] - p);
      const Vec3 b = normalized(mesh.vertices[f[(k + 2) % 3]] - p);
      angle_sum[f[k]] += std::acos(std::clamp(dot(a, b), -1.0, 1.0));
    }
  HyperbolicVertices hv;
  std::vector<int> slot(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (angle_sum[v] > 2 * std::numbers::pi + tolerance_rad) {
      slot[v] = static_cast<int>(hv.vertices.size());
      hv.vertices.push_back(v);
    }
  hv.edges.resize(hv.vertices.size());
  for (int e = 0; e < topo.num_edges(); ++e)
    for (int v : {topo.edges[e].v0, topo.edges[e].v1})
      if (slot[v] >= 0) hv.edges[slot[v]].push_back(e);
  return hv;
}

int count_local_overlaps(const HyperbolicVertices& hv, const std::vector<char>& is_crease) {
  int n = 0;
  for (const auto& edges : hv.edges) {
    int cuts = 0;
    for (int e : edges) cuts += is_crease[e] ? 0 : 1;
    if (cuts < 2) ++n;
  }
  return n;
}

}  // namespace foldkit
