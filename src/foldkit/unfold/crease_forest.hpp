// A spanning forest of the dual graph held as a set of crease edges, with the local move of
// the search: cut one crease on the tree path between two colliding faces and reconnect the
// two halves with a cut edge (an edge swap), then re-orient from the fixed roots.
#pragma once

#include <random>
#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"

namespace foldkit {

class CreaseForest {
 public:
  // `parent` is an oriented forest (-1 at roots); the roots stay fixed through every move.
  CreaseForest(const MeshTopology& topo, const std::vector<int>& parent);

  const std::vector<int>& parent() const { return parent_; }
  const std::vector<int>& parent_edge() const { return parent_edge_; }
  bool is_crease(int edge) const { return crease_[edge] != 0; }
  const std::vector<char>& creases() const { return crease_; }

  // Crease edges on the tree path between faces a and b (empty when in different pieces).
  std::vector<int> path_edges(int a, int b) const;

  // Removes crease `edge` and adds a random cut edge that reconnects the two halves.
  // Returns false (and changes nothing) when no such edge exists.
  bool swap_random(int edge, std::mt19937_64& rng);

  // The cut edges that reconnect the two halves when crease `edge` is removed (empty when
  // `edge` is not a crease).
  std::vector<int> reconnecting_edges(int edge) const;
  // Removes crease `edge` and makes `reconnect` (one of reconnecting_edges(edge)) a crease.
  void swap(int edge, int reconnect);

  // The faces the last swap cut off and hung from its new crease, in face order (the side 1 of
  // swap_sides(tree before, tree after), issue 19); empty before any swap or when the last one
  // re-oriented the whole forest.
  const std::vector<int>& moved() const { return moved_; }
  int num_roots() const { return static_cast<int>(roots_.size()); }

 private:
  void orient();
  // The faces below crease `edge` (its child side, cut off when it is removed), in face order,
  // and `inside` set for them.
  void detached(int edge, std::vector<int>& faces, std::vector<char>& inside) const;
  // reconnecting_edges(edge) from detached(edge).
  std::vector<int> reconnecting(int edge, const std::vector<int>& faces, const std::vector<char>& inside) const;
  // After a swap that cut off `faces` and made `reconnect` a crease: orients only them, from
  // the end of `reconnect` among them (the tree above stays as it was).
  void reorient(int reconnect, const std::vector<int>& faces, const std::vector<char>& inside);
  void swap_detached(int edge, int reconnect, const std::vector<int>& faces, const std::vector<char>& inside);

  const MeshTopology* topo_;
  std::vector<int> roots_;
  std::vector<char> crease_;
  std::vector<int> parent_, parent_edge_, depth_;
  std::vector<int> moved_;
};

}  // namespace foldkit
