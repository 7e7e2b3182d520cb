#include "foldkit/mesh/mesh_topology.hpp"

#include <cstdint>
#include <string>
#include <unordered_map>

#include "foldkit/error.hpp"

namespace foldkit {

namespace {
std::uint64_t key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}
}  // namespace

MeshTopology build_topology(const TriangleMesh& mesh, const std::string& where) {
  MeshTopology topo;
  const int nf = mesh.num_faces();
  topo.face_edges.assign(nf, {-1, -1, -1});
  // Directed half-edge (a,b) -> edge index; its twin is (b,a).
  std::unordered_map<std::uint64_t, int> half;
  half.reserve(static_cast<size_t>(nf) * 3);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      if (a == b)
        throw InputError(where, "degenerate face " + std::to_string(f) + " repeats vertex " + std::to_string(a));
      if (half.count(key(a, b)))
        throw InputError(where, "edge " + std::to_string(a) + "-" + std::to_string(b) +
                                    " is used twice in the same direction (inconsistent "
                                    "winding or non-manifold edge) at face " +
                                    std::to_string(f));
      auto twin = half.find(key(b, a));
      if (twin != half.end()) {
        MeshEdge& e = topo.edges[twin->second];
        if (e.f1 != -1)
          throw InputError(where, "non-manifold edge " + std::to_string(a) + "-" + std::to_string(b) + " at face " +
                                      std::to_string(f));
        e.f1 = f;
        e.k1 = k;
        topo.face_edges[f][k] = twin->second;
        half.emplace(key(a, b), twin->second);
      } else {
        const int id = static_cast<int>(topo.edges.size());
        topo.edges.push_back(MeshEdge{a, b, f, k, -1, -1});
        topo.face_edges[f][k] = id;
        half.emplace(key(a, b), id);
      }
    }
  }
  int open = 0;
  int first_open = -1;
  for (int i = 0; i < topo.num_edges(); ++i)
    if (topo.edges[i].f1 == -1) {
      ++open;
      if (first_open < 0) first_open = i;
    }
  if (open > 0) {
    const MeshEdge& e = topo.edges[first_open];
    throw InputError(where, "mesh is not closed: " + std::to_string(open) + " boundary edges, first between vertices " +
                                std::to_string(e.v0) + " and " + std::to_string(e.v1) + " (face " +
                                std::to_string(e.f0) + ")");
  }
  return topo;
}

}  // namespace foldkit
