#include "foldkit/unfold/leafless_halves.hpp"

#include <algorithm>

namespace foldkit {
namespace {

// The vertex of face f opposite its local edge k.
int opposite_vertex(const TriangleMesh& mesh, int f, int k) { return mesh.faces[f][(k + 2) % 3]; }

// The growth of the first half. Random growth: growing it as a round patch in its own flat
// layout (of a few random steps, the one landing nearest the first face) was tried and made
// the other half, the rest, sprawl more (on the sphere at 120 mm its pieces fit up to 80-86 %
// of the size instead of 90 %).
class HalfGrowth {
 public:
  HalfGrowth(const TriangleMesh& mesh, const MeshTopology& topo, std::mt19937_64& rng)
      : mesh_(mesh), topo_(topo), rng_(rng), parent_(mesh.faces.size(), -1), in_half_(mesh.faces.size(), 0),
        vertex_in_(mesh.vertices.size(), 0) {}

  // Its parent links, or empty when a vertex was stranded (no step can reach it).
  std::vector<int> grow() {
    add(static_cast<int>(rng_() % mesh_.faces.size()), -1);
    while (vertices_in_ < static_cast<int>(mesh_.vertices.size()))
      if (!take_a_step()) return {};
    return parent_;
  }
  const std::vector<char>& in_half() const { return in_half_; }

 private:
  struct Step {
    int face, from;  // the face to glue on, the half's face across the shared edge
  };

  void add(int f, int from) {
    in_half_[f] = 1;
    parent_[f] = from;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh_.faces[f][k];
      if (!vertex_in_[v]) vertex_in_[v] = 1, ++vertices_in_;
    }
    for (int k = 0; k < 3; ++k) {
      const int g = topo_.neighbor(f, k);
      if (!in_half_[g]) frontier_.push_back({g, f});
    }
  }
  // A step is good while its face is outside the half and brings a new vertex (then it shares
  // exactly the one edge with the half: its other two edges end at the new vertex). A step that
  // is not good never becomes good again, so it is dropped.
  bool good(const Step& s) const {
    if (in_half_[s.face]) return false;
    for (int k = 0; k < 3; ++k)
      if (topo_.neighbor(s.face, k) == s.from) return !vertex_in_[opposite_vertex(mesh_, s.face, k)];
    return false;
  }
  bool take_a_step() {
    while (!frontier_.empty()) {
      const std::size_t i = rng_() % frontier_.size();
      const Step s = frontier_[i];
      frontier_[i] = frontier_.back();
      frontier_.pop_back();
      if (!good(s)) continue;
      add(s.face, s.from);
      return true;
    }
    return false;
  }

  const TriangleMesh& mesh_;
  const MeshTopology& topo_;
  std::mt19937_64& rng_;
  std::vector<int> parent_;
  std::vector<char> in_half_, vertex_in_;
  std::vector<Step> frontier_;
  int vertices_in_ = 0;
};

}  // namespace

bool link_half(const MeshTopology& topo, const std::vector<char>& in_half, char side, std::vector<int>& parent) {
  const int num_faces = static_cast<int>(in_half.size());
  const int root = static_cast<int>(std::find(in_half.begin(), in_half.end(), side) - in_half.begin());
  if (root >= num_faces) return false;
  std::vector<char> seen(num_faces, 0);
  std::vector<int> queue{root};
  seen[root] = 1;
  parent[root] = -1;
  int inner_sides = 0;  // each inner edge of the half, counted from both of its faces
  for (std::size_t i = 0; i < queue.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int g = topo.neighbor(queue[i], k);
      if (in_half[g] != side) continue;
      ++inner_sides;
      if (!seen[g]) seen[g] = 1, parent[g] = queue[i], queue.push_back(g);
    }
  const int faces = static_cast<int>(std::count(in_half.begin(), in_half.end(), side));
  return static_cast<int>(queue.size()) == faces && inner_sides == 2 * (faces - 1);
}

bool can_cut_into_leafless_halves(const TriangleMesh& mesh) {
  const int num_faces = static_cast<int>(mesh.faces.size());
  return num_faces >= 4 && num_faces == 2 * static_cast<int>(mesh.vertices.size()) - 4;
}

std::vector<int> leafless_halves(const TriangleMesh& mesh, const MeshTopology& topo, std::mt19937_64& rng,
                                 int attempts) {
  if (!can_cut_into_leafless_halves(mesh)) return {};
  for (int attempt = 0; attempt < attempts; ++attempt) {
    HalfGrowth growth(mesh, topo, rng);
    std::vector<int> parent = growth.grow();
    if (!parent.empty() && link_half(topo, growth.in_half(), 0, parent)) return parent;
  }
  return {};
}

}  // namespace foldkit
