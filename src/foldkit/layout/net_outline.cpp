#include "foldkit/layout/net_outline.hpp"

#include <stdexcept>

namespace foldkit {

std::vector<BoundarySide> piece_boundary(const MeshTopology& topo, const std::vector<bool>& crease, int start_face) {
  // Find a boundary side of the piece: every tree of triangles has one unless it is the whole
  // closed mesh, which a spanning tree of >= 2 faces never is.
  std::vector<int> stack{start_face};
  std::vector<bool> seen(topo.face_edges.size(), false);
  seen[start_face] = true;
  BoundarySide start;
  while (!stack.empty() && start.face < 0) {
    const int f = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      const int e = topo.face_edges[f][k];
      if (!crease[e]) {
        start = {f, k};
        break;
      }
      const int g = topo.other_face(e, f);
      if (!seen[g]) seen[g] = true, stack.push_back(g);
    }
  }
  std::vector<BoundarySide> loop;
  if (start.face < 0) return loop;
  BoundarySide h = start;
  const std::size_t limit = 3 * topo.face_edges.size() + 3;
  do {
    loop.push_back(h);
    // Turn around the end corner of h until the next boundary side: next(h), or while that is
    // a crease, the side after its twin in the neighbouring face.
    int f = h.face, k = (h.k + 1) % 3;
    while (crease[topo.face_edges[f][k]]) {
      const int e = topo.face_edges[f][k];
      const int g = topo.other_face(e, f);
      k = (topo.local_index(e, g) + 1) % 3;
      f = g;
    }
    h = {f, k};
    if (loop.size() > limit) throw std::logic_error("piece_boundary: boundary walk does not close");
  } while (!(h.face == start.face && h.k == start.k));
  return loop;
}

}  // namespace foldkit
