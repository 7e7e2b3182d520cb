// Edge/face adjacency of a closed, oriented triangle 2-manifold: the primal edges and the
// dual graph (one node per face, one dual edge per mesh edge) the unfolders work on.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

// Mesh edge k of face f runs from faces[f][k] to faces[f][(k+1)%3].
struct MeshEdge {
  int v0 = -1, v1 = -1;  // as ordered in face f0
  int f0 = -1, k0 = -1;  // first face and its local edge index
  int f1 = -1, k1 = -1;  // second face (where the edge runs v1 -> v0)
};

struct MeshTopology {
  std::vector<MeshEdge> edges;
  std::vector<std::array<int, 3>> face_edges;  // face -> its three edge indices (local order)

  int num_edges() const { return static_cast<int>(edges.size()); }
  // The face across local edge k of face f.
  int neighbor(int f, int k) const {
    const MeshEdge& e = edges[face_edges[f][k]];
    return e.f0 == f ? e.f1 : e.f0;
  }
  int other_face(int edge, int f) const { return edges[edge].f0 == f ? edges[edge].f1 : edges[edge].f0; }
  // Local index (0..2) of `edge` within face f.
  int local_index(int edge, int f) const { return edges[edge].f0 == f ? edges[edge].k0 : edges[edge].k1; }
};

// Builds the topology. Throws InputError (naming `where` and the first offending edge) unless
// every edge lies in exactly two faces with opposite orientation.
MeshTopology build_topology(const TriangleMesh& mesh, const std::string& where = "");

}  // namespace foldkit
