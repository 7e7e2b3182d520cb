// Reshaping leafless halves (leafless_halves.hpp) by moving ears across the cycle, so that their
// flat shapes fit the page.
//
// Random halves sprawl: on a sphere printed at 120 mm every one of 762 random pairs needed four
// A4 pieces, each half spanning 1.1-1.4 pages. The cycle can be moved while it stays one cycle
// through every vertex: take an ear f of one half (a face with two edges on the cycle; w is the
// vertex between them, and f is the half's only face at w), give it to the other half, and take
// back a face g of the other half at w whose edge opposite w borders this half. This half is
// then again grown by a face whose third vertex is new to it (w), so it is a disk with every
// vertex on its rim, and so is the rest. The move changes the flat shapes of both halves (a
// whole branch of the other half turns about w), so each move is judged by a caller's cost of
// the whole forest.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"
#include "foldkit/stop.hpp"

namespace foldkit {

// The faces of the halves' first tree (the piece of the first root): 1, the others 0.
std::vector<char> first_half_of(const std::vector<int>& halves);

// The forest (parent per face, one root per half) of the halves `in_half` marks (1: the first
// half); empty unless each is a disk whose faces' adjacency is a tree, as leafless halves are.
std::vector<int> halves_forest(const MeshTopology& topo, const std::vector<char>& in_half);

// The ear moves described above.
class EarMoves {
 public:
  EarMoves(const TriangleMesh& mesh, const MeshTopology& topo);
  // One random ear move on `in_half`; false (and `in_half` unchanged) when the faces picked
  // were no ear with a face to trade for.
  bool move(std::vector<char>& in_half, std::mt19937_64& rng) const;

 private:
  const TriangleMesh& mesh_;
  const MeshTopology& topo_;
  std::vector<std::vector<int>> faces_at_vertex_;
};

struct ReshapeOptions {
  int max_moves = 3000;   // ear moves tried at most
  int stall_moves = 400;  // ... stopping after this many in a row that do not lower the cost
  double goal = 0;        // ... or once the cost is at most this
  Stop stop;              // cancel and time (the budget is not used)
};

// Hill climbing over ear moves from `halves` (a forest of leafless_halves): a move is kept when
// the forest's `cost` does not rise (so the climb can cross plateaus). Returns the forest kept
// last (the lowest cost seen) and its cost in `final_cost` when given.
std::vector<int> reshape_halves(const TriangleMesh& mesh, const MeshTopology& topo, const std::vector<int>& halves,
                                const std::function<double(const std::vector<int>&)>& cost, std::mt19937_64& rng,
                                const ReshapeOptions& options = {}, double* final_cost = nullptr);

}  // namespace foldkit
