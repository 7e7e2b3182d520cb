// The genetic unfolder of Xi et al. 2016 / Takahashi et al. 2011 as used by Hao, Kim & Lien
// 2018: a genome is one weight per dual edge, decoded as the minimum spanning tree of the dual
// graph (tree_from_edge_weights); fitness f = −(λ0·overlapping face pairs + λ1·local overlaps
// at hyperbolic vertices). With a valid-net score it becomes the enhanced unfolder
// f' = β + f̂(x) on valid nets (hypothesis_fitness.hpp).
//
//   population ← random genomes (uniform [0,1] weights)
//   repeat `generations` times:
//     keep the best individual (elitism);
//     every other child: parent A by tournament; with probability crossover_rate a second
//     tournament parent B and uniform crossover; each gene mutated with probability
//     mutation_rate by N(0, sigma); evaluate (in parallel).
//
// Deterministic for a given seed whatever the thread count: child i of generation g draws from
// its own RNG stream seeded by hash(seed, g, i), and evaluation is a pure function.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/net/net.hpp"
#include "foldkit/progress.hpp"
#include "foldkit/stop.hpp"

namespace foldkit {

struct GeneticOptions {
  int population = 400;
  int generations = -1;  // -1: 200 for meshes under 50 faces, 300 otherwise (the lab's)
  int tournament = 7;
  double crossover_rate = 0.4;
  double mutation_rate = 0.01;  // per gene
  double mutation_sigma = 0.3;
  double overlap_weight = 1.0;          // λ0
  double local_overlap_weight = 100.0;  // λ1
  bool stop_when_valid = false;         // stop at the first generation whose best net is valid
  std::uint64_t seed = 1;
  int threads = 0;  // evaluation threads; 0 = all cores, 1 = serial (no TBB)
  // Checked before each generation: cancel (Cancelled), seconds / deadline and budget (nets
  // evaluated) (OutOfBudget). No limit by default: the generations bound it.
  Stop stop;
};

// Score of a valid (non-overlapping) net; the enhanced unfolder passes β + f̂(features).
// Must be thread-safe. Empty: every valid net scores 0 (the plain unfolder).
using ValidNetScore = std::function<double(const Net& net)>;

struct GeneticResult {
  std::vector<double> genome;  // the best individual
  Net net;                     // its net
  double fitness = 0;          // f' of the best
  int overlaps = 0;            // overlapping face pairs of the best net's flat layout
  int local_overlaps = 0;
  bool valid = false;  // no overlaps at all
  int generations_run = 0;
  int first_valid_generation = -1;  // -1: never valid
  std::int64_t evaluations = 0;
  double seconds = 0;
  // Found: the best net is valid; NotFound: the generations ran out without one; Cancelled /
  // OutOfBudget: options.stop ended it (the best net so far, valid or not).
  Outcome outcome = Outcome::NotFound;
  bool stopped() const { return outcome == Outcome::Cancelled || outcome == Outcome::OutOfBudget; }
};

int default_generations(int faces);  // 200 under 50 faces, 300 otherwise

GeneticResult genetic_unfold(const TriangleMesh& mesh, const MeshTopology& topo, const GeneticOptions& options,
                             const ValidNetScore& valid_score = {}, const ProgressCallback& progress = {});

// 64-bit mix (SplitMix64 finaliser) for deriving independent RNG seeds.
std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b);

}  // namespace foldkit
