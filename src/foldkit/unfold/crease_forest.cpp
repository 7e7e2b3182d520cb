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

void CreaseForest::detached(int edge, std::vector<int>& faces, std::vector<char>& inside) const {
  const MeshEdge& me = topo_->edges[edge];
  const int child = parent_[me.f0] == me.f1 ? me.f0 : me.f1;
  inside.assign(parent_.size(), 0);
  faces.assign(1, child);
  inside[child] = 1;
  for (size_t i = 0; i < faces.size(); ++i) {
    const int f = faces[i];
    for (int k = 0; k < 3; ++k) {
      const int e = topo_->face_edges[f][k];
      const int g = topo_->neighbor(f, k);
      if (crease_[e] && e != edge && !inside[g]) {
        inside[g] = 1;
        faces.push_back(g);
      }
    }
  }
  // Face order, as a scan of every face would give: the candidates' order steers random picks.
  // (Often most of the faces are cut off: then the scan is cheaper than a sort.)
  const int nf = static_cast<int>(parent_.size());
  if (faces.size() * 16 < parent_.size()) {
    std::sort(faces.begin(), faces.end());
  } else {
    faces.clear();
    for (int f = 0; f < nf; ++f)
      if (inside[f]) faces.push_back(f);
  }
}

std::vector<int> CreaseForest::reconnecting(int edge, const std::vector<int>& faces,
                                            const std::vector<char>& inside) const {
  std::vector<int> candidates;
  for (int f : faces)
    for (int k = 0; k < 3; ++k) {
      const int e = topo_->face_edges[f][k];
      if (e != edge && !crease_[e] && !inside[topo_->neighbor(f, k)]) candidates.push_back(e);
    }
  return candidates;
}

std::vector<int> CreaseForest::reconnecting_edges(int edge) const {
  if (!crease_[edge]) return {};
  std::vector<int> faces;
  std::vector<char> inside;
  detached(edge, faces, inside);
  return reconnecting(edge, faces, inside);
}

void CreaseForest::reorient(int reconnect, const std::vector<int>& faces, const std::vector<char>& inside) {
  const MeshEdge& me = topo_->edges[reconnect];
  const int top = inside[me.f0] ? me.f0 : me.f1, above = top == me.f0 ? me.f1 : me.f0;
  // Breadth first from the new top, within the faces cut off: a tree gives every face the same
  // parent, edge and depth however it is walked, so this is orient()'s result.
  for (int f : faces) parent_[f] = -2;
  parent_[top] = above;
  parent_edge_[top] = reconnect;
  depth_[top] = depth_[above] + 1;
  std::deque<int> q{top};
  while (!q.empty()) {
    const int f = q.front();
    q.pop_front();
    for (int k = 0; k < 3; ++k) {
      const int e = topo_->face_edges[f][k];
      const int g = topo_->neighbor(f, k);
      if (!crease_[e] || g < 0 || !inside[g] || parent_[g] != -2) continue;
      parent_[g] = f;
      parent_edge_[g] = e;
      depth_[g] = depth_[f] + 1;
      q.push_back(g);
    }
  }
}

void CreaseForest::swap_detached(int edge, int reconnect, const std::vector<int>& faces,
                                 const std::vector<char>& inside) {
  crease_[edge] = 0;
  crease_[reconnect] = 1;
  const MeshEdge& me = topo_->edges[reconnect];
  // A reconnecting edge has exactly one end among the faces cut off; anything else: orient all.
  if (me.f0 < 0 || me.f1 < 0 || inside[me.f0] == inside[me.f1]) {
    orient();
    moved_.clear();
  } else {
    reorient(reconnect, faces, inside);
    moved_ = faces;
  }
}

void CreaseForest::swap(int edge, int reconnect) {
  if (!crease_[edge]) {
    crease_[edge] = 0;
    crease_[reconnect] = 1;
    orient();
    moved_.clear();
    return;
  }
  std::vector<int> faces;
  std::vector<char> inside;
  detached(edge, faces, inside);
  swap_detached(edge, reconnect, faces, inside);
}

bool CreaseForest::swap_random(int edge, std::mt19937_64& rng) {
  if (!crease_[edge]) return false;
  std::vector<int> faces;
  std::vector<char> inside;
  detached(edge, faces, inside);
  const std::vector<int> candidates = reconnecting(edge, faces, inside);
  if (candidates.empty()) return false;
  std::uniform_int_distribution<size_t> pick(0, candidates.size() - 1);
  swap_detached(edge, candidates[pick(rng)], faces, inside);
  return true;
}

}  // namespace foldkit
