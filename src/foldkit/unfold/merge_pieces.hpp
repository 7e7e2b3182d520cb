// Fewer pieces for the page: two neighbouring pieces of a forest made one, then faces moved
// across the pieces' borders until every piece fits the page again.
//
// A net that does not fit the page is split into subtrees that each fit (split_to_fit.hpp), and
// its pieces are then only as compact as the branches of the one tree they came from: on
// bunny-128 printed 200 mm tall every split of the net found (greedy, or bottom-up from any of
// its 128 faces) took 5 pieces, each sprawling over most of an A4 page. The faces of a forest can
// move between its trees: a swap (CreaseForest) that removes a crease of one piece may hang the
// faces it cuts off on a neighbouring piece, so two pieces merged into one that is too large can
// give faces back to the others until each fits.
#pragma once

#include <functional>
#include <random>
#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/stop.hpp"

namespace foldkit {

// The forest with the pieces of `a` and `b` (faces of two different trees that share a mesh
// edge) joined by the cut edge between those two faces, made a crease; the roots of the other
// pieces stay. Empty when a and b are not neighbours in different trees.
std::vector<int> join_pieces(const MeshTopology& topo, const std::vector<int>& forest, int a, int b);

// The cut edges between two faces of different trees of `forest`: each is a join_pieces.
std::vector<int> edges_between_pieces(const MeshTopology& topo, const std::vector<int>& forest);

struct MergeClimbOptions {
  int max_moves = 4000;    // swaps tried at most
  int stall_moves = 1000;  // ... stopping after this many in a row that do not lower the cost
  double goal = 0;         // ... or once a forest of at most this cost is `accepted`
  Stop stop;               // cancel and time (the budget is not used)
};

// Hill climbing over swaps from `forest`: the crease above a random face (of the faces `cost` puts
// in its second argument for the forest, three times in four, else of any face) is swapped for a random cut edge
// that reconnects what it cut off (to its own piece or to another), and kept when the forest's
// `cost` does not rise (so the climb crosses plateaus). A forest whose cost reaches `goal` is
// kept only when `accepted` (the caller's certified check) says so; the climb ends at the first
// one. Returns that forest, or an empty one when none was reached.
std::vector<int> climb_to_goal(const MeshTopology& topo, const std::vector<int>& forest,
                               const std::function<double(const std::vector<int>&, std::vector<int>&)>& cost,
                               const std::function<bool(const std::vector<int>&)>& accepted, std::mt19937_64& rng,
                               const MergeClimbOptions& options = {});

}  // namespace foldkit
