// The learning strategy of Hao, Kim & Lien 2018 (section 4.3, Fig. 5): CMA-ES searches the
// targets p of the hypothesis fitness f̂; every iteration runs K enhanced genetic unfolders in
// parallel, one per sampled p, scores each one's best net with the foldability evaluator
// (certified linear or uniform check, foldability_score.hpp) and tells CMA-ES the scores. Stops
// at the first foldable net, or when the iterations or the time run out. Optional transfer
// learning (section 5.2): learn on simplify_mesh(mesh, N) first and start from its parameters.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "foldkit/fold/articulated_net.hpp"
#include "foldkit/learn/genetic_unfolder.hpp"
#include "foldkit/learn/hypothesis_fitness.hpp"
#include "foldkit/net/net.hpp"
#include "foldkit/progress.hpp"

namespace foldkit {

struct LearnOptions {
  FoldPath path = FoldPath::Linear;
  int unfolders = 40;   // K: enhanced unfolders per iteration (= CMA-ES population λ)
  int iterations = 50;  // CMA-ES iterations per stage
  // Unfolder settings (population 400, 200/300 generations by default); seed, threads and stop
  // are set by the learner.
  GeneticOptions genetic;
  std::uint64_t seed = 1;
  double initial_sigma = 0.25;           // CMA-ES step size in target space ([0,1]^4)
  std::optional<HypothesisParams> init;  // start of the search; default all targets 0.5
  int transfer_from_faces = 0;           // > 0: learn on the mesh simplified to N faces first
  double transfer_time_fraction = 0.5;   // share of the time limit the simplified stage may use
  int threads = 0;                       // unfolders run in parallel; 0 = all cores
  int max_colliding_pairs = 500;         // evaluator's pair-count limit
  Stop stop;                             // seconds / deadline (0: no limit) and cancel; budget unused
};

struct LearnIteration {
  int iteration = 0;
  double best_score = 0, mean_score = 0;
  int valid_nets = 0, foldable_nets = 0;
  double seconds = 0;  // wall time of the iteration
  double sigma = 0;    // CMA-ES step size after the update
};

struct LearnStage {
  enum class Status { Foldable, BudgetExhausted, Cancelled };
  Status status = Status::BudgetExhausted;
  std::string mesh_label;  // "simplified" or "full"
  int faces = 0;
  Net best_net;  // highest-scoring net (verdict of the learned path set)
  double best_score = -1;
  int best_iteration = -1, best_unfolder = -1;
  std::uint64_t best_seed = 0;   // genetic unfolder seed that produced best_net
  HypothesisParams best_params;  // the targets that produced best_net
  HypothesisParams mean_params;  // CMA-ES mean at the end
  std::vector<LearnIteration> history;
  std::int64_t evaluator_calls = 0;
  double evaluator_seconds = 0;  // summed certify time
  double seconds = 0;
  // In the shared words (foldkit/stop.hpp): Foldable is Found, BudgetExhausted OutOfBudget.
  Outcome outcome() const {
    return status == Status::Foldable    ? Outcome::Found
           : status == Status::Cancelled ? Outcome::Cancelled
                                         : Outcome::OutOfBudget;
  }
};
const char* to_string(LearnStage::Status s);

struct LearnResult {
  std::optional<LearnStage> transfer;  // the simplified-mesh stage, when transfer was asked
  LearnStage full;                     // the stage on the given mesh
  double seconds = 0;
};

LearnResult learn_unfolder(const TriangleMesh& mesh, const LearnOptions& options,
                           const ProgressCallback& progress = {});

// The enhanced unfolder on its own: genetic unfolder with f' = β + f̂(x) on valid nets.
GeneticResult enhanced_unfold(const TriangleMesh& mesh, const MeshTopology& topo, const HypothesisParams& params,
                              const GeneticOptions& options, const ProgressCallback& progress = {});

}  // namespace foldkit
