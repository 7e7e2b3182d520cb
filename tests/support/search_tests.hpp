// Shared by the search's tests: colliding pairs as a set, a random tree's net, and the options of
// a one-worker search ended by its net budget (the same nets for a seed on any machine).
#pragma once

#include <algorithm>
#include <cstdint>
#include <set>
#include <utility>

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "foldkit/unfold/unfold.hpp"

namespace foldkit::test {

// The colliding pairs (smaller face first) of a check's collisions.
inline std::set<std::pair<int, int>> pairs_of(const CertifyResult& r) {
  std::set<std::pair<int, int>> out;
  for (const Collision& c : r.collisions) out.emplace(std::min(c.face_a, c.face_b), std::max(c.face_a, c.face_b));
  return out;
}

// The net of a random spanning tree (TreeKind::Random) of `mesh`.
inline Net random_tree_net(const TriangleMesh& mesh, const MeshTopology& topo, std::uint64_t seed) {
  SpanningTreeOptions so;
  so.kind = TreeKind::Random;
  so.seed = seed;
  return build_net(mesh, topo, spanning_tree(mesh, topo, so));
}

// One worker, at most `budget` nets, no polishing and no slit widening.
inline UnfoldOptions budgeted_search(std::uint64_t seed, std::int64_t budget) {
  UnfoldOptions o;
  o.seed = seed;
  o.jobs = 1;
  o.stop = Stop::limits(120, budget);
  o.polish_seconds = 0;
  o.slit_seconds = 0;
  return o;
}

}  // namespace foldkit::test
