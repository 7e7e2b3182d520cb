#include "foldkit/learn/local_overlaps.hpp"

#include "foldkit/mesh/triangle_angles.hpp"

namespace foldkit {

HyperbolicVertices find_hyperbolic_vertices(const TriangleMesh& mesh, const MeshTopology& topo, double tolerance_rad) {
  const int nv = mesh.num_vertices();
  // Angle sum above 2 pi + tolerance is a defect below -tolerance.
  const std::vector<double> defect = vertex_defects(mesh);
  HyperbolicVertices hv;
  std::vector<int> slot(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (defect[v] < -tolerance_rad) {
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
