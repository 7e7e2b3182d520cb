#include "foldkit/unfold/reshape_halves.hpp"

#include <algorithm>

#include "foldkit/net/net.hpp"
#include "foldkit/unfold/leafless_halves.hpp"

namespace foldkit {

std::vector<char> first_half_of(const std::vector<int>& halves) {
  const std::vector<int> piece = piece_of_forest(halves);
  std::vector<char> in_half(halves.size(), 0);
  for (std::size_t f = 0; f < halves.size(); ++f) in_half[f] = piece[f] == 0;  // the first root's piece
  return in_half;
}

std::vector<int> halves_forest(const MeshTopology& topo, const std::vector<char>& in_half) {
  std::vector<int> parent(in_half.size(), -1);
  if (!link_half(topo, in_half, 1, parent) || !link_half(topo, in_half, 0, parent)) return {};
  return parent;
}

EarMoves::EarMoves(const TriangleMesh& mesh, const MeshTopology& topo)
    : mesh_(mesh), topo_(topo), faces_at_vertex_(mesh.vertices.size()) {
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f)
    for (int v : mesh.faces[f]) faces_at_vertex_[v].push_back(f);
}

bool EarMoves::move(std::vector<char>& in_half, std::mt19937_64& rng) const {
  const int f = static_cast<int>(rng() % mesh_.faces.size());
  const char side = in_half[f];
  int inner = -1, inner_edges = 0;
  for (int k = 0; k < 3; ++k)
    if (in_half[topo_.neighbor(f, k)] == side) inner = k, ++inner_edges;
  if (inner_edges != 1) return false;  // the half's only face, or not an ear
  const int w = mesh_.faces[f][(inner + 2) % 3];
  // Every other face at w is in the other half; those whose edge opposite w borders this half
  // (without f) can be traded for f.
  std::vector<int> trades;
  for (int g : faces_at_vertex_[w]) {
    if (g == f) continue;
    for (int k = 0; k < 3; ++k) {
      if (mesh_.faces[g][(k + 2) % 3] != w) continue;
      const int across = topo_.neighbor(g, k);
      if (across != f && in_half[across] == side) trades.push_back(g);
    }
  }
  if (trades.empty()) return false;
  const int g = trades[rng() % trades.size()];
  in_half[f] = static_cast<char>(!side);
  in_half[g] = side;
  return true;
}

std::vector<int> reshape_halves(const TriangleMesh& mesh, const MeshTopology& topo, const std::vector<int>& halves,
                                const std::function<double(const std::vector<int>&)>& cost, std::mt19937_64& rng,
                                const ReshapeOptions& options, double* final_cost) {
  const auto until = options.stop.deadline_from(Stop::Clock::now());
  std::vector<int> kept = halves;
  double kept_cost = cost(halves);
  std::vector<char> in_half = first_half_of(halves);
  const EarMoves ears(mesh, topo);
  int stalled = 0;
  for (int m = 0; m < options.max_moves && stalled < options.stall_moves && kept_cost > options.goal; ++m) {
    if (m % 64 == 0 && (options.stop.cancelled() || Stop::Clock::now() >= until)) break;
    std::vector<char> next = in_half;
    if (!ears.move(next, rng)) continue;  // not counted as a stall: no shape was tried
    std::vector<int> forest = halves_forest(topo, next);
    if (forest.empty()) continue;  // cannot happen on a sphere's triangulation
    const double c = cost(forest);
    if (c > kept_cost) {
      ++stalled;
      continue;
    }
    stalled = c < kept_cost ? 0 : stalled + 1;
    in_half = std::move(next);
    kept = std::move(forest);
    kept_cost = c;
  }
  if (final_cost) *final_cost = kept_cost;
  return kept;
}

}  // namespace foldkit
