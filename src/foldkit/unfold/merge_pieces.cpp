#include "foldkit/unfold/merge_pieces.hpp"

#include <deque>

#include "foldkit/net/net.hpp"
#include "foldkit/unfold/crease_forest.hpp"

namespace foldkit {

namespace {

// The forest oriented from `roots` over the creases of `forest` plus `extra` (an edge index, or
// -1): parent per face, breadth first.
std::vector<int> oriented(const MeshTopology& topo, const std::vector<int>& forest, const std::vector<int>& roots,
                          int extra) {
  const int n = static_cast<int>(forest.size());
  std::vector<char> crease(topo.num_edges(), 0);
  for (int f = 0; f < n; ++f)
    for (int k = 0; k < 3 && forest[f] >= 0; ++k)
      if (topo.neighbor(f, k) == forest[f]) crease[topo.face_edges[f][k]] = 1;
  if (extra >= 0) crease[extra] = 1;
  std::vector<int> parent(n, -2);
  std::deque<int> queue;
  for (int r : roots) parent[r] = -1, queue.push_back(r);
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (int k = 0; k < 3; ++k) {
      const int g = topo.neighbor(f, k);
      if (crease[topo.face_edges[f][k]] && parent[g] == -2) parent[g] = f, queue.push_back(g);
    }
  }
  return parent;
}

}  // namespace

std::vector<int> edges_between_pieces(const MeshTopology& topo, const std::vector<int>& forest) {
  const std::vector<int> piece = piece_of_forest(forest);
  std::vector<int> edges;
  for (int e = 0; e < topo.num_edges(); ++e)
    if (piece[topo.edges[e].f0] != piece[topo.edges[e].f1]) edges.push_back(e);
  return edges;
}

std::vector<int> join_pieces(const MeshTopology& topo, const std::vector<int>& forest, int a, int b) {
  const std::vector<int> piece = piece_of_forest(forest);
  int edge = -1;
  for (int k = 0; k < 3; ++k)
    if (topo.neighbor(a, k) == b) edge = topo.face_edges[a][k];
  if (edge < 0 || piece[a] == piece[b]) return {};
  std::vector<int> roots;  // every root but b's
  for (int f = 0; f < static_cast<int>(forest.size()); ++f)
    if (forest[f] < 0 && piece[f] != piece[b]) roots.push_back(f);
  return oriented(topo, forest, roots, edge);
}

std::vector<int> climb_to_goal(const MeshTopology& topo, const std::vector<int>& forest,
                               const std::function<double(const std::vector<int>&, std::vector<int>&)>& cost,
                               const std::function<bool(const std::vector<int>&)>& accepted, std::mt19937_64& rng,
                               const MergeClimbOptions& options) {
  const auto until = options.stop.deadline_from(Stop::Clock::now());
  CreaseForest current(topo, forest);
  std::vector<int> faces, next_faces;
  double current_cost = cost(forest, faces);
  const int n = static_cast<int>(forest.size());
  int stalled = 0;
  for (int m = 0; m < options.max_moves && stalled < options.stall_moves; ++m) {
    if (m % 64 == 0 && (options.stop.cancelled() || Stop::Clock::now() >= until)) break;
    // A face's crease to its parent: of the focus mostly, so that the pieces that do not fit
    // shed faces; sometimes anywhere, so that the others can make room.
    const int f = !faces.empty() && rng() % 4 != 0 ? faces[rng() % faces.size()] : static_cast<int>(rng() % n);
    const int up = current.parent_edge()[f];
    if (up < 0) continue;  // a root: no crease above it
    CreaseForest next = current;
    if (!next.swap_random(up, rng)) continue;
    next_faces.clear();
    const double c = cost(next.parent(), next_faces);
    if (c > current_cost) {
      ++stalled;
      continue;
    }
    if (c <= options.goal && !accepted(next.parent())) {
      ++stalled;
      continue;
    }
    stalled = c < current_cost ? 0 : stalled + 1;
    current = std::move(next);
    current_cost = c;
    if (current_cost <= options.goal) return current.parent();
    faces.swap(next_faces);
  }
  return {};
}

}  // namespace foldkit
