#include "foldkit/learn/learn_unfolder.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/learn/cma_es.hpp"
#include "foldkit/learn/foldability_score.hpp"
#include "foldkit/learn/net_features.hpp"
#include "foldkit/mesh/simplify_mesh.hpp"

namespace foldkit {

const char* to_string(LearnStage::Status s) {
  switch (s) {
    case LearnStage::Status::Foldable: return "foldable";
    case LearnStage::Status::BudgetExhausted: return "budget-exhausted";
    case LearnStage::Status::Cancelled: return "cancelled";
  }
  return "?";
}

GeneticResult enhanced_unfold(const TriangleMesh& mesh, const MeshTopology& topo, const HypothesisParams& params,
                              const GeneticOptions& options, const ProgressCallback& progress) {
  const std::vector<double> lengths = sorted_edge_lengths(mesh, topo);
  ValidNetScore score = [&topo, &lengths, params](const Net& net) {
    return kValidNetBias + hypothesis_fitness(compute_fitness_features(net, topo, lengths), params);
  };
  return genetic_unfold(mesh, topo, options, score, progress);
}

namespace {

using Clock = std::chrono::steady_clock;

HypothesisParams params_of(const std::vector<double>& x) {
  HypothesisParams p;
  for (int k = 0; k < kNumFitnessFeatures; ++k) p.target[k] = std::clamp(x[k], 0.0, 1.0);
  return p;
}

struct UnfolderOutcome {
  GeneticResult ga;
  FoldabilityScore score;
  bool evaluated = false;
  std::uint64_t seed = 0;
};

// One CMA-ES iteration's unfolders, in parallel in `arena`: each candidate's genetic unfolder
// run (seeded by stage, iteration and candidate) and its net's foldability score.
std::vector<UnfolderOutcome> run_unfolders(const TriangleMesh& mesh, const MeshTopology& topo, const LearnOptions& o,
                                           const std::vector<std::vector<double>>& cand, int it, int stage_index,
                                           std::optional<Clock::time_point> deadline, tbb::task_arena& arena) {
  std::vector<UnfolderOutcome> out(cand.size());
  arena.execute([&] {
    tbb::parallel_for(0, static_cast<int>(cand.size()), [&](int k) {
      GeneticOptions go = o.genetic;
      go.seed = mix_seed(mix_seed(o.seed, 100 * stage_index + 1), std::uint64_t(it) * 100000 + k);
      go.threads = 1;  // parallel over unfolders instead
      go.stop = Stop{};
      go.stop.cancel = o.stop.cancel;
      go.stop.deadline = deadline;
      go.stop_when_valid = false;
      out[k].seed = go.seed;
      out[k].ga = enhanced_unfold(mesh, topo, params_of(cand[k]), go);
      if (out[k].ga.stopped() && !out[k].ga.valid) return;  // ran out of time before a result
      FoldabilityScoreOptions so;
      so.max_colliding_pairs = o.max_colliding_pairs;
      so.stop.cancel = o.stop.cancel;
      out[k].score = score_foldability(out[k].ga.net, o.path, so);
      out[k].evaluated = true;
    });
  });
  return out;
}

// Scores iteration `it`'s unfolders: CMA-ES costs (lower is better) into `costs`, the
// iteration's figures into `rec`, the stage's best net and counts into `st`. Returns how many
// were evaluated.
int tally_unfolders(const std::vector<UnfolderOutcome>& out, const std::vector<std::vector<double>>& cand,
                    const LearnOptions& o, int it, std::vector<double>& costs, LearnIteration& rec, LearnStage& st) {
  double sum = 0;
  int counted = 0;
  for (size_t k = 0; k < cand.size(); ++k) {
    const UnfolderOutcome& u = out[k];
    double score = u.evaluated ? u.score.score : 0.0;
    // Targets outside [0,1] act as their clamped value; the penalty keeps the mean inside.
    double pen = 0;
    for (int j = 0; j < kNumFitnessFeatures; ++j) pen += std::pow(cand[k][j] - std::clamp(cand[k][j], 0.0, 1.0), 2);
    costs[k] = -score + pen;
    if (!u.evaluated) continue;
    ++st.evaluator_calls;
    st.evaluator_seconds += u.score.verdict.seconds;
    ++counted;
    sum += score;
    rec.best_score = std::max(rec.best_score, score);
    rec.valid_nets += u.ga.valid ? 1 : 0;
    rec.foldable_nets += u.score.verdict.status == PathVerdict::Status::Free ? 1 : 0;
    if (score > st.best_score) {
      st.best_score = score;
      st.best_net = u.ga.net;
      st.best_net.verdicts[to_string(o.path)] = u.score.verdict;
      st.best_iteration = it;
      st.best_unfolder = static_cast<int>(k);
      st.best_seed = u.seed;
      st.best_params = params_of(cand[k]);
    }
  }
  rec.mean_score = counted > 0 ? sum / counted : 0;
  return counted;
}

LearnStage learn_stage(const TriangleMesh& mesh, const std::string& label, const LearnOptions& o,
                       const HypothesisParams& init, std::optional<Clock::time_point> deadline, int stage_index,
                       tbb::task_arena& arena, const ProgressCallback& progress) {
  const auto start = Clock::now();
  LearnStage st;
  st.mesh_label = label;
  st.faces = mesh.num_faces();
  const MeshTopology topo = build_topology(mesh, label);
  std::vector<double> x0(init.target.begin(), init.target.end());
  CmaEsOptions co;
  co.lambda = std::max(2, o.unfolders);
  co.sigma = o.initial_sigma;
  co.seed = mix_seed(o.seed, 1000 + stage_index);
  CmaEs cma(x0, co);
  auto stopped = [&] { return o.stop.cancelled() || (deadline && Clock::now() >= *deadline); };
  for (int it = 0; it < o.iterations; ++it) {
    if (stopped()) {
      st.status = LearnStage::Status::Cancelled;
      break;
    }
    const auto it_start = Clock::now();
    const auto cand = cma.ask();
    const std::vector<UnfolderOutcome> out = run_unfolders(mesh, topo, o, cand, it, stage_index, deadline, arena);
    LearnIteration rec;
    rec.iteration = it;
    std::vector<double> costs(cand.size());
    const bool complete = tally_unfolders(out, cand, o, it, costs, rec, st) == static_cast<int>(cand.size());
    if (complete) cma.tell(cand, costs);
    rec.sigma = cma.sigma();
    rec.seconds = std::chrono::duration<double>(Clock::now() - it_start).count();
    st.history.push_back(rec);
    st.mean_params = params_of(cma.mean());
    report(progress, "learn", double(it + 1) / o.iterations,
           label + " iteration " + std::to_string(it + 1) + ": best score " + std::to_string(rec.best_score) + ", " +
               std::to_string(rec.foldable_nets) + " foldable, " + std::to_string(rec.valid_nets) + "/" +
               std::to_string(cand.size()) + " valid");
    if (rec.foldable_nets > 0) {
      st.status = LearnStage::Status::Foldable;
      break;
    }
    if (!complete) {
      st.status = LearnStage::Status::Cancelled;
      break;
    }
  }
  if (st.history.empty()) st.mean_params = init;
  if (st.best_score < 0) st.best_params = init;
  st.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return st;
}

}  // namespace

LearnResult learn_unfolder(const TriangleMesh& mesh, const LearnOptions& o, const ProgressCallback& progress) {
  const auto start = Clock::now();
  if (o.unfolders < 2) throw UsageError("learn: at least 2 unfolders per iteration");
  if (o.iterations < 1) throw UsageError("learn: at least 1 iteration");
  if (o.stop.seconds < 0) throw UsageError("learn: negative time limit");
  std::optional<Clock::time_point> deadline;
  if (o.stop.has_time_limit()) deadline = o.stop.deadline_from(start);
  tbb::task_arena arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic);
  LearnResult res;
  HypothesisParams init = o.init.value_or(HypothesisParams{});
  if (o.transfer_from_faces > 0) {
    if (o.transfer_from_faces >= mesh.num_faces())
      throw UsageError("learn: the transfer source's face count must be below the model's face count (" +
                       std::to_string(mesh.num_faces()) + ")");
    SimplifyOptions so;
    so.target_faces = o.transfer_from_faces;
    TriangleMesh simple = simplify_mesh(mesh, so).mesh;
    simple.name = mesh.name + "-" + std::to_string(simple.num_faces());
    std::optional<Clock::time_point> d1 = deadline;
    if (deadline)
      d1 = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*deadline - start) *
                                                               o.transfer_time_fraction);
    GeneticOptions g = o.genetic;
    LearnOptions o1 = o;
    o1.genetic = g;
    res.transfer = learn_stage(simple, "simplified", o1, init, d1, 1, arena, progress);
    // Start the full-mesh search from the targets that worked best on the simplified mesh.
    init = res.transfer->best_params;
  }
  res.full = learn_stage(mesh, "full", o, init, deadline, 2, arena, progress);
  // A stage stopped by the time limit (not by the user) ran out of budget.
  const bool user = o.stop.requested();
  for (LearnStage* s : {&res.full, res.transfer ? &*res.transfer : nullptr})
    if (s && s->status == LearnStage::Status::Cancelled && !user && deadline)
      s->status = LearnStage::Status::BudgetExhausted;
  res.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return res;
}

}  // namespace foldkit
