#include "foldkit/unfold/crease_forest.hpp"

#include <algorithm>
#include <deque>

namespace foldkit {

CreaseForest::CreaseForest(const MeshTopology& topo, const std::vector<int>& parent) : topo_(&topo) {
  const int nf = static_cast<int>(parent.size());
  crease_.assign(topo.num_edges(), 0);
  for (int f = 0; f < nf; ++f) {
    if (parent[f] < 0) {
      roots_.push_back(f);
      continue;
    }
    for (int k = 0; k < 3; ++k)
      if (topo.neighbor(f, k) == parent[f]) crease_[topo.face_edges[f][k]] = 1;
  }
  orient();
}

void CreaseForest::orient() {
  const int nf = static_cast<int>(topo_->face_edges.size());
  parent_.assign(nf, -2);
  parent_edge_.assign(nf, -1);
  depth_.assign(nf, 0);
  std::deque<int> q;
  for (int r : roots_) {
    parent_[r] = -1;
    q.push_back(r);
  }
  while (!q.empty()) {
    const int f = q.front();
    q.pop_front();
    for (int k = 0; k < 3; ++k) {
      const int e = topo_->face_edges[f][k];
      if (!crease_[e]) continue;
      const int g = topo_->neighbor(f, k);
      if (parent_[g] != -2) continue;
      parent_[g] = f;
      parent_edge_[g] = e;
      depth_[g] = depth_[f] + 1;
      q.push_back(g);
    }
  }
}

std::vector<int> CreaseForest::path_edges(int a, int b) const {
  std::vector<int> left, right;
  while (depth_[a] > depth_[b]) left.push_back(parent_edge_[a]), a = parent_[a];
  while (depth_[b] > depth_[a]) right.push_back(parent_edge_[b]), b = parent_[b];
  while (a != b) {
    if (parent_[a] < 0 || parent_[b] < 0) return {};
    left.push_back(parent_edge_[a]);
    right.push_back(parent_edge_[b]);
    a = parent_[a];
    b = parent_[b];
  }
  left.insert(left.end(), right.rbegin(), right.rend());
  return left;
}

std::vector<int> CreaseForest::reconnecting_edges(int edge) const {
  if (!crease_[edge]) return {};
  const MeshEdge& me = topo_->edges[edge];
  // The child side of the crease is the subtree that gets detached.
  const int child = parent_[me.f0] == me.f1 ? me.f0 : me.f1;
  const int nf = static_cast<int>(parent_.size());
  std::vector<char> inside(nf, 0);
  std::vector<int> stack{child};
  inside[child] = 1;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      const int e = topo_->face_edges[f][k];
      const int g = topo_->neighbor(f, k);
      if (crease_[e] && e != edge && !inside[g]) {
        inside[g] = 1;
        stack.push_back(g);
      }
    }
  }
  std::vector<int> candidates;
  for (int f = 0; f < nf; ++f) {
    if (!inside[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const int e = topo_->face_edges[f][k];
      if (e != edge && !crease_[e] && !inside[topo_->neighbor(f, k)]) candidates.push_back(e);
    }
  }
  return candidates;
}

void CreaseForest::swap(int edge, int reconnect) {
  crease_[edge] = 0;
  crease_[reconnect] = 1;
  orient();
}

bool CreaseForest::swap_random(int edge, std::mt19937_64& rng) {
  const std::vector<int> candidates = reconnecting_edges(edge);
  if (candidates.empty()) return false;
  std::uniform_int_distribution<size_t> pick(0, candidates.size() - 1);
  swap(edge, candidates[pick(rng)]);
  return true;
}

}  // namespace foldkit
